// The calibration windows as the installer uses them, on the X display (CI: Xvfb):
//  - `calib manual-window` fullscreen, driven by xdotool: a drag off the feature is refused at
//    Enter with the reason, undo, a Shift (slow) drag, Enter accepts and writes the files;
//  - `calib capture` with a video file as the camera: the simulated rig's camera frames of the
//    Gray-code sequence, recorded losslessly, decoded and solved to the simulated truth; a
//    capture with the projector off is refused and writes no calibration.
#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "calib/calibration_file.h"
#include "calib/gray_code.h"
#include "calib/manual_solve.h"
#include "calib/sim_rig.h"
#include "calib/simulate.h"
#include "kiosk/ui/landmark_editor.h"
#include "tests/ui/child_process.h"

namespace likeness {
namespace {

namespace fs = std::filesystem;
using test::shell;

const calib::Surface& surface() {
  static const calib::Surface s = calib::load_surface(mesh::prototype_mesh_path());
  return s;
}

fs::path test_dir() {
  const fs::path dir =
      fs::path(LIKENESS_TEST_OUTPUT_DIR) / "ui" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

double number_after(const std::string& text, const std::string& label) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(label + " ([0-9.]+)"))) return -1;
  return std::stod(m[1].str());
}

class CalibWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!test::window_test_preconditions(why)) GTEST_SKIP() << why;
    if (!test::has_xdotool()) FAIL() << "xdotool is not installed (apt-get install xdotool)";
    dir_ = test_dir();
  }
  fs::path dir_;
};

TEST_F(CalibWindow, ManualWindowRefusesAnOffDragThenAcceptsAfterUndoAndASlowDrag) {
  // Fullscreen on the display's only monitor: projector pixel = screen pixel.
  std::istringstream size(shell("xdotool getdisplaygeometry"));
  int width = 0, height = 0;
  size >> width >> height;
  ASSERT_GT(width, 16);
  // Where the window starts the landmarks: the same first estimate, computed here.
  const calib::Intrinsics in = ui::intrinsics_from_fov(width, height, 30.0);
  const ui::LandmarkEditor mirror(surface(), in, {}, {}, ui::initial_projector_pose(surface(), in), dir_ / "unused");
  const auto start = mirror.session().landmarks();
  ASSERT_GE(start.size(), 10u);
  const auto at = [](const calib::Vec2& p) {
    return std::to_string(int(std::lround(p.x()))) + " " + std::to_string(int(std::lround(p.y())));
  };

  const fs::path out = dir_ / "calibration.json", landmarks = dir_ / "landmarks.txt";
  test::ChildProcess app;
  ASSERT_TRUE(app.start({LIKENESS_BINARY, "calib", "manual-window", "-o", out.string(), "--save-landmarks",
                         landmarks.string()},
                        dir_));
  ASSERT_TRUE(app.wait_for_line("window ready", std::chrono::seconds(60))) << app.err();
  // Landmark 0 dragged 30 px: far above 1 px RMS, Enter is refused and says why.
  const calib::Vec2 a = start[0].projector;
  shell("xdotool mousemove " + at(a) + " sleep 0.2 mousedown 1 sleep 0.1 mousemove " + at(a + calib::Vec2(15, 0)) +
        " sleep 0.1 mousemove " + at(a + calib::Vec2(30, 0)) + " sleep 0.1 mouseup 1 sleep 0.3 key Return");
  ASSERT_TRUE(app.wait_for_line("not accepted", std::chrono::seconds(20))) << app.out() << app.err();
  EXPECT_NE(app.out().find("above 1.00 px"), std::string::npos) << app.out();
  EXPECT_FALSE(fs::exists(out));
  // Undo, then landmark 1 dragged 8 px with Shift held: it moves 2 px (slow drag), which 20
  // landmarks absorb under 1 px RMS; Enter accepts.
  const calib::Vec2 b = start[1].projector;
  shell("xdotool key ctrl+z sleep 0.2 mousemove " + at(b) + " sleep 0.2 keydown shift mousedown 1 sleep 0.1 mousemove " +
        at(b + calib::Vec2(4, 0)) + " sleep 0.1 mousemove " + at(b + calib::Vec2(8, 0)) +
        " sleep 0.1 mouseup 1 keyup shift sleep 0.3 key Return");
  EXPECT_EQ(app.wait_exit(std::chrono::seconds(30)), 0) << app.out() << app.err();
  ASSERT_TRUE(fs::exists(out)) << app.out() << app.err();
  const calib::Calibration c = calib::load_calibration(out);
  EXPECT_EQ(c.stats.method, "manual");
  EXPECT_EQ(c.output_width(), width);
  EXPECT_LT(c.stats.reproj_rms_px, 1.0);
  const auto saved = calib::load_landmarks(landmarks);
  ASSERT_EQ(saved.size(), start.size());
  EXPECT_LT((saved[0].projector - start[0].projector).norm(), 1e-3) << "the 30 px drag was undone";
  EXPECT_NEAR(saved[1].projector.x() - start[1].projector.x(), 2.0, 1e-3) << "a quarter of the 8 px pointer motion";
  EXPECT_NEAR(saved[1].projector.y(), start[1].projector.y(), 1e-3);
  for (size_t i = 2; i < saved.size(); ++i) EXPECT_LT((saved[i].projector - start[i].projector).norm(), 1e-3) << i;
}

