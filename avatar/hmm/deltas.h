#pragma once
// Dynamic features (paper, section 3.2: "we augment the original facial motion parameters with
// their first and second derivatives"), with the standard regression formula of speech
// recognition (HTK's DELTAWINDOW / ACCWINDOW):
//
//   d_t = sum_{k=1..W} k (c_{t+k} - c_{t-k}) / (2 sum_{k=1..W} k^2),   W = 2 (denominator 10)
//
// Frames beyond either end are replaced by the first/last frame (clamped), so a T-frame input
// gives T output frames. The regression is exact on polynomials of degree <= 2 away from the ends:
// for c_t = a + b t + q t^2, d_t = b + 2 q t, and the second derivative (the same regression
// applied to d) is 2 q. Units are per frame (multiply by the frame rate for per second).
#include <Eigen/Core>

namespace likeness::hmm {

inline constexpr int kDeltaWindow = 2;

// Per-column regression derivative of a T x D matrix (frames as rows).
Eigen::MatrixXd regression_deltas(const Eigen::MatrixXd& frames, int window = kDeltaWindow);

// [statics | first derivatives | second derivatives]: T x 3D, the paper's observation vector
// (9 motion parameters -> D = 27).
Eigen::MatrixXd append_deltas(const Eigen::MatrixXd& statics, int window = kDeltaWindow);

}  // namespace likeness::hmm
