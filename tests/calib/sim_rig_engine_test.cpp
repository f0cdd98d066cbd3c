// The simulated camera through the engine (calib/sim_rig_engine.h) against the CPU reference
// (calib/sim_rig.cpp): the same rig must give the same projector pixel per camera pixel, up to
// what per-vertex refraction costs; a camera moved by 1 mm must not; and the nominal
// thresholds must hold when the whole loop runs on the engine's render.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "calib/sim_rig_engine.h"
#include "calib/simulate.h"
#include "tests/calib/sim_fixture.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {

struct Agreement {
  double median_px = 0, p99_px = 0;  // projector-coordinate difference over pixels lit in both
  double max_same_triangle_px = 0;   // the largest where both see the same triangle
  double other_triangle = 0;         // share of those pixels where they see different triangles (folds)
  double lit_disagreement = 0;                   // pixels lit in one only / pixels lit in the reference
  double off_edge_disagreement = 0;              // of those, away from any edge of the reference's lit mask
  double max_point_mm = 0;                       // surface point difference where both see the same triangle
  double max_shade = 0;
  size_t compared = 0;
};

Agreement compare(const calib::SimCapture& reference, const calib::SimCapture& other) {
  Agreement a;
  std::vector<double> d;
  size_t lit_ref = 0, disagree = 0, off_edge = 0, other_triangle = 0;
  const cv::Mat& lr = reference.lit;
  const cv::Mat& lo = other.lit;
  for (int y = 0; y < lr.rows; ++y)
    for (int x = 0; x < lr.cols; ++x) {
      const bool r = lr.at<uint8_t>(y, x) != 0, o = lo.at<uint8_t>(y, x) != 0;
      lit_ref += r ? 1 : 0;
      const size_t i = reference.camera_view.index(x, y);
      if (reference.camera_view.triangle[i] >= 0 && reference.camera_view.triangle[i] == other.camera_view.triangle[i])
        a.max_point_mm = std::max(a.max_point_mm, (reference.camera_view.point[i] - other.camera_view.point[i]).norm());
      if (r != o) {
        ++disagree;
        // An edge pixel has a 3x3 neighbour whose reference state differs from its own.
        bool edge = false;
        for (int dy = -1; dy <= 1 && !edge; ++dy)
          for (int dx = -1; dx <= 1 && !edge; ++dx) {
            const int xx = std::clamp(x + dx, 0, lr.cols - 1), yy = std::clamp(y + dy, 0, lr.rows - 1);
            edge = (lr.at<uint8_t>(yy, xx) != 0) != r;
          }
        off_edge += edge ? 0 : 1;
        continue;
      }
      if (!r) continue;
      const auto p = reference.true_projector.at<cv::Vec2f>(y, x), q = other.true_projector.at<cv::Vec2f>(y, x);
      d.push_back(std::hypot(double(p[0] - q[0]), double(p[1] - q[1])));
      if (reference.camera_view.triangle[i] == other.camera_view.triangle[i])
        a.max_same_triangle_px = std::max(a.max_same_triangle_px, d.back());
      else
        ++other_triangle;
      a.max_shade = std::max(a.max_shade, double(std::abs(reference.shade.at<float>(y, x) - other.shade.at<float>(y, x))));
    }
  a.compared = d.size();
  if (!d.empty()) {
    std::sort(d.begin(), d.end());
    a.median_px = d[d.size() / 2];
    a.p99_px = d[std::min(d.size() - 1, size_t(0.99 * double(d.size())))];
    a.other_triangle = double(other_triangle) / double(d.size());
  }
  a.lit_disagreement = lit_ref > 0 ? double(disagree) / double(lit_ref) : 1.0;
  a.off_edge_disagreement = lit_ref > 0 ? double(off_edge) / double(lit_ref) : 1.0;
  return a;
}

void print(const char* what, const Agreement& a) {
  std::printf("%s: %zu pixels lit in both, projector difference median %.5f px, p99 %.5f px (max %.5f px where both "
              "see the same triangle; %.4f%% see another one); lit-mask disagreement %.4f%% (%.4f%% off the mask's "
              "edges); surface point max %.2e mm (same triangle); shade max %.4f\n",
              what, a.compared, a.median_px, a.p99_px, a.max_same_triangle_px, 100 * a.other_triangle,
              100 * a.lit_disagreement, 100 * a.off_edge_disagreement, a.max_point_mm, a.max_shade);
}

