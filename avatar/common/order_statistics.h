#pragma once
// Median and percentiles of measured values, one definition for every report that quotes them
// (the eval summary, the training log's boundary errors, the boundary corrections' medians).
#include <vector>

namespace likeness {

// Linear-interpolated percentile (p in [0, 100]) of the finite values, and their median; NaN when
// there are none.
double percentile(std::vector<double> values, double p);
double median(std::vector<double> values);

}  // namespace likeness
