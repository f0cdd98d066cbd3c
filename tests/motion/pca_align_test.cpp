// Planted truth for the motion stage's two numerical steps.
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <gtest/gtest.h>

#include "avatar/motion/pca.h"
#include "avatar/motion/shape_align.h"

namespace likeness::motion {
namespace {

TEST(FitSimilarity, RemovesAPlantedSimilarity) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  Shape2 shape(2, 68);
  for (int i = 0; i < 68; ++i) shape.col(i) << 100 + 40 * n(rng), 120 + 40 * n(rng);
  Similarity2 planted;
  planted.scale = 1.37;
  planted.rotation = Eigen::Rotation2Dd(0.21).toRotationMatrix();
  planted.translation << -33.0, 12.5;
  const Shape2 moved = planted.apply(shape);
  const int stable[] = {27, 28, 29, 30, 36, 39, 42, 45};
  const Similarity2 back = fit_similarity(moved, shape, stable);
  EXPECT_NEAR(back.scale, 1.0 / 1.37, 1e-9);
  EXPECT_LT((back.apply(moved) - shape).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(FitSimilarity, StablePointsOnlyDecide) {
  // Moving the non-stable points (the mouth) must not change the fit.
  Shape2 shape = Shape2::Random(2, 68) * 50.0;
  Shape2 talking = shape;
  talking.block(0, 48, 2, 20).array() += 7.0;
  const int stable[] = {27, 28, 29, 30, 36, 39, 42, 45};
  const Similarity2 s = fit_similarity(talking, shape, stable);
  EXPECT_NEAR(s.scale, 1.0, 1e-12);
  EXPECT_LT(s.translation.norm(), 1e-9);
}

TEST(FitSimilarity, DegeneratePointsAreAnError) {
  const Shape2 same = Shape2::Ones(2, 10);
  const int idx[] = {0, 1, 2};
  EXPECT_THROW(fit_similarity(same, same, idx), std::runtime_error);
}

TEST(Pca, RecoversPlantedModes) {
  // Samples = 3 planted orthonormal modes with variances 9, 4, 1 + small isotropic noise.
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  const int dims = 40, count = 4000;
  Eigen::MatrixXd q = Eigen::MatrixXd::Random(dims, 3);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(q);
  const Eigen::MatrixXd planted = qr.householderQ() * Eigen::MatrixXd::Identity(dims, 3);
  const double sd[] = {3.0, 2.0, 1.0};
  Eigen::MatrixXd samples(count, dims);
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(dims);
    for (int k = 0; k < 3; ++k) x += sd[k] * n(rng) * planted.col(k);
    for (int d = 0; d < dims; ++d) x[d] += 0.02 * n(rng);
    samples.row(i) = x.transpose();
  }
  const Pca pca = fit_pca(samples, 3, true);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(std::abs(pca.modes.col(k).dot(planted.col(k))), 0.999) << "mode " << k;
    EXPECT_NEAR(pca.variances[k], sd[k] * sd[k], 0.1 * sd[k] * sd[k]) << "mode " << k;
  }
  EXPECT_GT(pca.explained(3), 0.99);
  // Negative control: a single mode cannot explain the planted three.
  EXPECT_LT(pca.explained(1), 0.70);
  const Eigen::VectorXd sample = samples.row(7).transpose();
  EXPECT_LT((pca.reconstruct(pca.project(sample)) - sample).norm(), 0.3);
}

}  // namespace
}  // namespace likeness::motion
