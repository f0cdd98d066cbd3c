// The MLPG solver: band Cholesky against a dense factorisation, the windows against training's
// delta features, and a planted trajectory recovered exactly from consistent observations.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "avatar/common/error.h"
#include "avatar/hmm/deltas.h"
#include "avatar/synth/band_cholesky.h"
#include "avatar/synth/mlpg.h"

namespace likeness::synth {
namespace {

// A random SPD band matrix: 0.5 I plus rank-one terms r r^T, each r on bandwidth + 1
// consecutive entries (so the sum stays within the band).
SymmetricBand random_spd_band(Eigen::Index n, Eigen::Index bandwidth, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  SymmetricBand a(n, bandwidth);
  for (Eigen::Index i = 0; i < n; ++i) a.at(i, i) += 0.5;
  for (Eigen::Index start = 0; start + bandwidth < n; ++start) {
    Eigen::VectorXd r(bandwidth + 1);
    for (Eigen::Index k = 0; k <= bandwidth; ++k) r[k] = normal(rng);
    for (Eigen::Index i = 0; i <= bandwidth; ++i)
      for (Eigen::Index j = 0; j <= i; ++j) a.at(start + i, start + j) += r[i] * r[j];
  }
  return a;
}

TEST(BandCholesky, MatchesADenseSolve) {
  for (const auto& [n, bw] : {std::pair<Eigen::Index, Eigen::Index>{60, 8}, {9, 8}, {30, 1}, {5, 0}}) {
    const SymmetricBand a = random_spd_band(n, bw, 7u + static_cast<unsigned>(n));
    const Eigen::MatrixXd dense = a.dense();
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    const Eigen::VectorXd x = solve_band_spd(a, b);
    const Eigen::LLT<Eigen::MatrixXd> llt(dense);
    ASSERT_EQ(llt.info(), Eigen::Success);
    EXPECT_LT((x - llt.solve(b)).norm(), 1e-9 * (1.0 + x.norm())) << n << " " << bw;
    EXPECT_LT((dense * x - b).norm(), 1e-9 * b.norm());
    // The factor reproduces A.
    const Eigen::MatrixXd l = band_cholesky(a).dense().triangularView<Eigen::Lower>();
    EXPECT_LT((l * l.transpose() - dense).norm(), 1e-9 * dense.norm());
  }
}

TEST(BandCholesky, NotPositiveDefiniteIsAnError) {
  SymmetricBand a(3, 1);
  a.at(0, 0) = 1.0, a.at(1, 1) = 1.0, a.at(2, 2) = 1.0;
  a.at(1, 0) = 2.0;  // [[1 2] [2 1]] has eigenvalue -1
  EXPECT_THROW(band_cholesky(a), Error);
}

TEST(Mlpg, WindowsAreTrainingsDeltaFeatures) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (const Eigen::Index frames : {1, 2, 3, 5, 40}) {
    Eigen::VectorXd c(frames);
    for (Eigen::Index t = 0; t < frames; ++t) c[t] = normal(rng);
    const Eigen::MatrixXd training = hmm::append_deltas(c);  // T x 3, clamped ends
    EXPECT_LT((apply_windows(c, make_windows(frames)) - training).cwiseAbs().maxCoeff(), 1e-12) << frames;
  }
}

TEST(Mlpg, DeltaDeltaReachesFourWindowsAndTheBandIsThatWide) {
  const Windows windows = make_windows(30);
  EXPECT_EQ(windows.bandwidth, 8);
  const std::vector<WindowRow>& first = windows.delta;
  const std::vector<WindowRow>& second = windows.delta_delta;
  EXPECT_EQ(first[15].front().first, 13);
  EXPECT_EQ(first[15].back().first, 17);
  EXPECT_EQ(second[15].front().first, 11);
  EXPECT_EQ(second[15].back().first, 19);
  double sum = 0.0;
  for (const auto& [frame, coefficient] : second[15]) sum += coefficient;
  EXPECT_NEAR(sum, 0.0, 1e-15);  // a constant has no second derivative
  EXPECT_EQ(windows.spline[0], (WindowRow{{0, -1.0}, {1, 1.0}}));  // clamped: c1 - 2 c0 + c0
  EXPECT_EQ(windows.spline[15], (WindowRow{{14, 1.0}, {15, -2.0}, {16, 1.0}}));
}

TEST(Mlpg, TheRegressionDeltaIsBlindNearSevenHertzAndTheSplineIsNot) {
  // c_t = cos(w t) with cos w = -1/4 has zero regression delta and delta-delta away from the
  // ends; the plain second difference sees it as (2 cos w - 2) c_t.
  const double w = std::acos(-0.25);
  const Eigen::Index frames = 60;
  Eigen::VectorXd c(frames);
  for (Eigen::Index t = 0; t < frames; ++t) c[t] = std::cos(w * static_cast<double>(t));
  const Windows windows = make_windows(frames);
  const Eigen::MatrixXd o = apply_windows(c, windows);
  for (Eigen::Index t = 8; t < frames - 8; ++t) {
    EXPECT_NEAR(o(t, kDelta), 0.0, 1e-12);
    EXPECT_NEAR(o(t, kDeltaDelta), 0.0, 1e-12);
    double spline = 0.0;
    for (const auto& [frame, coefficient] : windows.spline[static_cast<size_t>(t)]) spline += coefficient * c[frame];
    EXPECT_NEAR(spline, (2.0 * std::cos(w) - 2.0) * c[t], 1e-12);
  }
}

TEST(Mlpg, RecoversAPlantedTrajectoryFromConsistentObservations) {
  // If the per-frame means are exactly W c, the ML trajectory is c whatever the precisions.
  const Eigen::Index frames = 80;
  Eigen::VectorXd truth(frames);
  for (Eigen::Index t = 0; t < frames; ++t) truth[t] = std::sin(0.15 * static_cast<double>(t)) + 0.3 * std::cos(0.4 * static_cast<double>(t));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(0.5, 20.0);
  Eigen::MatrixXd precisions(frames, 3);
  for (Eigen::Index t = 0; t < frames; ++t)
    for (int s = 0; s < 3; ++s) precisions(t, s) = uniform(rng);
  const Windows windows = make_windows(frames, hmm::kDeltaWindow, 0.0);  // pure ML
  const Eigen::VectorXd c = mlpg(apply_windows(truth, windows), precisions, windows);
  EXPECT_LT((c - truth).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Mlpg, WithoutDynamicsItIsTheStaticMeans) {
  const Eigen::Index frames = 20;
  Eigen::MatrixXd means = Eigen::MatrixXd::Random(frames, 3);
  Eigen::MatrixXd precisions = Eigen::MatrixXd::Ones(frames, 3);
  precisions.col(kDelta).setZero();
  precisions.col(kDeltaDelta).setZero();
  const Windows windows = make_windows(frames);
  EXPECT_LT((mlpg(means, precisions, windows) - means.col(kStatic)).cwiseAbs().maxCoeff(), 1e-14);
  // Negative control: with dynamics the same means give something else.
  precisions.col(kDelta).setConstant(4.0);
  EXPECT_GT((mlpg(means, precisions, windows) - means.col(kStatic)).cwiseAbs().maxCoeff(), 0.05);
}

}  // namespace
}  // namespace likeness::synth
