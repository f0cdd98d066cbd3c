// calib manual-window --camera-image on the X display, driven by xdotool: the installer's clicks
// of the simulated camera's landmarks (1 px RMS) loaded over the camera frame, Enter accepts, and
// the file written is a camera model within the camera-pose bound of the simulator's camera.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "calib/calibration_file.h"
#include "calib/gray_code.h"
#include "calib/simulate.h"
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

// The real rig's order of work on the simulated rig: `calib camera-pose` from 1 px RMS clicks,
// then `calib capture --camera-model` on a recording of the simulated camera's Gray-code frames
// (lossless FFV1, each frame once). The projector it writes must register within the bound the
// library test states (tests/calib/camera_pose_test.cpp: < 0.35 px, graded good).
TEST(CameraPoseWindow, CaptureWithTheCameraPoseFileRegistersTheProjector) {
  std::string why;
  if (!test::window_test_preconditions(why)) GTEST_SKIP() << why;
  const SimSettings settings = SimSettings::preset("nominal");
  const SimRig& rig = nominal_rig();
  const fs::path dir = fs::temp_directory_path() / ("likeness_camera_capture_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const GrayCode code(settings.projector_width, settings.projector_height);
  const SimCapture capture = simulate_capture(settings, rig, prototype_surface(), code);
  {
    cv::VideoWriter writer((dir / "capture.avi").string(), cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 10,
                           capture.frames[0].size(), true);
    ASSERT_TRUE(writer.isOpened()) << "OpenCV cannot write FFV1";
    for (const cv::Mat& grey : capture.frames) {
      cv::Mat bgr;
      cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
      writer.write(bgr);
    }
  }
  cv::imwrite((dir / "frame.png").string(), capture.frames[0]);  // the white frame: what the installer clicks on
  save_landmarks(noisy(true_clicks(), 1.0, 1), dir / "clicks.txt");
  save_calibration(test::calibration_of(rig.camera, rig.glass, GlassModel::Exact), dir / "camera_intrinsics.json");
  Calibration projector = test::calibration_of(rig.projector, rig.glass, GlassModel::Apparent);
  projector.surface_source = prototype_surface().source;
  save_calibration(projector, dir / "projector.json");

  test::shell(std::string(LIKENESS_BINARY) + " calib camera-pose --image " + (dir / "frame.png").string() + " --points " +
              (dir / "clicks.txt").string() + " --intrinsics " + (dir / "camera_intrinsics.json").string() + " -o " +
              (dir / "camera.json").string());
  test::ChildProcess app;
  ASSERT_TRUE(app.start({LIKENESS_BINARY, "calib", "capture", "--camera", (dir / "capture.avi").string(),
                         "--camera-model", (dir / "camera.json").string(), "--intrinsics",
                         (dir / "projector.json").string(), "--projector", "640x400", "--windowed", "--latency-ms",
                         "0", "--discard", "0", "--out", (dir / "rig").string()},
                        dir));
  ASSERT_EQ(app.wait_exit(std::chrono::seconds(120)), 0) << app.out() << app.err();
  ASSERT_TRUE(fs::exists(dir / "rig" / "calibration.json")) << app.out() << app.err();
  const Calibration c = load_calibration(dir / "rig" / "calibration.json");
  const double misreg =
      misregistration_px(simulate_geometry(rig, prototype_surface()), rig.projector, c.projector, rig.glass,
                         GlassModel::Apparent);
  std::printf("calib capture with the camera-pose file: reprojection RMS %.3f px (%s), misregistration %.4f px\n",
              c.stats.reproj_rms_px, c.stats.quality.c_str(), misreg);
  EXPECT_EQ(c.stats.quality, "good");
  EXPECT_LT(misreg, 0.35);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace likeness::calib
