// Blinks (paper, section 5.2): 200 ms each, a mean interval of 4 s, seeded.
#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "avatar/synth/blink.h"

namespace likeness::synth {
namespace {

TEST(Blink, MeanIntervalIsFourSecondsOverALongRun) {
  const BlinkParams params;
  const std::vector<Blink> blinks = blink_schedule(4.0 * 3000.0, params, 42u);  // about 3000 blinks
  ASSERT_GT(blinks.size(), 2000u);
  double shortest = 1e9;
  for (size_t k = 1; k < blinks.size(); ++k) shortest = std::min(shortest, blinks[k].start - blinks[k - 1].start);
  const double mean = (blinks.back().start - blinks.front().start) / static_cast<double>(blinks.size() - 1);
  EXPECT_NEAR(mean, 4.0, 0.15 * 4.0);
  EXPECT_NEAR(mean, 4.0, 0.05 * 4.0);  // the sampling error here is ~1.4%
  EXPECT_GE(shortest, params.min_interval);
  for (const Blink& b : blinks) EXPECT_EQ(b.duration, 0.2);
}

TEST(Blink, EachBlinkLastsTwoHundredMilliseconds) {
  const BlinkParams params;
  const double fps = 1000.0;
  const std::vector<Blink> blinks = blink_schedule(60.0, params, 7u);
  ASSERT_GE(blinks.size(), 8u);
  const int frames = 60000;
  const std::vector<double> w = blink_weights(blinks, params, fps, frames);
  // Runs of non-zero weight: one per blink, each 200 ms long to within a frame.
  std::vector<double> runs;
  for (int f = 0; f < frames;) {
    if (w[static_cast<size_t>(f)] == 0.0) {
      ++f;
      continue;
    }
    int g = f;
    while (g < frames && w[static_cast<size_t>(g)] > 0.0) ++g;
    runs.push_back((g - f) / fps);
    f = g;
  }
  ASSERT_EQ(runs.size(), blinks.size());
  for (const double run : runs) EXPECT_NEAR(run, 0.2, 1.5 / fps);
  for (const double v : w) EXPECT_TRUE(v >= 0.0 && v <= 1.0);
}

TEST(Blink, ProfileClosesFasterThanItOpensAndIsContinuous) {
  const BlinkParams p;
  EXPECT_EQ(blink_profile(p, 0.0), 0.0);
  EXPECT_EQ(blink_profile(p, 0.2), 0.0);
  EXPECT_EQ(blink_profile(p, -0.1), 0.0);
  EXPECT_EQ(blink_profile(p, 0.085), 1.0);  // closed from 75 to 100 ms
  EXPECT_NEAR(blink_profile(p, 0.0375), 0.5, 1e-12);  // half closed half-way through closing
  EXPECT_NEAR(blink_profile(p, 0.15), 0.5, 1e-12);    // half open half-way through opening
  double largest_step = 0.0;
  for (int k = 0; k < 20000; ++k)
    largest_step = std::max(largest_step, std::abs(blink_profile(p, (k + 1) * 1e-5) - blink_profile(p, k * 1e-5)));
  EXPECT_LT(largest_step, 1e-3);  // 10 us steps: no jump anywhere
}

TEST(Blink, EveryBlinkIsSeenClosedAtTwentyFiveFps) {
  const BlinkParams params;
  const std::vector<Blink> blinks = blink_schedule(2000.0, params, 5u);
  const int frames = 50000;
  const std::vector<double> w = blink_weights(blinks, params, 25.0, frames);
  for (const Blink& b : blinks) {
    double peak = 0.0;
    for (int f = static_cast<int>(b.start * 25.0); f <= static_cast<int>((b.start + b.duration) * 25.0) + 1; ++f)
      if (f < frames) peak = std::max(peak, w[static_cast<size_t>(f)]);
    if (b.start + b.duration < frames / 25.0) {
      EXPECT_GE(peak, 0.97) << b.start;
    }
  }
}

TEST(Blink, SeedsAreReproducibleAndDistinct) {
  const BlinkParams params;
  const auto starts = [&](std::uint32_t seed) {
    std::vector<double> out;
    for (const Blink& b : blink_schedule(120.0, params, seed)) out.push_back(b.start);
    return out;
  };
  EXPECT_EQ(starts(1u), starts(1u));
  EXPECT_NE(starts(1u), starts(2u));
  // The first onsets of seed 1, pinned: synth::Random draws the same numbers with every
  // standard library, so a change here is a change to the generator (a track made earlier
  // would no longer be reproduced from its seed).
  const std::vector<double> first = starts(1u);
  ASSERT_GE(first.size(), 3u);
  EXPECT_NEAR(first[0], 2.6188175117775563, 1e-12);
  EXPECT_NEAR(first[1], 7.4411932708174691, 1e-12);
  EXPECT_NEAR(first[2], 8.4415364148933989, 1e-12);
}

TEST(Blink, InvalidParametersAreErrors) {
  BlinkParams p;
  p.min_interval = 0.1;  // shorter than a blink
  EXPECT_THROW(blink_schedule(10.0, p, 1u), Error);
  p = BlinkParams{};
  p.mean_interval = 0.5;
  EXPECT_THROW(blink_schedule(10.0, p, 1u), Error);
  p = BlinkParams{};
  p.close_fraction = 0.9;
  EXPECT_THROW(blink_schedule(10.0, p, 1u), Error);
  EXPECT_THROW(blink_schedule(-1.0, BlinkParams{}, 1u), Error);
}

}  // namespace
}  // namespace likeness::synth
