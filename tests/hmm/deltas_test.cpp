// Regression deltas are exact derivatives of a planted quadratic away from the ends, and follow
// the clamped formula at the ends.
#include <gtest/gtest.h>

#include "avatar/hmm/deltas.h"

namespace likeness::hmm {
namespace {

TEST(Deltas, ExactOnAPlantedQuadraticAwayFromTheEnds) {
  // Column d: c_t = a_d + b_d t + q_d t^2.
  const Eigen::Vector3d a(1.0, -2.0, 0.5), b(0.3, 1.5, -0.7), q(0.02, -0.1, 0.0);
  const int frames = 20;
  Eigen::MatrixXd c(frames, 3);
  for (int t = 0; t < frames; ++t) c.row(t) = (a + b * t + q * (t * t)).transpose();
  const Eigen::MatrixXd out = append_deltas(c);
  ASSERT_EQ(out.rows(), frames);
  ASSERT_EQ(out.cols(), 9);
  EXPECT_EQ(out.leftCols(3), c);
  // First derivatives need t +- 2 inside; second derivatives (a regression of the first) t +- 4.
  for (int t = 2; t < frames - 2; ++t)
    EXPECT_LT((out.row(t).segment(3, 3).transpose() - (b + 2.0 * q * t)).cwiseAbs().maxCoeff(), 1e-12) << t;
  for (int t = 4; t < frames - 4; ++t)
    EXPECT_LT((out.row(t).segment(6, 3).transpose() - 2.0 * q).cwiseAbs().maxCoeff(), 1e-12) << t;
}

TEST(Deltas, EndsAreClamped) {
  Eigen::MatrixXd c(5, 1);
  c << 1.0, 2.0, 4.0, 8.0, 16.0;
  const Eigen::MatrixXd d = regression_deltas(c);
  // t = 0: c_{-1} = c_{-2} = c_0, so d = (1 (c1 - c0) + 2 (c2 - c0)) / 10.
  EXPECT_DOUBLE_EQ(d(0, 0), (1.0 * (2.0 - 1.0) + 2.0 * (4.0 - 1.0)) / 10.0);
  EXPECT_DOUBLE_EQ(d(1, 0), (1.0 * (4.0 - 1.0) + 2.0 * (8.0 - 1.0)) / 10.0);
  EXPECT_DOUBLE_EQ(d(4, 0), (1.0 * (16.0 - 8.0) + 2.0 * (16.0 - 4.0)) / 10.0);
  // A constant has zero derivatives everywhere, ends included.
  EXPECT_EQ(regression_deltas(Eigen::MatrixXd::Constant(3, 2, 7.0)), Eigen::MatrixXd::Zero(3, 2));
  EXPECT_EQ(regression_deltas(Eigen::MatrixXd(0, 2)).rows(), 0);
}

}  // namespace
}  // namespace likeness::hmm
