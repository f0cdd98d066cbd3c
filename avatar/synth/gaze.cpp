#include "avatar/synth/gaze.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <string>

#include "avatar/common/error.h"
#include "avatar/speech/phone_set.h"
#include "avatar/synth/random.h"

namespace likeness::synth {
namespace {

// Unit vectors of the 8 direction bins (0 deg = right, counter-clockwise), exact on the axes.
constexpr double kHalfSqrt2 = 0.70710678118654752440;
constexpr std::array<std::pair<double, double>, 8> kDirections = {{{1.0, 0.0},
                                                                    {kHalfSqrt2, kHalfSqrt2},
                                                                    {0.0, 1.0},
                                                                    {-kHalfSqrt2, kHalfSqrt2},
                                                                    {-1.0, 0.0},
                                                                    {-kHalfSqrt2, -kHalfSqrt2},
                                                                    {0.0, -1.0},
                                                                    {kHalfSqrt2, -kHalfSqrt2}}};

const IntervalStats& interval_stats(const GazeParams& p, GazeMode mode, bool mutual) {
  if (mode == GazeMode::kTalking) return mutual ? p.talking_mutual : p.talking_away;
  return mutual ? p.listening_mutual : p.listening_away;
}

// Log-normal with the given mean and standard deviation.
double log_normal(Random& random, const IntervalStats& stats) {
  if (stats.stddev == 0.0) return stats.mean;
  const double cv = stats.stddev / stats.mean;
  const double sigma2 = std::log1p(cv * cv);
  return std::exp(random.normal(std::log(stats.mean) - 0.5 * sigma2, std::sqrt(sigma2)));
}

double draw_magnitude(Random& random, const GazeParams& p) {
  for (;;) {
    const double percent = p.magnitude_percent_max * random.uniform_open_low();
    const double magnitude = -p.magnitude_scale * std::log(percent / p.magnitude_peak);
    if (magnitude <= p.max_magnitude) return magnitude;
  }
}

// Minimum-jerk position profile on [0, 1]: zero velocity and acceleration at both ends.
double minimum_jerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

}  // namespace

void validate(const GazeParams& p) {
  const auto bad = [](const std::string& why) { throw Error("gaze parameters: " + why); };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(p.magnitude_peak) || !positive(p.magnitude_scale) || !positive(p.magnitude_percent_max) ||
      p.magnitude_percent_max > p.magnitude_peak)
    bad("the magnitude fit needs peak, scale > 0 and 0 < the largest percentage <= peak");
  const double smallest = -p.magnitude_scale * std::log(p.magnitude_percent_max / p.magnitude_peak);
  if (!std::isfinite(p.max_magnitude) || !(p.max_magnitude > smallest))
    bad("the largest magnitude must exceed the smallest the fit gives (" + std::to_string(smallest) + " deg)");
  double total = 0.0;
  for (const double w : p.direction_percent) {
    if (!std::isfinite(w) || w < 0.0) bad("direction percentages must be >= 0");
    total += w;
  }
  if (!(total > 0.0)) bad("the direction percentages sum to 0");
  if (!std::isfinite(p.duration_base) || p.duration_base < 0.0 || !std::isfinite(p.duration_per_degree) ||
      p.duration_per_degree < 0.0 || !(p.duration_base + p.duration_per_degree > 0.0))
    bad("the main-sequence duration must be D0 >= 0, d >= 0, not both 0");
  for (const IntervalStats* s : {&p.talking_mutual, &p.talking_away, &p.listening_mutual, &p.listening_away})
    if (!positive(s->mean) || !std::isfinite(s->stddev) || s->stddev < 0.0)
      bad("interval means must be > 0 and standard deviations >= 0");
  if (!std::isfinite(p.min_interval) || p.min_interval < 0.0) bad("the minimum interval must be >= 0");
}

double saccade_duration(const GazeParams& params, double magnitude) {
  return params.duration_base + params.duration_per_degree * magnitude;
}

GazeMode mode_at(std::span<const ModeSpan> modes, double t, GazeMode fallback) {
  for (const ModeSpan& span : modes)
    if (t >= span.start && t < span.end) return span.mode;
  return fallback;
}

std::vector<ModeSpan> modes_from_timing(const speech::PhoneTiming& timing, double listening_pause) {
  // A span opens at a spoken phone and is extended by each later spoken phone, so the short
  // pauses between them are inside it and a trailing silence is not; a long pause closes it.
  std::vector<ModeSpan> out;
  bool open = false;
  for (const speech::TimedPhone& phone : timing.phones) {
    if (phone.phone != speech::kSilence) {
      if (!open) out.push_back({phone.start, phone.end, GazeMode::kTalking});
      out.back().end = phone.end;
      open = true;
    } else if (phone.end - phone.start >= listening_pause) {
      open = false;
    }
  }
  return out;
}

std::vector<Saccade> gaze_schedule(double total_seconds, std::span<const ModeSpan> modes, const GazeParams& params,
                                   std::uint32_t seed) {
  validate(params);
  if (!std::isfinite(total_seconds) || total_seconds < 0.0)
    throw Error("gaze schedule: duration " + std::to_string(total_seconds) + " is not >= 0");
  Random random(seed);
  std::vector<Saccade> out;
  GazeAngles at;
  bool mutual = true;
  for (double t = 0.0;;) {
    const GazeMode mode = mode_at(modes, t);
    t += std::max(params.min_interval, log_normal(random, interval_stats(params, mode, mutual)));
    if (t >= total_seconds) break;
    GazeAngles to;
    if (mutual) {
      const double magnitude = draw_magnitude(random, params);
      const auto [x, y] = kDirections[static_cast<size_t>(random.categorical(params.direction_percent.data(), 8))];
      to = {magnitude * x, magnitude * y};
    }
    Saccade s;
    s.start = t;
    s.duration = saccade_duration(params, std::hypot(to.yaw - at.yaw, to.pitch - at.pitch));
    s.from_yaw = at.yaw, s.from_pitch = at.pitch, s.to_yaw = to.yaw, s.to_pitch = to.pitch;
    s.away = mutual;
    s.mode = mode;
    out.push_back(s);
    t += s.duration;
    at = to;
    mutual = !mutual;
  }
  return out;
}

GazeAngles gaze_at(std::span<const Saccade> saccades, double t) {
  const auto next = std::upper_bound(saccades.begin(), saccades.end(), t,
                                     [](double time, const Saccade& s) { return time < s.start; });
  if (next == saccades.begin()) return {};
  const Saccade& s = *(next - 1);
  if (t >= s.start + s.duration) return {s.to_yaw, s.to_pitch};  // fixating: exactly the target
  const double k = minimum_jerk((t - s.start) / s.duration);
  return {s.from_yaw + k * (s.to_yaw - s.from_yaw), s.from_pitch + k * (s.to_pitch - s.from_pitch)};
}

std::vector<GazeAngles> gaze_frames(std::span<const Saccade> saccades, double fps, int frames) {
  std::vector<GazeAngles> out(static_cast<size_t>(std::max(frames, 0)));
  for (int f = 0; f < frames; ++f) out[static_cast<size_t>(f)] = gaze_at(saccades, f / fps);
  return out;
}

}  // namespace likeness::synth
