// `likeness calib verify --window --camera` end to end: the simulated rig's camera frames of the
// verify sequence (a spot per landmark, black, white) recorded as a lossless video stand in for
// the camera; the calibration given is the true projector's with its principal point moved by
// 1.5 px, and the command must report that error (the measurement's bounds are justified in
// verify_crosses_test.cpp).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "calib/manual_solve.h"
#include "calib/sim_rig_engine.h"
#include "calib/verify_crosses.h"
#include "calib/warp_map.h"
#include "engine/warp_pass.h"
#include "tests/calib/sim_fixture.h"
#include "tests/support/vulkan_test.h"
#include "tests/ui/child_process.h"

namespace likeness {
namespace {

namespace fs = std::filesystem;

class VerifyCameraWindowTest : public test::VulkanTest {};

TEST_F(VerifyCameraWindowTest, AShiftedCalibrationIsReportedByTheCommand) {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "verify_camera_window";
  fs::create_directories(dir);
  const auto& surface = test::prototype_surface();
  const calib::SimSettings settings = calib::SimSettings::preset("nominal");
  const calib::SimRig rig = calib::make_sim_rig(settings, surface);
  calib::Device shifted = rig.projector;
  shifted.intrinsics.cx += 1.2;
  shifted.intrinsics.cy -= 0.9;
  calib::Calibration c = test::calibration_of(shifted, rig.glass, calib::GlassModel::Exact);
  c.projector_name = "shifted";
  c.surface_source = surface.source;
  c.block_size = surface.block_size;
  c.stats = {"manual", 0.0, 0, 0, 0.0, "good", {}};
  calib::save_calibration(c, dir / "calibration.json");

  // What the camera sees of the sequence the command shows, in its order.
  const calib::SimCapture geometry = calib::simulate_geometry_engine(context(), rig, surface);
  const calib::WarpMap map = calib::bake_warp_map(c, surface);
  std::vector<cv::Mat> projector_frames;
  for (uint32_t v : calib::prototype_landmark_vertices()) {
    const RgbaImage tex = calib::verify_spot_texture(surface, v, 1024, c);
    const engine::Pixels px = engine::render_warp_offscreen(
        context(), {uint32_t(map.width), uint32_t(map.height), map.uvm}, {tex.width, tex.height, tex.pixels});
    cv::Mat rgba(int(px.height), int(px.width), CV_8UC4, const_cast<uint8_t*>(px.rgba.data())), grey;
    cv::cvtColor(rgba, grey, cv::COLOR_RGBA2GRAY);
    projector_frames.push_back(grey);
  }
  const cv::Mat black = cv::Mat::zeros(map.height, map.width, CV_8U);
  projector_frames.push_back(black);
  projector_frames.push_back(black + 255);
  const fs::path video = dir / "verify.avi";
  cv::VideoWriter writer(video.string(), cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 10,
                         cv::Size(settings.camera_width, settings.camera_height), true);
  ASSERT_TRUE(writer.isOpened()) << "OpenCV cannot write FFV1";
  cv::RNG rng(3);
  for (const cv::Mat& f : projector_frames) {
    cv::Mat bgr;
    cv::cvtColor(calib::render_camera_frame(settings, geometry, f, rng), bgr, cv::COLOR_GRAY2BGR);
    writer.write(bgr);
  }
  writer.release();

  fs::remove(dir / "verify.json");
  test::ChildProcess app;
  ASSERT_TRUE(app.start({LIKENESS_BINARY, "calib", "verify", "--calibration", (dir / "calibration.json").string(), "-o",
                         (dir / "verify.png").string(), "--window", "--windowed", "--seconds", "0.3", "--camera",
                         video.string(), "--simulated", "nominal", "--latency-ms", "0", "--discard", "0", "--json",
                         (dir / "verify.json").string()},
                        dir));
  ASSERT_EQ(app.wait_exit(std::chrono::seconds(120)), 0) << app.out() << app.err();
  std::ifstream in(dir / "verify.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  std::printf("%s", app.out().c_str());
  EXPECT_GE(j["found"].get<int>(), 12) << app.out();
  EXPECT_NEAR(j["mean_px"].get<double>(), 1.5, 0.25) << app.out();
  EXPECT_GT(j["mean_mm"].get<double>(), 0.5) << app.out();  // 1.5 px is about 0.8 mm on this face
  EXPECT_TRUE(fs::exists(dir / "verify.png"));
}

}  // namespace
}  // namespace likeness
