#pragma once
// Principal component analysis of displacement vectors (rows of a samples x dims matrix), for the
// paper's N motion modes. Modes are unit vectors, sorted by variance; the sign of each is fixed so
// that its largest-magnitude component is positive (reproducible across runs and machines).
#include <Eigen/Core>

namespace likeness::motion {

struct Pca {
  Eigen::VectorXd mean;            // dims
  Eigen::MatrixXd modes;           // dims x N, orthonormal columns
  Eigen::VectorXd variances;       // N, descending
  double total_variance = 0.0;     // trace of the covariance (all dims)

  double explained(Eigen::Index k) const;  // share of total variance in the first k modes
  Eigen::VectorXd project(const Eigen::VectorXd& sample) const;          // -> N coefficients
  Eigen::VectorXd reconstruct(const Eigen::VectorXd& coefficients) const;  // -> dims
};

// `center`: subtract the sample mean first (false when the rows are already displacements from a
// rest shape and the rest itself must stay the zero point). Throws likeness::Error when there
// are fewer samples than 2 or the eigen solver fails.
Pca fit_pca(const Eigen::MatrixXd& samples, Eigen::Index modes, bool center);

}  // namespace likeness::motion
