#include "avatar/capture/clip_track.h"

#include <algorithm>
#include <cassert>
#include <cstdio>

namespace likeness::capture {
namespace {
constexpr size_t kFloatsPerFrame = 2 * kPointCount;
}

const char* to_string(FrameStatus status) {
  switch (status) {
    case FrameStatus::kTracked: return "tracked";
    case FrameStatus::kInterpolated: return "interpolated";
    case FrameStatus::kLost: return "lost";
  }
  return "unknown";
}

std::span<float> ClipTrack::frame(int index) {
  assert(index >= 0 && index < frame_count());
  return std::span<float>(points_xy).subspan(size_t(index) * kFloatsPerFrame, kFloatsPerFrame);
}

std::span<const float> ClipTrack::frame(int index) const {
  assert(index >= 0 && index < frame_count());
  return std::span<const float>(points_xy).subspan(size_t(index) * kFloatsPerFrame,
                                                   kFloatsPerFrame);
}

void ClipTrack::resize(int frames) {
  status.resize(size_t(frames), FrameStatus::kLost);
  points_xy.resize(size_t(frames) * kFloatsPerFrame, 0.0f);
}

int ClipTrack::count(FrameStatus wanted) const {
  return static_cast<int>(std::count(status.begin(), status.end(), wanted));
}

int interpolate_short_gaps(ClipTrack& track, int max_gap) {
  const int n = track.frame_count();
  int filled = 0;
  int i = 0;
  while (i < n) {
    if (track.status[size_t(i)] != FrameStatus::kLost) {
      ++i;
      continue;
    }
    int end = i;  // one past the run of lost frames
    while (end < n && track.status[size_t(end)] == FrameStatus::kLost) ++end;
    const int gap = end - i;
    if (i > 0 && end < n && gap <= max_gap) {
      const std::span<const float> before = track.frame(i - 1);
      const std::span<const float> after = track.frame(end);
      for (int f = i; f < end; ++f) {
        const float t = float(f - (i - 1)) / float(gap + 1);
        const std::span<float> out = track.frame(f);
        for (size_t k = 0; k < out.size(); ++k) out[k] = before[k] + t * (after[k] - before[k]);
        track.status[size_t(f)] = FrameStatus::kInterpolated;
      }
      filled += gap;
    }
    i = end;
  }
  return filled;
}

std::optional<std::string> drop_reason(const ClipTrack& track, double max_lost_fraction) {
  const int n = track.frame_count();
  if (n == 0) return "no frames";
  const int lost = track.count(FrameStatus::kLost);
  const int filled = track.count(FrameStatus::kInterpolated);
  if (lost == n) return "no face in any of " + std::to_string(n) + " frames";
  const int missed = lost + filled;
  if (double(missed) <= max_lost_fraction * n) return std::nullopt;
  char text[160];
  std::snprintf(text, sizeof text,
                "tracking lost on %d of %d frames (%d still lost, %d interpolated), more than %.0f%%",
                missed, n, lost, filled, 100.0 * max_lost_fraction);
  return std::string(text);
}

}  // namespace likeness::capture
