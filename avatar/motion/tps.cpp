#include "avatar/motion/tps.h"

#include <cmath>

#include <Eigen/LU>

#include "avatar/common/error.h"

namespace likeness::motion {
namespace {

double kernel(double r2) { return r2 > 0.0 ? 0.5 * r2 * std::log(r2) : 0.0; }  // r^2 log r

}  // namespace

ThinPlateSpline::ThinPlateSpline(const Eigen::MatrixX2d& centres, const Eigen::MatrixXd& values,
                                 double regularization)
    : centres_(centres) {
  const Eigen::Index n = centres.rows();
  if (n < 3) throw Error("thin-plate spline needs at least 3 control points, got " + std::to_string(n));
  if (values.rows() != n) throw Error("thin-plate spline: values and control points differ in count");
  // [K + lambda I, P; P^T, 0] [w; a] = [v; 0]
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n + 3, n + 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) system(i, j) = kernel((centres.row(i) - centres.row(j)).squaredNorm());
    system(i, i) += regularization;
    system(i, n) = system(n, i) = 1.0;
    system(i, n + 1) = system(n + 1, i) = centres(i, 0);
    system(i, n + 2) = system(n + 2, i) = centres(i, 1);
  }
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 3, values.cols());
  rhs.topRows(n) = values;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(system);
  if (!lu.isInvertible()) throw Error("thin-plate spline: control points are collinear or repeated");
  const Eigen::MatrixXd solution = lu.solve(rhs);
  if (!solution.allFinite() || (system * solution - rhs).norm() > 1e-6 * (1.0 + rhs.norm()))
    throw Error("thin-plate spline: the linear solve failed");
  weights_ = solution.topRows(n);
  affine_ = solution.bottomRows(3);
}

Eigen::RowVectorXd ThinPlateSpline::operator()(const Eigen::RowVector2d& p) const {
  Eigen::RowVectorXd out = affine_.row(0) + p.x() * affine_.row(1) + p.y() * affine_.row(2);
  for (Eigen::Index i = 0; i < centres_.rows(); ++i)
    out += kernel((p - centres_.row(i)).squaredNorm()) * weights_.row(i);
  return out;
}

Eigen::Matrix<double, 2, Eigen::Dynamic> ThinPlateSpline::gradient(const Eigen::RowVector2d& p) const {
  Eigen::Matrix<double, 2, Eigen::Dynamic> out(2, weights_.cols());
  out.row(0) = affine_.row(1);
  out.row(1) = affine_.row(2);
  for (Eigen::Index i = 0; i < centres_.rows(); ++i) {
    const Eigen::RowVector2d d = p - centres_.row(i);
    const double r2 = d.squaredNorm();
    if (r2 <= 0.0) continue;  // grad(r^2 log r) = d (log r^2 + 1) -> 0 at the centre
    const double g = std::log(r2) + 1.0;
    out.row(0) += g * d.x() * weights_.row(i);
    out.row(1) += g * d.y() * weights_.row(i);
  }
  return out;
}

Eigen::MatrixXd ThinPlateSpline::evaluate(const Eigen::MatrixX2d& points) const {
  Eigen::MatrixXd out(points.rows(), weights_.cols());
  for (Eigen::Index i = 0; i < points.rows(); ++i) out.row(i) = (*this)(points.row(i));
  return out;
}

}  // namespace likeness::motion
