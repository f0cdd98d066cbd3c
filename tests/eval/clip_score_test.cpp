// One clip's score on a planted track: a known face moved by known alphas of a planted
// landmark model, seen through a random head similarity per frame, as dlib pixels.
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "avatar/eval/clip_score.h"
#include "avatar/train/model_files.h"

namespace likeness::eval {
namespace {

struct Planted {
  train::LandmarkModel model;
  Eigen::MatrixXd alphas;  // 75 x 2, zero at frame 0 (the rest)
  capture::ClipTrack track;
};

Planted plant(unsigned seed = 3) {
  Planted p;
  const train::LandmarkModel committed =
      train::load_landmark_model(std::string(LIKENESS_SOURCE_DIR) + "/avatar/models/grid-s1/landmarks.txt");
  p.model.reference = committed.reference;
  // Two modes that leave the stable points (nose, eye corners) still, so normalisation recovers
  // the planted shape exactly: the jaw and lower lip down, the mouth corners out.
  p.model.modes = Eigen::MatrixXd::Zero(136, 2);
  for (int i : {5, 6, 7, 8, 9, 10, 11, 55, 56, 57, 58, 59, 64, 65, 66, 67}) p.model.modes(2 * i + 1, 0) = 1.0;
  for (int i : {48, 60}) p.model.modes(2 * i, 1) = -1.0;
  for (int i : {54, 64}) p.model.modes(2 * i, 1) = 1.0;
  p.model.modes.col(0).normalize();
  p.model.modes.col(1).normalize();
  p.model.variances = Eigen::VectorXd::Ones(2);
  p.model.total_variance = 2;

  p.alphas.resize(75, 2);
  for (int f = 0; f < 75; ++f) {
    const double speech = f >= 5 ? 1.0 : 0.0;
    p.alphas(f, 0) = speech * 0.4 * std::pow(std::sin(0.3 * (f - 5)), 2);
    p.alphas(f, 1) = speech * 0.1 * std::sin(0.17 * f);
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  p.track.clip_id = "planted";
  p.track.resize(75);
  for (int f = 0; f < 75; ++f) {
    const Eigen::VectorXd d = p.model.modes * p.alphas.row(f).transpose();
    Eigen::Matrix2Xd s = p.model.reference + Eigen::Map<const Eigen::Matrix2Xd>(d.data(), 2, 68);
    const double scale = 45.0 * (1.0 + 0.03 * n(rng)), angle = 0.05 * n(rng);
    s = ((scale * Eigen::Rotation2Dd(angle).toRotationMatrix() * s).colwise() +
         Eigen::Vector2d(180 + 3 * n(rng), 150 + 3 * n(rng)))
            .eval();
    p.track.status[size_t(f)] = capture::FrameStatus::kTracked;
    auto xy = p.track.frame(f);
    for (int i = 0; i < 68; ++i) xy[size_t(2 * i)] = float(s(0, i)), xy[size_t(2 * i + 1)] = float(s(1, i));
  }
  return p;
}

TEST(ClipScore, TheTrueAlphasScorePerfectly) {
  const Planted p = plant();
  const RealClip real = normalise_clip(p.track, p.model.reference);
  EXPECT_EQ(real.rest_frame, 0);
  const MethodScore s = score_method(real, p.model, p.alphas, {});
  EXPECT_EQ(s.frames_compared, 75);
  EXPECT_EQ(s.mouth_points, 75 * 20);
  EXPECT_LT(s.mouth_rmse_iod, 2e-5);  // float pixels: about 1e-6 IOD of rounding
  EXPECT_NEAR(s.aperture_r, 1.0, 1e-6);
  ASSERT_TRUE(s.lag_ms.has_value());
  EXPECT_NEAR(*s.lag_ms, 0.0, 1.0);
}

TEST(ClipScore, StaticFaceScoresTheMotionItMisses) {
  const Planted p = plant();
  const RealClip real = normalise_clip(p.track, p.model.reference);
  const MethodScore s = score_method(real, p.model, Eigen::MatrixXd::Zero(75, 2), {});
  // Expected: RMS over frames and mouth points of the planted displacement.
  double sum = 0;
  for (int f = 0; f < 75; ++f) {
    const Eigen::VectorXd d = p.model.modes * p.alphas.row(f).transpose();
    for (int i = 48; i < 68; ++i) sum += d(2 * i) * d(2 * i) + d(2 * i + 1) * d(2 * i + 1);
  }
  EXPECT_NEAR(s.mouth_rmse_iod, std::sqrt(sum / (75 * 20)), 2e-5);
  EXPECT_GT(s.mouth_rmse_iod, 0.02);
  EXPECT_TRUE(std::isnan(s.aperture_r));
  EXPECT_FALSE(s.lag_ms.has_value());
}

TEST(ClipScore, ALatePredictionShowsItsLag) {
  const Planted p = plant();
  const RealClip real = normalise_clip(p.track, p.model.reference);
  Eigen::MatrixXd late = Eigen::MatrixXd::Zero(75, 2);
  late.bottomRows(73) = p.alphas.topRows(73);  // two frames (80 ms) late
  const MethodScore s = score_method(real, p.model, late, {});
  ASSERT_TRUE(s.lag_ms.has_value());
  EXPECT_NEAR(*s.lag_ms, 80.0, 4.0);
  EXPECT_LT(s.aperture_r, 0.9);  // and r pays for it
}

TEST(ClipScore, ClosuresCountSegmentsWhereThePredictionCloses) {
  const Planted p = plant();
  const RealClip real = normalise_clip(p.track, p.model.reference);
  // Segments around the real minima of alpha 1 (sin^2 zero at f - 5 = k pi / 0.3).
  const std::vector<Segment> segments{{(5 + std::numbers::pi / 0.3) / 25 - 0.02, (5 + std::numbers::pi / 0.3) / 25 + 0.02},
                                      {(5 + 2 * std::numbers::pi / 0.3) / 25 - 0.02, (5 + 2 * std::numbers::pi / 0.3) / 25 + 0.02},
                                      {10.0, 10.1}};  // past the clip's end: no usable window
  const MethodScore exact = score_method(real, p.model, p.alphas, segments);
  EXPECT_EQ(exact.bilabial_segments, 2);
  EXPECT_EQ(exact.bilabial_closed, 2);
  // Negative control: a prediction held half open never closes.
  Eigen::MatrixXd open = p.alphas;
  open.col(0).setConstant(0.3);
  const MethodScore never = score_method(real, p.model, open, segments);
  EXPECT_EQ(never.bilabial_segments, 2);
  EXPECT_EQ(never.bilabial_closed, 0);
}

TEST(ClipScore, LostFramesAreLeftOutAndTheRestIsTheFirstUsableFrame) {
  Planted p = plant();
  for (int f : {0, 40}) {
    p.track.status[size_t(f)] = capture::FrameStatus::kLost;
    for (auto& v : p.track.frame(f)) v = 0.0f;
  }
  const RealClip real = normalise_clip(p.track, p.model.reference);
  EXPECT_EQ(real.rest_frame, 1);
  EXPECT_TRUE(std::isnan(real.aperture[40]));
  // Frame 1 is the rest: the alphas relative to it reproduce the track.
  Eigen::MatrixXd relative = p.alphas.rowwise() - p.alphas.row(1);
  const MethodScore s = score_method(real, p.model, relative, {});
  EXPECT_EQ(s.frames_compared, 73);
  EXPECT_LT(s.mouth_rmse_iod, 2e-5);
  EXPECT_NEAR(s.aperture_r, 1.0, 1e-6);
}

TEST(ClipScore, ShorterSynthesisComparesTheOverlap) {
  const Planted p = plant();
  const RealClip real = normalise_clip(p.track, p.model.reference);
  const MethodScore s = score_method(real, p.model, p.alphas.topRows(70), {});
  EXPECT_EQ(s.frames_compared, 70);
}

TEST(ClipScore, ATrackWithoutAnyFaceIsAnError) {
  capture::ClipTrack t;
  t.clip_id = "empty";
  t.resize(10);
  EXPECT_THROW(normalise_clip(t, plant().model.reference), Error);
}

}  // namespace
}  // namespace likeness::eval
