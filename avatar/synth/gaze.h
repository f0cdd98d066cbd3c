#pragma once
// Eye gaze (paper, section 5.2, which uses the stochastic model of Lee, Badler and Badler, "Eyes
// Alive", SIGGRAPH 2002 / ACM TOG 21(3):637-644). The structure of that model:
//
//   * two gaze states, mutual gaze (looking at the listener, here the camera: yaw = pitch = 0)
//     and gaze away; the eyes alternate, a saccade away from mutual gaze and one back;
//   * the time spent in a state (the inter-saccadic interval) depends on the state and on the
//     conversational mode, talking or listening;
//   * a saccade away has a magnitude A from the fit of the percentage of saccades of magnitude A,
//     P = 15.7 exp(-A / 6.9), drawn by inversion as A = -6.9 ln(P / 15.7) with P ~ U(0, 15) %,
//     and a direction from an 8-bin table (0 deg = right, 90 deg = up, 45 deg steps);
//   * a saccade lasts D = D0 + d A (the main sequence: D0 = 25 ms, d = 2.4 ms/deg), moving along
//     a minimum-jerk profile (Eyes Alive fits a polynomial velocity curve; minimum jerk has the
//     same bell-shaped velocity and is used here as the approximation).
//
// Parameters and how sure they are (the paper itself was not at hand; see the module README):
//   - magnitude fit (15.7, 6.9) and main sequence (25 ms + 2.4 ms/deg): from the paper as
//     quoted by several independent implementations;
//   - direction percentages 15.54 (0 deg) 6.46 17.69 7.44 16.80 7.89 20.38 7.79 (315 deg):
//     recalled from the paper's table; they sum to 100 and match a secondary summary (down ~20%,
//     up ~18%, left ~17%, right ~16%, diagonals 6-8%);
//   - interval means (talking: mutual 3.13 s, away 0.93 s; listening: mutual 7.92 s, away
//     0.43 s) match a secondary summary of the paper; the standard deviations (3.16, 0.80, 1.57,
//     0.24 s) are recalled from the paper's Gaussian fits and are approximate. The paper fits
//     Gaussians; a Gaussian with its standard deviation near its mean (talking, mutual) puts a
//     sixth of its mass below 0.1 s, so the intervals here are log-normal with the same mean and
//     standard deviation (moment matched), floored at min_interval.
//   - max_magnitude (25 deg, larger draws are redrawn, about 3% of them) is this module's
//     choice: beyond that a person turns the head, which this avatar does not.
//
// Angles: yaw > 0 is a gaze to the right in the image (the viewer's right, the avatar's left),
// pitch > 0 is up, both in degrees of eyeball rotation from looking straight at the camera.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "avatar/speech/phone_timing.h"

namespace likeness::synth {

enum class GazeMode { kTalking, kListening };

struct ModeSpan {
  double start = 0.0, end = 0.0;  // seconds
  GazeMode mode = GazeMode::kTalking;
};

struct IntervalStats {
  double mean = 1.0;    // s
  double stddev = 0.5;  // s
};

struct GazeParams {
  double magnitude_peak = 15.7;          // percent (the fit's P at A = 0)
  double magnitude_scale = 6.9;          // degrees
  double magnitude_percent_max = 15.0;   // P ~ U(0, this)
  double max_magnitude = 25.0;           // degrees, larger draws are redrawn
  std::array<double, 8> direction_percent = {15.54, 6.46, 17.69, 7.44, 16.80, 7.89, 20.38, 7.79};
  double duration_base = 0.025;          // s, D0
  double duration_per_degree = 0.0024;   // s per degree, d
  IntervalStats talking_mutual{3.13, 3.16};
  IntervalStats talking_away{0.93, 0.80};
  IntervalStats listening_mutual{7.92, 1.57};
  IntervalStats listening_away{0.43, 0.24};
  double min_interval = 0.1;  // s, the floor of a fixation
};

struct Saccade {
  double start = 0.0;     // s
  double duration = 0.0;  // s, main sequence
  double from_yaw = 0.0, from_pitch = 0.0, to_yaw = 0.0, to_pitch = 0.0;  // degrees
  bool away = false;      // true: from mutual gaze away; false: back to mutual gaze
  GazeMode mode = GazeMode::kTalking;  // the mode of the fixation that ended with it
};

struct GazeAngles {
  double yaw = 0.0, pitch = 0.0;
};

// Throws likeness::Error when a parameter is out of range.
void validate(const GazeParams& params);

// The mode at time t: the span containing it, `fallback` outside every span.
GazeMode mode_at(std::span<const ModeSpan> modes, double t, GazeMode fallback = GazeMode::kListening);

// Talking from the first non-SIL phone to the last, except silences of at least
// `listening_pause` seconds, which (like the lead-in and the tail) are listening.
std::vector<ModeSpan> modes_from_timing(const speech::PhoneTiming& timing, double listening_pause = 1.0);

// The saccades over [0, total_seconds), starting in mutual gaze. Each fixation's interval is
// drawn for the mode at its start. Deterministic in `seed`.
std::vector<Saccade> gaze_schedule(double total_seconds, std::span<const ModeSpan> modes,
                                   const GazeParams& params, std::uint32_t seed);

// The gaze at time t (saccades in order, as gaze_schedule makes them).
GazeAngles gaze_at(std::span<const Saccade> saccades, double t);

// Per frame f (time f / fps).
std::vector<GazeAngles> gaze_frames(std::span<const Saccade> saccades, double fps, int frames);

// The main-sequence duration of a saccade of `magnitude` degrees.
double saccade_duration(const GazeParams& params, double magnitude);

}  // namespace likeness::synth
