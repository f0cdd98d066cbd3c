#pragma once
// Thin-plate spline in the plane: f(p) = a0 + A p + sum_i w_i U(|p - c_i|), U(r) = r^2 log r,
// fitted to values at control points (each value a row of K components). Used to carry landmark
// displacements onto the mesh (motion stage) and to warp the prototype onto a photo (avatar).
#include <Eigen/Core>

namespace likeness::motion {

class ThinPlateSpline {
 public:
  // centres: n x 2, values: n x K. `regularization` >= 0 adds lambda to the kernel diagonal
  // (0 interpolates exactly; > 0 smooths noisy values). Throws likeness::Error for fewer than
  // 3 points, collinear points or a failed solve.
  ThinPlateSpline(const Eigen::MatrixX2d& centres, const Eigen::MatrixXd& values, double regularization = 0.0);

  Eigen::RowVectorXd operator()(const Eigen::RowVector2d& p) const;
  Eigen::MatrixXd evaluate(const Eigen::MatrixX2d& points) const;  // m x K
  // The spatial derivative at p: 2 x K, row 0 d/dx, row 1 d/dy (for K = 2 the transposed
  // Jacobian of the warp). Used to carry displacement fields through a warp (avatar/photo).
  Eigen::Matrix<double, 2, Eigen::Dynamic> gradient(const Eigen::RowVector2d& p) const;

  const Eigen::MatrixXd& kernel_weights() const { return weights_; }  // n x K
  const Eigen::MatrixXd& affine() const { return affine_; }           // 3 x K: [a0; A^T]

 private:
  Eigen::MatrixX2d centres_;
  Eigen::MatrixXd weights_, affine_;
};

}  // namespace likeness::motion
