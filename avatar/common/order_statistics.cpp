#include "avatar/common/order_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace likeness {

double percentile(std::vector<double> values, double p) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double position = std::clamp(p, 0.0, 100.0) / 100.0 * double(values.size() - 1);
  const size_t below = size_t(std::floor(position));
  const size_t above = std::min(below + 1, values.size() - 1);
  const double t = position - double(below);
  return values[below] * (1 - t) + values[above] * t;
}

double median(std::vector<double> values) { return percentile(std::move(values), 50.0); }

}  // namespace likeness
