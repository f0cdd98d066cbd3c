#pragma once
// The automatic path's capture: each Gray-code frame is shown on the projector output (by the
// caller's `show`, e.g. a fullscreen window on the chosen monitor), the projector's latency is
// waited out, stale frames the camera buffered are dropped, and one grey frame is kept.
// Exposure, gain, white balance and focus are locked before the first frame (auto settings
// would change between patterns and ruin the pattern/inverse comparison).
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace likeness::calib {

struct CameraSettings {
  std::string device = "0";        // an index ("0") or a device path / video file
  double exposure = -6;            // backend units (V4L2: 100 us steps; others: log2 seconds)
  double gain = 0;
  std::chrono::milliseconds projector_latency{150};  // display pipeline + projector processing
  int discard_frames = 2;          // buffered frames from before the pattern changed
};

class CameraCapture {
 public:
  // Throws likeness::Error when no camera opens at settings.device, naming it.
  explicit CameraCapture(const CameraSettings& settings);

  // Shows each frame with `show`, waits, grabs. Throws likeness::Error when the camera stops
  // delivering (unplugged mid-capture), naming the frame; nothing partial is returned.
  std::vector<cv::Mat> capture(const std::vector<cv::Mat>& projector_frames,
                               const std::function<void(const cv::Mat&)>& show);

  // What the backend reports after locking (for the log: some cameras ignore the lock).
  std::string describe() const;

 private:
  cv::Mat grab_grey(size_t index, size_t count);

  CameraSettings settings_;
  cv::VideoCapture camera_;
};

}  // namespace likeness::calib