// What per-vertex refraction can give. Each corner is refracted exactly; in between, the
// projector pixel is interpolated as homogeneous coordinates weighted by the corner's apparent
// depth (calib/sim_rig_engine.cpp), exact for the paraxial apparent surface, so what is left is
// the exact refraction's departure from it across one triangle (about 1e-4 px here) and the
// rasteriser snapping the corners to its sub-pixel grid: lavapipe's 8 bits move a corner by up to
// 1/512 camera px, about 0.0015 projector px. The bounds: median 0.001 px and p99 0.005 px (3x
// that snapping), where the decoder's own error is 0.1 px and the misregistration target 0.05 px.
constexpr double kMedianPx = 0.001, kP99Px = 0.005, kSameTriangleMaxPx = 0.01;
// Lit-mask disagreements can only come from pixel centres on a silhouette or shadow edge (the
// rasteriser's top-left rule against the CPU's inclusive edges, a shadow-map pixel rounded the
// other way): a few dozen of the 160,000 lit pixels, and next to an edge of the mask.
constexpr double kLitDisagreement = 0.0005, kOffEdgeDisagreement = 0.00005;

class SimRigEngineTest : public test::VulkanTest {};

// What every engine render must match in the CPU reference's projector coordinates and surface
// points (the bounds above); the lit mask is checked by each test against its own bound.
void expect_projector_agreement(const Agreement& a) {
  EXPECT_GT(a.compared, 100000u);
  EXPECT_LT(a.median_px, kMedianPx);
  EXPECT_LT(a.p99_px, kP99Px);
  EXPECT_LT(a.max_same_triangle_px, kSameTriangleMaxPx);
  EXPECT_LT(a.other_triangle, 0.001);  // only where a fold hides one triangle behind another
  EXPECT_LT(a.max_point_mm, 0.005);
}