// The simulated rig's camera frames of the whole sequence as a lossless video (FFV1), each
// frame once (the capture runs with --discard 0).
fs::path record_simulated_capture(const fs::path& dir, bool projector_off) {
  const calib::SimSettings settings = calib::SimSettings::preset("nominal");
  const calib::SimRig rig = calib::make_sim_rig(settings, surface());
  const calib::GrayCode code(settings.projector_width, settings.projector_height);
  const calib::SimCapture capture = calib::simulate_capture(settings, rig, surface(), code);
  const fs::path path = dir / (projector_off ? "projector_off.avi" : "capture.avi");
  cv::VideoWriter writer(path.string(), cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 10,
                         capture.frames[0].size(), true);
  EXPECT_TRUE(writer.isOpened()) << "OpenCV cannot write FFV1";
  for (const cv::Mat& grey : capture.frames) {
    // The projector off: every frame is the black frame (only ambient light).
    cv::Mat bgr;
    cv::cvtColor(projector_off ? capture.frames[1] : grey, bgr, cv::COLOR_GRAY2BGR);
    writer.write(bgr);
  }
  writer.release();
  // Lossless, or the figures below would measure the codec.
  cv::VideoCapture check(path.string());
  cv::Mat frame, grey;
  EXPECT_TRUE(check.read(frame));
  cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::norm(grey, projector_off ? capture.frames[1] : capture.frames[0], cv::NORM_INF), 0.0);
  return path;
}

TEST_F(CalibWindow, CaptureFromARecordedSimulatedCameraReachesTheTruth) {
  const fs::path video = record_simulated_capture(dir_, false);
  test::ChildProcess app;
  ASSERT_TRUE(app.start({LIKENESS_BINARY, "calib", "capture", "--camera", video.string(), "--simulated", "nominal",
                         "--latency-ms", "0", "--discard", "0", "--out", (dir_ / "rig").string()},
                        dir_));
  ASSERT_EQ(app.wait_exit(std::chrono::seconds(120)), 0) << app.out() << app.err();
  const std::string out = app.out();
  // The thresholds for the nominal rig (the same as `calib simulate`'s).
  const double reproj = number_after(out, "reprojection RMS"), misreg = number_after(out, "misregistration");
  EXPECT_GE(reproj, 0.0) << out;
  EXPECT_LE(reproj, 0.30) << out;
  EXPECT_GE(misreg, 0.0) << out;
  EXPECT_LE(misreg, 0.05) << out;
  const calib::Calibration c = calib::load_calibration(dir_ / "rig" / "calibration.json");
  calib::check_matches(c, surface().hash, 640, 400, "calibration.json");
  EXPECT_EQ(c.stats.method, "automatic");
  EXPECT_EQ(c.stats.quality, "good");
  for (const char* name : {"warp.warp", "residuals.png", "coverage.png"}) EXPECT_TRUE(fs::exists(dir_ / "rig" / name)) << name;
}

// The real rig's path: the camera's model from a file (here the simulated camera's, as a
// calibration file whose projector entry is the camera) and the projector's intrinsics from
// another; no simulated truth inside the program, so the test measures the result itself.
TEST_F(CalibWindow, CaptureWithACameraModelFileReachesTheTruth) {
  const fs::path video = record_simulated_capture(dir_, false);
  const calib::SimRig rig = calib::make_sim_rig(calib::SimSettings::preset("nominal"), surface());
  const auto device_file = [&](const calib::Device& device, const fs::path& path) {
    calib::Calibration c;
    c.projector_name = "simulated device";
    c.projector = device;
    c.glass = rig.glass;
    c.model = calib::GlassModel::Exact;
    c.surface_hash = surface().hash;
    c.surface_source = surface().source;
    c.block_size = surface().block_size;
    c.stats = {"simulated", 0.0, 0, 0, 0.0, "good", {}};
    calib::save_calibration(c, path);
  };
  device_file(rig.camera, dir_ / "camera.json");
  device_file(rig.projector, dir_ / "projector.json");
  test::ChildProcess app;
  ASSERT_TRUE(app.start({LIKENESS_BINARY, "calib", "capture", "--camera", video.string(), "--camera-model",
                         (dir_ / "camera.json").string(), "--intrinsics", (dir_ / "projector.json").string(),
                         "--projector", "640x400", "--windowed", "--latency-ms", "0", "--discard", "0", "--out",
                         (dir_ / "rig").string()},
                        dir_));
  ASSERT_EQ(app.wait_exit(std::chrono::seconds(120)), 0) << app.out() << app.err();
  const calib::Calibration c = calib::load_calibration(dir_ / "rig" / "calibration.json");
  EXPECT_LE(c.stats.reproj_rms_px, 0.30);
  const double misreg = calib::misregistration_px(calib::simulate_geometry(rig, surface()), rig.projector, c.projector,
                                                  rig.glass, calib::GlassModel::Apparent);
  EXPECT_LE(misreg, 0.05) << "px";
  // Negative control: the first estimate of the manual path is far off by the same measure.
  const calib::Device guess{rig.projector.intrinsics, ui::initial_projector_pose(surface(), rig.projector.intrinsics)};
  EXPECT_GT(calib::misregistration_px(calib::simulate_geometry(rig, surface()), rig.projector, guess, rig.glass,
                                      calib::GlassModel::Apparent),
            1.0);
}

TEST_F(CalibWindow, CaptureWithTheProjectorOffIsRefusedAndWritesNoCalibration) {
  const fs::path video = record_simulated_capture(dir_, true);
  test::ChildProcess app;
  ASSERT_TRUE(app.start({LIKENESS_BINARY, "calib", "capture", "--camera", video.string(), "--simulated", "nominal",
                         "--latency-ms", "0", "--discard", "0", "--out", (dir_ / "rig").string()},
                        dir_));
  EXPECT_EQ(app.wait_exit(std::chrono::seconds(120)), 1) << app.out() << app.err();
  EXPECT_NE(app.err().find("likeness: error:"), std::string::npos) << app.err();
  EXPECT_FALSE(fs::exists(dir_ / "rig" / "calibration.json"));
}

}  // namespace
}  // namespace likeness
