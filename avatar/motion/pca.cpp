#include "avatar/motion/pca.h"

#include <Eigen/Eigenvalues>

#include "avatar/common/error.h"

namespace likeness::motion {

double Pca::explained(Eigen::Index k) const {
  return total_variance > 0.0 ? variances.head(std::min(k, variances.size())).sum() / total_variance : 0.0;
}

Eigen::VectorXd Pca::project(const Eigen::VectorXd& sample) const { return modes.transpose() * (sample - mean); }

Eigen::VectorXd Pca::reconstruct(const Eigen::VectorXd& coefficients) const { return mean + modes * coefficients; }

Pca fit_pca(const Eigen::MatrixXd& samples, Eigen::Index modes, bool center) {
  if (samples.rows() < 2) throw Error("PCA needs at least 2 samples, got " + std::to_string(samples.rows()));
  if (modes < 1 || modes > samples.cols())
    throw Error("PCA: " + std::to_string(modes) + " modes asked of " + std::to_string(samples.cols()) + " dimensions");
  Pca pca;
  pca.mean = center ? Eigen::VectorXd(samples.colwise().mean().transpose()) : Eigen::VectorXd::Zero(samples.cols());
  const Eigen::MatrixXd centered = samples.rowwise() - pca.mean.transpose();
  const Eigen::MatrixXd covariance = centered.transpose() * centered / double(samples.rows() - 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  if (solver.info() != Eigen::Success) throw Error("PCA: the eigen decomposition did not converge");
  // Eigen returns ascending eigenvalues: take them from the end.
  const Eigen::Index dims = samples.cols();
  pca.modes.resize(dims, modes);
  pca.variances.resize(modes);
  for (Eigen::Index k = 0; k < modes; ++k) {
    Eigen::VectorXd v = solver.eigenvectors().col(dims - 1 - k);
    Eigen::Index largest = 0;
    v.cwiseAbs().maxCoeff(&largest);
    if (v[largest] < 0) v = -v;
    pca.modes.col(k) = v;
    pca.variances[k] = std::max(0.0, solver.eigenvalues()[dims - 1 - k]);
  }
  pca.total_variance = covariance.trace();
  return pca;
}

}  // namespace likeness::motion
