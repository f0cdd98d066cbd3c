// The evaluation's measures on planted signals: each test knows the answer in advance, and the
// negative controls show that the measure moves when the signal does.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "avatar/eval/metrics.h"

namespace likeness::eval {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A speech-like aperture: a few syllables of different height on a baseline, 75 frames.
std::vector<double> syllables(int frames, double phase = 0.0) {
  std::vector<double> a(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    const double t = f + phase;
    a[size_t(f)] = 0.02 + 0.15 * std::pow(std::sin(0.35 * t), 2) * (1.0 + 0.5 * std::sin(0.07 * t));
  }
  return a;
}

// A shape with the iBUG layout's eyes at (+-0.5, 0) and a mouth whose inner lips open by `gap`.
Eigen::Matrix2Xd face(double gap) {
  Eigen::Matrix2Xd s = Eigen::Matrix2Xd::Zero(2, 68);
  for (int i = 36; i < 42; ++i) s.col(i) << -0.5, 0.0;
  for (int i = 42; i < 48; ++i) s.col(i) << 0.5, 0.0;
  for (int i = 48; i < 68; ++i) s.col(i) << 0.05 * (i - 58), 1.2;
  for (int i : {61, 62, 63}) s(1, i) = 1.2 - gap / 2;
  for (int i : {65, 66, 67}) s(1, i) = 1.2 + gap / 2;
  return s;
}

TEST(EvalMetrics, PearsonOfASignalWithItselfIsOne) {
  const auto a = syllables(75);
  EXPECT_NEAR(pearson_r(a, a), 1.0, 1e-12);
}

TEST(EvalMetrics, PearsonIsBlindToOffsetAndScaleButNotToSign) {
  const auto a = syllables(75);
  std::vector<double> b, c;
  for (double v : a) b.push_back(3.0 * v + 0.4), c.push_back(-v);
  EXPECT_NEAR(pearson_r(a, b), 1.0, 1e-12);
  EXPECT_NEAR(pearson_r(a, c), -1.0, 1e-12);
}

TEST(EvalMetrics, PearsonOfIndependentNoiseIsNearZero) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n;
  std::vector<double> a(5000), b(5000);
  for (size_t i = 0; i < a.size(); ++i) a[i] = n(rng), b[i] = n(rng);
  EXPECT_LT(std::abs(pearson_r(a, b)), 0.05);  // 1/sqrt(5000) = 0.014 standard error
}

TEST(EvalMetrics, PearsonIsUndefinedForAConstantOrTooShortSeries) {
  const auto a = syllables(75);
  const std::vector<double> flat(75, 0.3);
  EXPECT_TRUE(std::isnan(pearson_r(a, flat)));
  EXPECT_TRUE(std::isnan(pearson_r(std::vector<double>{1, 2}, std::vector<double>{2, 1})));
  EXPECT_TRUE(std::isnan(pearson_r(a, std::vector<double>(74, 1.0))));  // different lengths
}

TEST(EvalMetrics, PearsonSkipsLostFrames) {
  auto a = syllables(75);
  auto b = a;
  for (int f : {3, 30, 31, 60}) b[size_t(f)] = kNaN;
  EXPECT_NEAR(pearson_r(a, b), 1.0, 1e-12);
  // Negative control: the same frames holding garbage instead of NaN do lower r.
  for (int f : {3, 30, 31, 60}) b[size_t(f)] = 1.0;
  EXPECT_LT(pearson_r(a, b), 0.8);
}

TEST(EvalMetrics, ShiftedCopyGivesThePlantedLagInWholeFrames) {
  const auto real = syllables(90);
  for (int planted : {-3, -1, 0, 2, 4}) {
    // predicted[t + planted] = real[t]: the prediction comes `planted` frames late.
    std::vector<double> predicted(90);
    for (int t = 0; t < 90; ++t) predicted[size_t(t)] = syllables(1, double(t - planted))[0];
    const auto lag = best_lag_frames(predicted, real, 8);
    ASSERT_TRUE(lag.has_value());
    EXPECT_NEAR(*lag, planted, 0.1) << "planted " << planted;
  }
}

