// Eyes Alive gaze: seeded, main-sequence durations, the magnitude and direction distributions,
// and talking and listening modes that differ as the parameters say.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "avatar/common/error.h"
#include "avatar/synth/gaze.h"

namespace likeness::synth {
namespace {

std::vector<Saccade> run(GazeMode mode, double seconds, std::uint32_t seed) {
  const std::vector<ModeSpan> modes = {{0.0, seconds, mode}};
  return gaze_schedule(seconds, modes, GazeParams{}, seed);
}

struct Statistics {
  double mean_mutual = 0.0, mean_away = 0.0;  // fixation lengths, s
  double away_fraction = 0.0;                 // of the time, fixations away
  double saccades_per_minute = 0.0;
};

Statistics statistics(const std::vector<Saccade>& saccades) {
  Statistics s;
  double mutual = 0.0, away = 0.0;
  int mutual_count = 0, away_count = 0;
  // Fixation k runs from the end of saccade k-1 (0 s for the first) to the start of saccade k.
  for (size_t k = 1; k < saccades.size(); ++k) {
    const double length = saccades[k].start - (saccades[k - 1].start + saccades[k - 1].duration);
    (saccades[k].away ? mutual : away) += length;
    ++(saccades[k].away ? mutual_count : away_count);
  }
  s.mean_mutual = mutual / mutual_count;
  s.mean_away = away / away_count;
  s.away_fraction = away / (saccades.back().start - saccades.front().start);
  s.saccades_per_minute = 60.0 * static_cast<double>(saccades.size()) / saccades.back().start;
  return s;
}

TEST(Gaze, SeedsAreReproducibleAndDistinct) {
  const auto a = run(GazeMode::kTalking, 300.0, 3u), b = run(GazeMode::kTalking, 300.0, 3u);
  const auto c = run(GazeMode::kTalking, 300.0, 4u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].start, b[k].start);
    EXPECT_EQ(a[k].to_yaw, b[k].to_yaw);
    EXPECT_EQ(a[k].to_pitch, b[k].to_pitch);
  }
  ASSERT_FALSE(c.empty());
  EXPECT_NE(a.front().start, c.front().start);
  // Seed 1's first saccade, pinned (synth::Random is the same with every standard library):
  // with no talking spans (listening throughout), a 7.5 s mutual gaze, then 0.32 deg straight up.
  const std::vector<Saccade> first = gaze_schedule(10.0, {}, GazeParams{}, 1u);
  ASSERT_FALSE(first.empty());
  EXPECT_NEAR(first[0].start, 7.4805851054076946, 1e-12);
  EXPECT_EQ(first[0].to_yaw, 0.0);
  EXPECT_NEAR(first[0].to_pitch, 0.31550175901379784, 1e-12);
}

TEST(Gaze, TalkingAndListeningDifferAsDesigned) {
  const GazeParams p;
  const Statistics talking = statistics(run(GazeMode::kTalking, 40000.0, 1u));
  const Statistics listening = statistics(run(GazeMode::kListening, 40000.0, 1u));
  // The fixation lengths follow the parameters of each mode (log-normal, moment matched).
  EXPECT_NEAR(talking.mean_mutual, p.talking_mutual.mean, 0.05 * p.talking_mutual.mean);
  EXPECT_NEAR(talking.mean_away, p.talking_away.mean, 0.05 * p.talking_away.mean);
  EXPECT_NEAR(listening.mean_mutual, p.listening_mutual.mean, 0.05 * p.listening_mutual.mean);
  EXPECT_NEAR(listening.mean_away, p.listening_away.mean, 0.05 * p.listening_away.mean);
  // A listener holds mutual gaze longer and looks away less, so the eyes move less often.
  EXPECT_GT(listening.mean_mutual, 2.0 * talking.mean_mutual);
  EXPECT_GT(talking.away_fraction, 2.0 * listening.away_fraction);
  EXPECT_GT(talking.saccades_per_minute, 1.5 * listening.saccades_per_minute);
}

