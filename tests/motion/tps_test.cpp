// A planted thin-plate warp is recovered from its control points.
#include <cmath>
#include <random>

#include <Eigen/Cholesky>

#include <gtest/gtest.h>

#include "avatar/motion/tps.h"

namespace likeness::motion {
namespace {

TEST(ThinPlateSpline, RecoversAPlantedWarp) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  Eigen::MatrixX2d centres(30, 2);
  for (int i = 0; i < 30; ++i) centres.row(i) << u(rng), u(rng);
  Eigen::Matrix<double, 3, 2> a;
  a << 0.3, -0.2, 1.1, 0.1, -0.05, 0.9;
  const ThinPlateSpline reference(centres, centres * a.bottomRows(2) + Eigen::MatrixXd::Ones(30, 1) * a.row(0));
  // A purely affine map must be reproduced exactly, with zero kernel weights.
  EXPECT_LT(reference.kernel_weights().cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((reference.affine() - a).cwiseAbs().maxCoeff(), 1e-9);

  // A planted spline: kernel weights in the null space of [1 x y] (the side conditions), plus
  // the affine part. Its values at the centres must give back exactly its weights and affine.
  Eigen::MatrixXd p(30, 3);
  p << Eigen::VectorXd::Ones(30), centres;
  Eigen::MatrixXd w = Eigen::MatrixXd::Random(30, 2) * 0.05;
  w -= p * (p.transpose() * p).ldlt().solve(p.transpose() * w);
  Eigen::MatrixXd kernel(30, 30);
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) {
      const double r2 = (centres.row(i) - centres.row(j)).squaredNorm();
      kernel(i, j) = r2 > 0 ? 0.5 * r2 * std::log(r2) : 0.0;
    }
  const Eigen::MatrixXd values = kernel * w + p * a;
  const ThinPlateSpline planted(centres, values);
  EXPECT_LT((planted.kernel_weights() - w).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((planted.affine() - a).cwiseAbs().maxCoeff(), 1e-8);
  // Between the control points it follows the planted formula.
  const Eigen::RowVector2d q(0.7, -1.3);
  Eigen::RowVectorXd expected = a.row(0) + q.x() * a.row(1) + q.y() * a.row(2);
  for (int i = 0; i < 30; ++i) {
    const double r2 = (q - centres.row(i)).squaredNorm();
    expected += 0.5 * r2 * std::log(r2) * w.row(i);
  }
  EXPECT_LT((planted(q) - expected).cwiseAbs().maxCoeff(), 1e-9);
  // Negative control: the affine part alone misses the planted bend.
  const Eigen::RowVectorXd affine_only = a.row(0) + q.x() * a.row(1) + q.y() * a.row(2);
  EXPECT_GT((affine_only - expected).cwiseAbs().maxCoeff(), 1e-3);
  // Regularisation smooths: the fit no longer interpolates exactly.
  const ThinPlateSpline smooth(centres, values, 10.0);
  EXPECT_GT((smooth.evaluate(centres) - values).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(ThinPlateSpline, RejectsDegenerateInput) {
  Eigen::MatrixX2d line(4, 2);
  line << 0, 0, 1, 1, 2, 2, 3, 3;
  EXPECT_THROW(ThinPlateSpline(line, Eigen::MatrixXd::Zero(4, 1)), std::runtime_error);
  EXPECT_THROW(ThinPlateSpline(line.topRows(2), Eigen::MatrixXd::Zero(2, 1)), std::runtime_error);
}

}  // namespace
}  // namespace likeness::motion
