#include "avatar/hmm/deltas.h"

#include <algorithm>
#include <cassert>

namespace likeness::hmm {

Eigen::MatrixXd regression_deltas(const Eigen::MatrixXd& frames, int window) {
  assert(window >= 1);
  const Eigen::Index count = frames.rows();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(count, frames.cols());
  if (count == 0) return out;
  double denominator = 0.0;
  for (int k = 1; k <= window; ++k) denominator += 2.0 * k * k;
  const auto clamp = [&](Eigen::Index t) { return std::clamp<Eigen::Index>(t, 0, count - 1); };
  for (Eigen::Index t = 0; t < count; ++t) {
    for (int k = 1; k <= window; ++k)
      out.row(t) += static_cast<double>(k) * (frames.row(clamp(t + k)) - frames.row(clamp(t - k)));
    out.row(t) /= denominator;
  }
  return out;
}

Eigen::MatrixXd append_deltas(const Eigen::MatrixXd& statics, int window) {
  const Eigen::MatrixXd first = regression_deltas(statics, window);
  const Eigen::MatrixXd second = regression_deltas(first, window);
  Eigen::MatrixXd out(statics.rows(), 3 * statics.cols());
  out << statics, first, second;
  return out;
}

}  // namespace likeness::hmm