TEST(Gaze, MagnitudesDirectionsAndTheMainSequence) {
  const GazeParams p;
  const std::vector<Saccade> saccades = run(GazeMode::kTalking, 40000.0, 9u);
  int away = 0, below15 = 0;
  std::array<int, 8> bins{};
  for (const Saccade& s : saccades) {
    const double magnitude = std::hypot(s.to_yaw - s.from_yaw, s.to_pitch - s.from_pitch);
    EXPECT_NEAR(s.duration, 0.025 + 0.0024 * magnitude, 1e-12);
    if (!s.away) {
      EXPECT_EQ(s.to_yaw, 0.0);  // back to mutual gaze
      EXPECT_EQ(s.to_pitch, 0.0);
      continue;
    }
    EXPECT_EQ(s.from_yaw, 0.0);
    EXPECT_LE(magnitude, p.max_magnitude);
    EXPECT_GT(magnitude, 0.3);  // the fit's smallest: -6.9 ln(15 / 15.7) = 0.31 deg
    ++away;
    below15 += magnitude < 15.0;
    const double angle = std::atan2(s.to_pitch, s.to_yaw) * 180.0 / std::numbers::pi;
    ++bins[static_cast<size_t>(std::lround((angle < 0 ? angle + 360.0 : angle) / 45.0)) % 8];
  }
  ASSERT_GT(away, 5000);
  // P(A < 15 | A <= 25) from the exponential fit: (1 - 15.7/15 e^(-15/6.9)) / (1 - 15.7/15 e^(-25/6.9)).
  const double tail15 = 15.7 / 15.0 * std::exp(-15.0 / 6.9), tail25 = 15.7 / 15.0 * std::exp(-25.0 / 6.9);
  EXPECT_NEAR(below15 / static_cast<double>(away), (1.0 - tail15) / (1.0 - tail25), 0.015);
  for (size_t b = 0; b < 8; ++b)
    EXPECT_NEAR(100.0 * bins[b] / away, p.direction_percent[b], 1.5) << "direction " << 45 * b << " deg";
}

TEST(Gaze, TrajectoryIsContinuousAndFixatesBetweenSaccades) {
  const std::vector<Saccade> saccades = run(GazeMode::kTalking, 120.0, 2u);
  ASSERT_GT(saccades.size(), 10u);
  EXPECT_EQ(gaze_at(saccades, 0.0).yaw, 0.0);
  for (const Saccade& s : saccades) {
    const GazeAngles before = gaze_at(saccades, s.start - 1e-9), after = gaze_at(saccades, s.start + s.duration);
    EXPECT_NEAR(before.yaw, s.from_yaw, 1e-6);
    EXPECT_NEAR(before.pitch, s.from_pitch, 1e-6);
    EXPECT_DOUBLE_EQ(after.yaw, s.to_yaw);
    EXPECT_DOUBLE_EQ(after.pitch, s.to_pitch);
  }
  // At 1 kHz no step exceeds what the fastest saccade moves in a millisecond (minimum jerk peaks
  // at 1.875 times the mean velocity; the largest mean velocity is 25 deg / 85 ms).
  const std::vector<GazeAngles> frames = gaze_frames(saccades, 1000.0, 120000);
  double largest = 0.0;
  for (size_t f = 1; f < frames.size(); ++f)
    largest = std::max(largest, std::hypot(frames[f].yaw - frames[f - 1].yaw, frames[f].pitch - frames[f - 1].pitch));
  EXPECT_LT(largest, 1.875 * 25.0 / 85.0 + 1e-6);
}

TEST(Gaze, ModesFromTiming) {
  speech::PhoneTiming t;
  t.phones = {{"SIL", 0, 0.0, 0.5}, {"B", 0, 0.5, 0.6}, {"SIL", 0, 0.6, 0.9},  // a short pause
              {"AA", 1, 0.9, 1.2},  {"SIL", 0, 1.2, 3.0},                      // a long one
              {"T", 0, 3.0, 3.1},   {"SIL", 0, 3.1, 3.5}};
  t.duration = 3.5;
  const std::vector<ModeSpan> spans = modes_from_timing(t, 1.0);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0].start, 0.5);
  EXPECT_EQ(spans[0].end, 1.2);
  EXPECT_EQ(spans[1].start, 3.0);
  EXPECT_EQ(spans[1].end, 3.1);
  EXPECT_EQ(mode_at(spans, 0.7), GazeMode::kTalking);
  EXPECT_EQ(mode_at(spans, 2.0), GazeMode::kListening);
  EXPECT_EQ(mode_at(spans, 0.1), GazeMode::kListening);
  EXPECT_EQ(mode_at(spans, 3.3), GazeMode::kListening);
}

TEST(Gaze, InvalidParametersAreErrors) {
  GazeParams p;
  p.direction_percent.fill(0.0);
  EXPECT_THROW(gaze_schedule(10.0, {}, p, 1u), Error);
  p = GazeParams{};
  p.talking_mutual.mean = 0.0;
  EXPECT_THROW(gaze_schedule(10.0, {}, p, 1u), Error);
  p = GazeParams{};
  p.max_magnitude = 0.1;
  EXPECT_THROW(gaze_schedule(10.0, {}, p, 1u), Error);
}

}  // namespace
}  // namespace likeness::synth
