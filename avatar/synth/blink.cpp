#include "avatar/synth/blink.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "avatar/common/error.h"
#include "avatar/synth/random.h"

namespace likeness::synth {
namespace {

double raised_cosine(double s) { return 0.5 * (1.0 - std::cos(std::numbers::pi * std::clamp(s, 0.0, 1.0))); }

}  // namespace

void validate(const BlinkParams& p) {
  const auto bad = [](const std::string& why) { throw Error("blink parameters: " + why); };
  if (!std::isfinite(p.duration) || !(p.duration > 0.0)) bad("duration must be > 0 s");
  if (!std::isfinite(p.min_interval) || p.min_interval < p.duration)
    bad("the minimum interval must be at least the blink duration (blinks must not overlap)");
  if (!std::isfinite(p.mean_interval) || !(p.mean_interval > p.min_interval))
    bad("the mean interval must exceed the minimum interval");
  if (!(p.close_fraction > 0.0) || !(p.hold_fraction >= 0.0) || !(p.close_fraction + p.hold_fraction < 1.0))
    bad("the closing and closed fractions must be >= 0 (closing > 0) and leave time to open");
}

std::vector<Blink> blink_schedule(double total_seconds, const BlinkParams& params, std::uint32_t seed) {
  validate(params);
  if (!std::isfinite(total_seconds) || total_seconds < 0.0)
    throw Error("blink schedule: duration " + std::to_string(total_seconds) + " is not >= 0");
  Random random(seed);
  std::vector<Blink> out;
  for (double t = 0.0;;) {
    t += params.min_interval + random.exponential(params.mean_interval - params.min_interval);
    if (t >= total_seconds) break;
    out.push_back({t, params.duration});
  }
  return out;
}

double blink_profile(const BlinkParams& params, double time) {
  const double s = time / params.duration;
  if (!(s > 0.0) || !(s < 1.0)) return 0.0;
  const double closed = params.close_fraction, opening = params.close_fraction + params.hold_fraction;
  if (s < closed) return raised_cosine(s / closed);
  if (s < opening) return 1.0;
  return 1.0 - raised_cosine((s - opening) / (1.0 - opening));
}

std::vector<double> blink_weights(const std::vector<Blink>& blinks, const BlinkParams& params, double fps,
                                  int frames) {
  std::vector<double> out(static_cast<size_t>(std::max(frames, 0)), 0.0);
  for (const Blink& blink : blinks) {
    BlinkParams shape = params;
    shape.duration = blink.duration;
    const int first = std::max(0, static_cast<int>(std::floor(blink.start * fps)));
    const int last = std::min(frames - 1, static_cast<int>(std::ceil((blink.start + blink.duration) * fps)));
    for (int f = first; f <= last; ++f) {
      double& w = out[static_cast<size_t>(f)];
      w = std::max(w, blink_profile(shape, f / fps - blink.start));
    }
  }
  return out;
}

}  // namespace likeness::synth