TEST(EvalMetrics, HalfFrameShiftIsResolvedBelowAFrame) {
  const auto real = syllables(90);
  const auto late = syllables(90, -0.5);  // late[t] = real signal at t - 0.5: half a frame late
  const auto lag = best_lag_frames(late, real, 8);
  ASSERT_TRUE(lag.has_value());
  EXPECT_NEAR(*lag, 0.5, 0.15);  // 20 ms at 25 fps, within 6 ms
}

TEST(EvalMetrics, LagIsUndefinedForAStaticPrediction) {
  EXPECT_FALSE(best_lag_frames(std::vector<double>(75, 0.1), syllables(75), 8).has_value());
}

TEST(EvalMetrics, MedianAndPercentile) {
  EXPECT_DOUBLE_EQ(median({5, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(percentile({0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100}, 90), 90.0);
  EXPECT_DOUBLE_EQ(percentile({0, 10}, 90), 9.0);
  EXPECT_DOUBLE_EQ(median({kNaN, 2.0, kNaN}), 2.0);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(EvalMetrics, MouthErrorOfAKnownOffset) {
  const Eigen::Matrix2Xd a = face(0.1);
  Eigen::Matrix2Xd b = a;
  b.middleCols(kMouthFirst, kMouthPoints).row(0).array() += 0.03;
  b.middleCols(kMouthFirst, kMouthPoints).row(1).array() += 0.04;  // 0.05 IOD per point
  EXPECT_NEAR(mouth_squared_error(a, b), 20 * 0.05 * 0.05, 1e-12);
  EXPECT_NEAR(std::sqrt(mouth_squared_error(a, b) / kMouthPoints), 0.05, 1e-12);
  // Points outside the mouth do not count.
  Eigen::Matrix2Xd c = a;
  c.leftCols(48).array() += 1.0;
  EXPECT_DOUBLE_EQ(mouth_squared_error(a, c), 0.0);
}

TEST(EvalMetrics, ApertureIsTheInnerLipGapInIod) {
  EXPECT_NEAR(inner_lip_aperture(face(0.12)), 0.12, 1e-6);
  EXPECT_NEAR(inner_lip_aperture(face(0.0)), 0.0, 1e-6);
  EXPECT_NEAR(inner_lip_aperture(face(-0.02)), -0.02, 1e-6);  // crossed lips stay signed
}

TEST(EvalMetrics, ClosureWindowIsWidenedBy40ms) {
  // Real lips close (0.0) at frames 10-11; a prediction that closes at frame 13 (one frame past
  // the segment end 0.48 s + 40 ms = frame 13) counts, at frame 14 it does not.
  std::vector<double> real(30, 0.15), predicted(30, 0.15);
  real[10] = real[11] = 0.0;
  const Segment segment{0.40, 0.48};  // frames 10..12
  predicted[13] = 0.015;
  EXPECT_EQ(closure_reached(predicted, real, 25.0, segment), std::optional<bool>(true));
  predicted[13] = 0.15;
  predicted[14] = 0.015;
  EXPECT_EQ(closure_reached(predicted, real, 25.0, segment), std::optional<bool>(false));
  // Tolerance 0.02 IOD: 0.021 above the real minimum is not closed.
  predicted.assign(30, 0.15);
  predicted[11] = 0.021;
  EXPECT_EQ(closure_reached(predicted, real, 25.0, segment), std::optional<bool>(false));
  predicted[11] = 0.019;
  EXPECT_EQ(closure_reached(predicted, real, 25.0, segment), std::optional<bool>(true));
}

TEST(EvalMetrics, ClosureWithoutUsableFramesIsUndefined) {
  std::vector<double> real(30, kNaN), predicted(30, 0.0);
  EXPECT_FALSE(closure_reached(predicted, real, 25.0, {0.40, 0.48}).has_value());
  EXPECT_FALSE(closure_reached(predicted, std::vector<double>(30, 0.1), 25.0, {5.0, 5.1}).has_value());
}

}  // namespace
}  // namespace likeness::eval