TEST_F(SimRigEngineTest, EngineGeometryAgreesWithTheCpuReference) {
  const auto& surface = test::prototype_surface();
  const calib::SimRig rig = calib::make_sim_rig(calib::SimSettings::preset("nominal"), surface);
  const auto t0 = std::chrono::steady_clock::now();
  const calib::SimCapture cpu = calib::simulate_geometry(rig, surface);
  const auto t1 = std::chrono::steady_clock::now();
  const calib::SimCapture gpu = calib::simulate_geometry_engine(context(), rig, surface);
  const auto t2 = std::chrono::steady_clock::now();
  std::printf("device %s, %u sub-pixel bits; geometry: CPU %.3f s, engine %.3f s (pipelines included)\n",
              context().info().name.c_str(), context().limits().subPixelPrecisionBits,
              std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
  const Agreement a = compare(cpu, gpu);
  print("engine vs CPU, nominal rig", a);
  expect_projector_agreement(a);
  EXPECT_LT(a.lit_disagreement, kLitDisagreement);
  EXPECT_LT(a.off_edge_disagreement, kOffEdgeDisagreement);
  // The same scene twice: identical (the frames' noise then depends on the seed alone).
  const calib::SimCapture again = calib::simulate_geometry_engine(context(), rig, surface);
  EXPECT_EQ(cv::norm(gpu.lit, again.lit, cv::NORM_L1), 0.0);
  EXPECT_EQ(cv::norm(gpu.shade, again.shade, cv::NORM_L1), 0.0);
}

// A projector with a barrel distortion (k1 -0.45, k2 0.15; border pixels move 7.3 px): the
// engine rasterises a pinhole covering the lens's field and the lens is applied per pixel on the
// CPU (calib/sim_rig_engine.cpp), so the projector-coordinate bounds above hold unchanged. The
// lit mask cannot agree as closely: the engine's shadow map now samples the projector's view on
// another grid (the pinhole cover's pixels, not the lens's), and the shadow test's nearest-pixel
// lookup decides differently at shadow edges and grazing flanks. How much a grid change alone
// moves it is measured on the pinhole rig (the engine's projector shifted by (0.37, 0.29) px, the
// same rays): the distorted rig's disagreement must stay within that. The distortion is really
// applied: the CPU reference of the pinhole rig is far from the engine's distorted render.
TEST_F(SimRigEngineTest, EngineGeometryAgreesOnADistortedProjector) {
  const auto& surface = test::prototype_surface();
  calib::SimSettings s = calib::SimSettings::preset("nominal");
  s.projector_distortion = calib::parse_distortion("barrel");
  const calib::SimRig rig = calib::make_sim_rig(s, surface);
  const calib::SimCapture cpu = calib::simulate_geometry(rig, surface);
  const calib::SimCapture gpu = calib::simulate_geometry_engine(context(), rig, surface);
  const Agreement a = compare(cpu, gpu);
  print("engine vs CPU, distorted projector", a);
  expect_projector_agreement(a);

  const calib::SimRig plain = calib::make_sim_rig(calib::SimSettings::preset("nominal"), surface);
  calib::SimRig regridded = plain;
  regridded.projector.intrinsics.cx += 0.37;
  regridded.projector.intrinsics.cy += 0.29;
  regridded.projector.intrinsics.width += 1;  // the same field: the face is far from the border
  regridded.projector.intrinsics.height += 1;
  const calib::SimCapture plain_cpu = calib::simulate_geometry(plain, surface);
  const Agreement grid = compare(plain_cpu, calib::simulate_geometry_engine(context(), regridded, surface));
  print("pinhole rig, engine's shadow grid shifted (0.37, 0.29) px", grid);
  EXPECT_LT(a.lit_disagreement, grid.lit_disagreement);
  EXPECT_LT(a.off_edge_disagreement, grid.off_edge_disagreement);

  const Agreement pinhole = compare(plain_cpu, gpu);
  print("engine (distorted) vs CPU pinhole rig", pinhole);
  EXPECT_GT(pinhole.median_px, 100 * kMedianPx);
}

// Negative control: the same comparison with the engine's camera moved by 1 mm sideways must
// fail every projector-coordinate bound by far (1 mm at 600 mm is a few camera pixels).
TEST_F(SimRigEngineTest, CameraMovedOneMillimetreDisagrees) {
  const auto& surface = test::prototype_surface();
  const calib::SimRig rig = calib::make_sim_rig(calib::SimSettings::preset("nominal"), surface);
  calib::SimRig moved = rig;
  const calib::Vec3 side = rig.camera.pose.rotation.transpose() * calib::Vec3::UnitX();  // the camera's x in the block
  moved.camera.pose.translation -= rig.camera.pose.rotation * side;                      // centre + 1 mm along it
  ASSERT_NEAR((moved.camera.pose.centre() - rig.camera.pose.centre()).norm(), 1.0, 1e-9);
  const Agreement a = compare(calib::simulate_geometry(rig, surface), calib::simulate_geometry_engine(context(), moved, surface));
  print("engine (camera moved 1 mm) vs CPU", a);
  EXPECT_GT(a.median_px, 100 * kMedianPx);
  EXPECT_GT(a.p99_px, 100 * kP99Px);
  EXPECT_GT(a.lit_disagreement, 10 * kLitDisagreement);
}

// The nominal thresholds on the engine's render: decode, solve, grade.
TEST_F(SimRigEngineTest, NominalThresholdsHoldOnTheEngineRender) {
  const calib::SimRun run = calib::run_simulation(calib::SimSettings::preset("nominal"), test::prototype_surface(), {},
                                                  nullptr, {}, calib::engine_geometry(context()));
  const auto& r = run.report;
  std::printf("engine render, nominal: decode_valid %.4f, gross %.5f, corr_rms %.4f px, reproj %.4f px, misreg %.4f px, "
              "quality %s (render %.2f s)\n",
              r.decode_valid, r.gross_errors, r.corr_rms_px, r.reproj_rms_px, r.misreg_px, r.quality.grade.c_str(),
              r.seconds_render);
  EXPECT_GE(r.decode_valid, 0.80);
  EXPECT_LE(r.gross_errors, 0.001);
  EXPECT_LE(r.corr_rms_px, 0.30);
  EXPECT_LE(r.reproj_rms_px, 0.30);
  EXPECT_LE(r.misreg_px, 0.05);
  EXPECT_TRUE(r.quality.good) << r.quality.grade;
}

}  // namespace
}  // namespace likeness
