#pragma once
// Planted landmark tracks for the unit tests: known points, so every value read back is known.
#include <cmath>
#include <string>

#include "avatar/capture/clip_track.h"

namespace likeness::capture::test {

// Frame f, point p: x = 100 + p + f, y = 50 + 2p - f / 2 (distinct, finite, fractional).
inline ClipTrack planted_track(int frames, const std::string& id = "bbaf2n") {
  ClipTrack track;
  track.clip_id = id;
  track.fps = 25.0f;
  track.resize(frames);
  for (int f = 0; f < frames; ++f) {
    track.status[size_t(f)] = FrameStatus::kTracked;
    const std::span<float> xy = track.frame(f);
    for (int p = 0; p < kPointCount; ++p) {
      xy[size_t(2 * p)] = 100.0f + float(p) + float(f);
      xy[size_t(2 * p + 1)] = 50.0f + 2.0f * float(p) - 0.5f * float(f);
    }
  }
  return track;
}

// Marks frames [first, first + count) lost, zeroing their points as the tracker does.
inline void lose(ClipTrack& track, int first, int count) {
  for (int f = first; f < first + count; ++f) {
    track.status[size_t(f)] = FrameStatus::kLost;
    for (float& v : track.frame(f)) v = 0.0f;
  }
}

}  // namespace likeness::capture::test
