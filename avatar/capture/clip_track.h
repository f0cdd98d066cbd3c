#pragma once
// One clip's facial landmarks: 68 points per frame in the iBUG 300-W layout (0-based: jaw 0-16,
// brows 17-26, nose 27-35, eyes 36-41 and 42-47, outer lips 48-59, inner lips 60-67), pixel
// coordinates of the video frame (x right, y down), with a status per frame.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace likeness::capture {

inline constexpr int kPointCount = 68;

enum class FrameStatus : uint8_t {
  kTracked = 0,       // landmarks from the shape predictor
  kInterpolated = 1,  // a short gap filled linearly from the tracked frames on either side
  kLost = 2,          // no usable face; the points are zero and mean nothing
};

const char* to_string(FrameStatus status);

struct ClipTrack {
  std::string clip_id;
  float fps = 25.0f;
  std::vector<FrameStatus> status;  // one per frame
  std::vector<float> points_xy;     // [frame][point][x, y], kPointCount * 2 floats per frame

  int frame_count() const { return static_cast<int>(status.size()); }
  std::span<float> frame(int index);
  std::span<const float> frame(int index) const;
  void resize(int frames);  // new frames are lost, with zero points
  int count(FrameStatus wanted) const;
};

// Fills every run of kLost frames no longer than max_gap that has kTracked or kInterpolated
// frames on both sides by linear interpolation of each point; those frames become kInterpolated.
// Runs at the clip's start or end stay lost. Returns how many frames were filled.
int interpolate_short_gaps(ClipTrack& track, int max_gap);

// Why a track is unusable for training, or nullopt when it is usable. The tracker's misses are
// counted before gap filling (lost + interpolated frames), so a clip cannot pass on many small
// filled gaps; it is dropped when they exceed max_lost_fraction of its frames.
std::optional<std::string> drop_reason(const ClipTrack& track, double max_lost_fraction);

}  // namespace likeness::capture
