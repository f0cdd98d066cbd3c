// The automatic path without a camera: a clear reason, never a crash; a "camera" that runs dry
// mid-capture (a short video file standing in for one that is unplugged) names the pattern.
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "avatar/common/error.h"
#include "calib/camera_capture.h"
#include "tests/support/expect_error.h"

namespace likeness::calib {
namespace {

TEST(CameraCapture, MissingCameraIsAClearError) {
  CameraSettings s;
  s.device = "/dev/likeness-no-such-camera";
  ASSERT_ERROR_CONTAINS(CameraCapture camera(s), "no camera at '/dev/likeness-no-such-camera'")
      << "opened a camera that does not exist";
}

TEST(CameraCapture, CameraThatStopsMidCaptureNamesThePattern) {
  // Three frames of video, then nothing: like a camera unplugged after the third pattern.
  const auto dir = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "calib";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "three_frames.avi").string();
  {
    cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(64, 48), true);
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 3; ++i) writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(40 * i, 40 * i, 40 * i)));
  }
  CameraSettings s;
  s.device = path;
  s.projector_latency = std::chrono::milliseconds(0);
  s.discard_frames = 0;
  CameraCapture camera(s);
  std::vector<cv::Mat> patterns(6, cv::Mat(8, 8, CV_8U, cv::Scalar(0)));
  int shown = 0;
  ASSERT_ERROR_CONTAINS(camera.capture(patterns, [&](const cv::Mat&) { ++shown; }),
                        "stopped delivering frames at pattern 4 of 6")
      << "capture finished without frames";
  EXPECT_EQ(shown, 4);
}

}  // namespace
}  // namespace likeness::calib
