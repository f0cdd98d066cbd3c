// likeness calib verify's camera measurement on simulated camera frames: the simulated rig's
// camera films the landmark crosses projected through a warp baked from the true projector (the
// error must read near 0) and through one shifted by a known 1.5 px (the error must read 1.5 px,
// and in mm what the true projector's view says that shift is on the surface).
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"
#include "calib/manual_solve.h"
#include "calib/refraction.h"
#include "calib/sim_rig_engine.h"
#include "calib/verify_crosses.h"
#include "calib/warp_map.h"
#include "engine/warp_pass.h"
#include "tests/calib/sim_fixture.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {

// What the measurement itself resolves: a spot of 1.5 projector px sigma, about 1.3 camera px per
// projector px, centroided after the camera's blur and noise on a curved surface (the nose's
// slopes are the worst). On the true warp it reads 0.17 px mean, 0.34 px at worst (nominal rig,
// this test's output). The bounds are 1.5x that floor: the true warp below 0.25 px mean and 0.5 px
// at any landmark; a 1.5 px shift read as 1.5 +- 0.25 px on average and +- 0.5 px at every
// landmark, so the smallest reading of a shifted landmark stays above the largest of a true one.
constexpr double kZeroMeanPx = 0.25, kZeroMaxPx = 0.5, kShiftMeanTolPx = 0.25, kShiftCrossTolPx = 0.5;

struct Filmed {
  std::vector<cv::Mat> crosses;  // one frame per landmark
  cv::Mat dark, white;
};

class VerifyCrossesTest : public test::VulkanTest {
 protected:
  void SetUp() override {
    VulkanTest::SetUp();
    settings_ = calib::SimSettings::preset("nominal");
    rig_ = calib::make_sim_rig(settings_, surface());
    if (!geometry_) geometry_ = std::make_unique<calib::SimCapture>(calib::simulate_geometry_engine(context(), rig_, surface()));
  }
  static const calib::Surface& surface() { return test::prototype_surface(); }

  calib::Calibration calibration_shifted_by(double dx, double dy) const {
    calib::Device shifted = rig_.projector;
    shifted.intrinsics.cx += dx;  // every projected pixel moves by (dx, dy)
    shifted.intrinsics.cy += dy;
    return test::calibration_of(shifted, rig_.glass, calib::GlassModel::Exact);
  }

  // The crosses-only pattern through the calibration's warp (the engine's warp pass), filmed.
  Filmed film(const calib::Calibration& c) {
    const calib::WarpMap map = calib::bake_warp_map(c, surface());
    cv::RNG rng(7);
    Filmed f;
    for (uint32_t v : calib::prototype_landmark_vertices()) {
      const RgbaImage tex = calib::verify_spot_texture(surface(), v, 1024, c);
      const engine::Pixels px = engine::render_warp_offscreen(
          context(), {uint32_t(map.width), uint32_t(map.height), map.uvm}, {tex.width, tex.height, tex.pixels});
      cv::Mat rgba(int(px.height), int(px.width), CV_8UC4, const_cast<uint8_t*>(px.rgba.data())), grey;
      cv::cvtColor(rgba, grey, cv::COLOR_RGBA2GRAY);
      f.crosses.push_back(calib::render_camera_frame(settings_, *geometry_, grey, rng));
    }
    const cv::Mat black = cv::Mat::zeros(rig_.projector.intrinsics.height, rig_.projector.intrinsics.width, CV_8U);
    f.dark = calib::render_camera_frame(settings_, *geometry_, black, rng);
    f.white = calib::render_camera_frame(settings_, *geometry_, black + 255, rng);
    return f;
  }

  calib::VerifyMeasurement measure(const calib::Calibration& c) {
    const Filmed f = film(c);
    const calib::VerifyCamera cam{rig_.camera, rig_.glass, geometry_->camera_view};
    return calib::measure_verify_crosses(f.crosses, f.dark, f.white, surface(), cam, c, calib::prototype_landmark_vertices());
  }

  calib::SimSettings settings_;
  calib::SimRig rig_;
  static inline std::unique_ptr<calib::SimCapture> geometry_;
};

void print(const char* what, const calib::VerifyMeasurement& m) {
  std::printf("%s: %d crosses found, error mean %.3f px (max %.3f), %.3f mm (max %.3f)\n", what, m.found, m.mean_px,
              m.max_px, m.mean_mm, m.max_mm);
}

TEST_F(VerifyCrossesTest, TheTrueWarpMeasuresNearZero) {
  const calib::VerifyMeasurement m = measure(calibration_shifted_by(0, 0));
  print("true warp", m);
  EXPECT_GE(m.found, 12);  // of 20: those on the camera's silhouette or in shadow are not measured
  EXPECT_LT(m.mean_px, kZeroMeanPx);
  EXPECT_LT(m.max_px, kZeroMaxPx);
}

TEST_F(VerifyCrossesTest, AKnownShiftIsMeasuredAsThatError) {
  const double dx = 1.2, dy = -0.9;  // 1.5 px
  const calib::Calibration c = calibration_shifted_by(dx, dy);
  const calib::VerifyMeasurement m = measure(c);
  print("warp shifted by 1.5 px", m);
  EXPECT_GE(m.found, 12);
  EXPECT_NEAR(m.mean_px, 1.5, kShiftMeanTolPx);
  // Per cross, in mm: the truth is the distance from the vertex to the surface point the true
  // projector lights at the shifted pixel.
  const calib::SurfaceView truth = calib::view_surface(
      surface(), rig_.projector.intrinsics.width, rig_.projector.intrinsics.height, rig_.projector.pose.centre(),
      [&](const calib::Vec3& x, calib::Vec2& p) { return calib::project_through_glass(rig_.projector, rig_.glass, x, p); });
  int checked = 0;
  for (const auto& cross : m.crosses) {
    if (!cross.found) continue;
    EXPECT_NEAR(cross.error_px, 1.5, kShiftCrossTolPx) << "vertex " << cross.vertex;
    calib::Vec2 p;
    ASSERT_TRUE(calib::project_through_glass(rig_.projector, rig_.glass, surface().positions[cross.vertex], p));
    p += calib::Vec2(dx, dy);
    const int x = int(std::lround(p.x())), y = int(std::lround(p.y()));
    if (!truth.hit(x, y)) continue;
    // The true view's point at the nearest pixel centre, moved by the sub-pixel rest (local scale).
    const calib::Vec3 at = truth.point[truth.index(x, y)];
    const calib::Vec3 ex = truth.point[truth.index(x + 1, y)] - at, ey = truth.point[truth.index(x, y + 1)] - at;
    const calib::Vec3 lit = at + ex * (p.x() - x) + ey * (p.y() - y);
    const double true_mm = (lit - surface().positions[cross.vertex]).norm();
    EXPECT_NEAR(cross.error_mm, true_mm, kShiftCrossTolPx * true_mm / 1.5) << "vertex " << cross.vertex;
    ++checked;
  }
  EXPECT_GE(checked, 12);
}

TEST_F(VerifyCrossesTest, FramesOfAnotherSizeAreRefused) {
  const calib::VerifyCamera cam{rig_.camera, rig_.glass, geometry_->camera_view};
  const cv::Mat small = cv::Mat::zeros(100, 100, CV_8U);
  const std::vector<cv::Mat> frames(calib::prototype_landmark_vertices().size(), small);
  EXPECT_THROW(calib::measure_verify_crosses(frames, small, small, surface(), cam, calibration_shifted_by(0, 0),
                                             calib::prototype_landmark_vertices()),
               Error);
}

}  // namespace
}  // namespace likeness
