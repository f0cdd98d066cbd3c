#include "avatar/motion/shape_align.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include "avatar/common/error.h"

namespace likeness::motion {

Similarity2 fit_similarity(const Shape2& from, const Shape2& to, std::span<const int> indices) {
  const auto n = static_cast<Eigen::Index>(indices.size());
  Shape2 p(2, n), q(2, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    p.col(i) = from.col(indices[size_t(i)]);
    q.col(i) = to.col(indices[size_t(i)]);
  }
  const Eigen::Vector2d mp = p.rowwise().mean(), mq = q.rowwise().mean();
  p.colwise() -= mp;
  q.colwise() -= mq;
  const double var_p = p.squaredNorm() / double(n);
  if (n < 2 || var_p < 1e-18) throw Error("similarity fit: the stable points are degenerate (coincident)");
  const Eigen::Matrix2d cov = q * p.transpose() / double(n);
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix2d d = Eigen::Matrix2d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(1, 1) = -1.0;  // no reflection
  Similarity2 s;
  s.rotation = svd.matrixU() * d * svd.matrixV().transpose();
  s.scale = (svd.singularValues().asDiagonal() * d).trace() / var_p;
  s.translation = mq - s.scale * s.rotation * mp;
  return s;
}

}  // namespace likeness::motion
