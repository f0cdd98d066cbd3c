#pragma once
// Eye blinks (paper, section 5.2): each blink lasts 200 ms and the interval between consecutive
// blinks is random with a mean of 4 s. The paper gives only the mean; the distribution here is
// a shifted exponential of the onset-to-onset interval,
//
//   interval = min_interval + Exp(mean = mean_interval - min_interval),
//
// i.e. a Poisson process with a refractory period: memoryless beyond the minimum, so blinks
// come irregularly as spontaneous blinks do, but never two within a second (which would read as
// a twitch) and never overlapping. Defaults: 1 s minimum, 4 s mean.
//
// The lid follows a close-hold-open profile (fractions of the duration): a raised cosine from
// open to closed over the first 37.5% (75 ms), closed for 12.5% (25 ms), a raised cosine back
// over the last 50% (100 ms); lids close faster than they open. The curve is continuous with a
// continuous slope, and the closed hold means that even at 25 fps some frame of every blink has
// the lid nearly shut (>= 0.97 for any phase of the frames).
//
// The weight per frame (0 open, 1 closed) drives the blink blend shape of the motion basis.
#include <cstdint>
#include <vector>

namespace likeness::synth {

struct BlinkParams {
  double duration = 0.2;        // s (paper)
  double mean_interval = 4.0;   // s between onsets (paper)
  double min_interval = 1.0;    // s between onsets, >= duration
  double close_fraction = 0.375;
  double hold_fraction = 0.125;  // the rest of the duration opens the lid
};

struct Blink {
  double start = 0.0;  // s
  double duration = 0.0;
};

// Throws likeness::Error when a parameter is out of range (duration > 0, duration <= min_interval
// < mean_interval, fractions >= 0 with close > 0 and close + hold < 1).
void validate(const BlinkParams& params);

// Blink onsets in [0, total_seconds); the first comes one interval after 0 s. Deterministic in
// `seed` (synth::Random).
std::vector<Blink> blink_schedule(double total_seconds, const BlinkParams& params, std::uint32_t seed);

// The lid profile at `time` seconds after a blink's onset: 0 outside [0, duration].
double blink_profile(const BlinkParams& params, double time);

// The blend weight at each frame f (time f / fps), the largest over blinks (they never overlap
// with valid parameters).
std::vector<double> blink_weights(const std::vector<Blink>& blinks, const BlinkParams& params, double fps,
                                  int frames);

}  // namespace likeness::synth
