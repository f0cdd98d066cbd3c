// calib manual-window --camera-image on the X display, driven by xdotool: the installer's clicks
// of the simulated camera's landmarks (1 px RMS) loaded over the camera frame, Enter accepts, and
// the file written is a camera model within the camera-pose bound of the simulator's camera.
#include <chrono>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "calib/calibration_file.h"
#include "tests/calib/camera_pose_fixture.h"
#include "tests/ui/child_process.h"

namespace likeness::calib {
namespace {

namespace fs = std::filesystem;
using namespace camera_pose_test;

TEST(CameraPoseWindow, ManualWindowOnACameraFrameWritesTheCameraModel) {
  std::string why;
  if (!test::window_test_preconditions(why)) GTEST_SKIP() << why;
  const SimRig& rig = nominal_rig();
  const fs::path dir = fs::temp_directory_path() / ("likeness_camera_window_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_TRUE(cv::imwrite((dir / "frame.png").string(), cv::Mat(600, 800, CV_8UC3, cv::Scalar(40, 40, 40))));
  save_landmarks(noisy(true_clicks(), 1.0, 1), dir / "clicks.txt");
  save_calibration(test::calibration_of(rig.camera, rig.glass, GlassModel::Exact), dir / "intrinsics.json");
  const fs::path out = dir / "camera.json";
  test::ChildProcess app;
  ASSERT_TRUE(app.start({LIKENESS_BINARY, "calib", "manual-window", "--camera-image", (dir / "frame.png").string(),
                         "--intrinsics", (dir / "intrinsics.json").string(), "--landmarks",
                         (dir / "clicks.txt").string(), "--name", "camera", "-o", out.string()},
                        dir));
  ASSERT_TRUE(app.wait_for_line("window ready: 800x600", std::chrono::seconds(60))) << app.out() << app.err();
  test::shell("xdotool search --name 'camera frame' windowfocus %1 sleep 0.3 key Return");
  EXPECT_EQ(app.wait_exit(std::chrono::seconds(30)), 0) << app.out() << app.err();
  ASSERT_TRUE(fs::exists(out)) << app.out() << app.err();
  const Calibration c = load_calibration(out);
  EXPECT_EQ(c.model, GlassModel::Exact) << "the camera is seen through with the exact refraction";
  EXPECT_EQ(c.output_width(), 800);
  EXPECT_LE(pose_error(c.projector).vertex_mean_px, 0.75);

  // A frame of another size than the intrinsics: refused before any window opens, nothing written.
  ASSERT_TRUE(cv::imwrite((dir / "small.png").string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(40, 40, 40))));
  test::ChildProcess refused;
  ASSERT_TRUE(refused.start({LIKENESS_BINARY, "calib", "manual-window", "--camera-image", (dir / "small.png").string(),
                             "--intrinsics", (dir / "intrinsics.json").string(), "-o", (dir / "never.json").string()},
                            dir));
  EXPECT_NE(refused.wait_exit(std::chrono::seconds(30)), 0);
  EXPECT_NE(refused.err().find("is 640x480 but the intrinsics"), std::string::npos) << refused.err();
  EXPECT_FALSE(fs::exists(dir / "never.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace likeness::calib
