#pragma once
// Symmetric positive definite band matrices and their Cholesky factorisation, the solver of
// maximum-likelihood parameter generation (mlpg.h): W^T U^-1 W is banded (bandwidth 4W for the
// regression window W, 8 here), so A = L L^T costs O(T b^2) and the solve O(T b) where a dense
// factorisation would cost O(T^3). Written here rather than Eigen's SimplicialLDLT because the
// band is known in advance: no symbolic analysis, no fill-in, one contiguous array.
#include <Eigen/Core>

namespace likeness::synth {

// The lower half of a symmetric band matrix: lower(i, k) = A(i, i - k) for k = 0..bandwidth;
// entries above the first column (i - k < 0) are unused and stay 0.
class SymmetricBand {
 public:
  SymmetricBand(Eigen::Index size, Eigen::Index bandwidth);

  Eigen::Index size() const { return lower_.rows(); }
  Eigen::Index bandwidth() const { return lower_.cols() - 1; }

  // A(i, j) for j <= i <= j + bandwidth (asserted).
  double& at(Eigen::Index i, Eigen::Index j);
  double at(Eigen::Index i, Eigen::Index j) const;

  // The full symmetric matrix (tests, small sizes).
  Eigen::MatrixXd dense() const;

 private:
  Eigen::MatrixXd lower_;
};

// Cholesky factor L (A = L L^T, L lower triangular with A's bandwidth), stored in the same band
// layout. Throws likeness::Error when a pivot is not positive: A is not positive definite.
SymmetricBand band_cholesky(const SymmetricBand& a);

// Solves L L^T x = b for a factor from band_cholesky.
Eigen::VectorXd band_cholesky_solve(const SymmetricBand& factor, const Eigen::VectorXd& b);

// band_cholesky, then band_cholesky_solve.
Eigen::VectorXd solve_band_spd(const SymmetricBand& a, const Eigen::VectorXd& b);

}  // namespace likeness::synth
