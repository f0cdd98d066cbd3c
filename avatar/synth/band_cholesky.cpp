#include "avatar/synth/band_cholesky.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "avatar/common/error.h"

namespace likeness::synth {

SymmetricBand::SymmetricBand(Eigen::Index size, Eigen::Index bandwidth)
    : lower_(Eigen::MatrixXd::Zero(size, bandwidth + 1)) {
  assert(size >= 0 && bandwidth >= 0);
}

double& SymmetricBand::at(Eigen::Index i, Eigen::Index j) {
  assert(j <= i && i - j <= bandwidth() && i < size() && j >= 0);
  return lower_(i, i - j);
}

double SymmetricBand::at(Eigen::Index i, Eigen::Index j) const {
  assert(j <= i && i - j <= bandwidth() && i < size() && j >= 0);
  return lower_(i, i - j);
}

Eigen::MatrixXd SymmetricBand::dense() const {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(size(), size());
  for (Eigen::Index i = 0; i < size(); ++i)
    for (Eigen::Index j = std::max<Eigen::Index>(0, i - bandwidth()); j <= i; ++j) out(i, j) = out(j, i) = at(i, j);
  return out;
}

SymmetricBand band_cholesky(const SymmetricBand& a) {
  const Eigen::Index n = a.size(), b = a.bandwidth();
  SymmetricBand l(n, b);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index first = std::max<Eigen::Index>(0, i - b);
    for (Eigen::Index j = first; j <= i; ++j) {
      // Columns m < j shared by rows i and j: both are within the band from `first` (j <= i).
      double s = a.at(i, j);
      for (Eigen::Index m = first; m < j; ++m) s -= l.at(i, m) * l.at(j, m);
      if (i == j) {
        if (!(s > 0.0))
          throw Error("band Cholesky: pivot " + std::to_string(i) + " is " + std::to_string(s) +
                      ", the matrix is not positive definite");
        l.at(i, i) = std::sqrt(s);
      } else {
        l.at(i, j) = s / l.at(j, j);
      }
    }
  }
  return l;
}

Eigen::VectorXd band_cholesky_solve(const SymmetricBand& l, const Eigen::VectorXd& rhs) {
  const Eigen::Index n = l.size(), b = l.bandwidth();
  assert(rhs.size() == n);
  Eigen::VectorXd y = rhs;  // L y = rhs
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index m = std::max<Eigen::Index>(0, i - b); m < i; ++m) y[i] -= l.at(i, m) * y[m];
    y[i] /= l.at(i, i);
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {  // L^T x = y, in place
    for (Eigen::Index m = i + 1; m <= std::min(n - 1, i + b); ++m) y[i] -= l.at(m, i) * y[m];
    y[i] /= l.at(i, i);
  }
  return y;
}

Eigen::VectorXd solve_band_spd(const SymmetricBand& a, const Eigen::VectorXd& b) {
  return band_cholesky_solve(band_cholesky(a), b);
}

}  // namespace likeness::synth
