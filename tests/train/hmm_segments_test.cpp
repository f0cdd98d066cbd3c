// Segmented HMM training data: the upsampling passes through every video frame and reproduces
// smooth motion, and each phone's segment holds exactly the frames inside its acoustic times.
#include <gtest/gtest.h>

#include <cmath>

#include "avatar/train/hmm_segments.h"

namespace likeness::train {
namespace {

TEST(UpsampleFrames, PassesThroughTheFramesAndFollowsACubic) {
  // A cubic in time is reproduced exactly by Catmull-Rom only where it is linear; a smooth sine
  // sampled at 25 fps must come back within the interpolation error of its curvature.
  const int t = 50, factor = 4;
  Eigen::MatrixXd frames(t, 2);
  for (int i = 0; i < t; ++i) frames.row(i) << 0.3 * i - 1.0, std::sin(2.0 * M_PI * 2.0 * i / 25.0);  // 2 Hz
  const Eigen::MatrixXd fine = upsample_frames(frames, factor);
  ASSERT_EQ(fine.rows(), (t - 1) * factor + 1);
  for (int i = 0; i < t; ++i) EXPECT_EQ(fine.row(i * factor), frames.row(i)) << i;
  double worst_line = 0.0, worst_sine = 0.0;
  for (Eigen::Index j = factor; j + factor < fine.rows(); ++j) {  // away from the repeated ends
    const double time = double(j) / factor;
    worst_line = std::max(worst_line, std::abs(fine(j, 0) - (0.3 * time - 1.0)));
    worst_sine = std::max(worst_sine, std::abs(fine(j, 1) - std::sin(2.0 * M_PI * 2.0 * time / 25.0)));
  }
  EXPECT_LT(worst_line, 1e-12);
  EXPECT_LT(worst_sine, 0.01);  // linear interpolation would be off by up to 0.03 here
  // Negative control: a factor-4 nearest-neighbour hold is far off the sine.
  EXPECT_GT(std::abs(fine(2, 1) - frames(0, 1)), 0.1);
}

TEST(UpsampleFrames, EdgeCases) {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Constant(1, 3, 2.0);
  EXPECT_EQ(upsample_frames(one, 4), one);
  EXPECT_THROW(upsample_frames(one, 0), std::invalid_argument);
}

TEST(PhoneSegments, EachPhoneGetsTheFramesOfItsTimes) {
  Eigen::MatrixXd features(100, 1);
  for (int i = 0; i < 100; ++i) features(i, 0) = i;
  speech::PhoneTiming timing;
  timing.phones = {{"SIL", 0, 0.0, 0.25}, {"B", 0, 0.25, 0.28}, {"AA", 1, 0.28, 0.5}, {"SIL", 0, 0.5, 1.5}};
  timing.duration = 1.5;
  const auto segments = phone_segments("clip", features, 100.0, timing, {"SIL", "B", "AA1", "SIL"});
  ASSERT_EQ(segments.size(), 4u);
  EXPECT_EQ(segments[0].observations.rows(), 25);
  EXPECT_EQ(segments[1].observations.rows(), 3);
  EXPECT_EQ(segments[1].observations(0, 0), 25.0);
  EXPECT_EQ(segments[2].models, std::vector<std::string>{"AA1"});
  EXPECT_EQ(segments[2].observations(0, 0), 28.0);
  EXPECT_EQ(segments[3].observations.rows(), 50);  // cut at the end of the video
  EXPECT_EQ(segments[1].id, "clip#1");
  // A phone entirely after the video has no frames and is dropped.
  timing.phones.push_back({"M", 0, 1.5, 1.6});
  EXPECT_EQ(phone_segments("clip", features, 100.0, timing, {"SIL", "B", "AA1", "SIL", "M"}).size(), 4u);
  EXPECT_THROW(phone_segments("clip", features, 100.0, timing, {"SIL"}), std::invalid_argument);
}

}  // namespace
}  // namespace likeness::train
