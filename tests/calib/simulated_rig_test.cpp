// The thresholds on the simulated rig (projector 640x400, camera 800x600): the real
// renderer, decoder and solver against the planted truth.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/calib/sim_fixture.h"

namespace likeness::calib {
namespace {

using test::cached_run;
using test::prototype_surface;

void print(const char* name, const SimReport& r) {
  std::printf("%s: decode_valid %.4f gross %.5f corr_rms %.4f px (integer %.4f) reproj %.4f px misreg %.4f px "
              "scatter %.3f px, lsb-uncertain %.3f, quality %s, %d corr, rot %.2e deg, centre %.3e mm, render %.2f s decode %.2f s solve %.2f s\n",
              name, r.decode_valid, r.gross_errors, r.corr_rms_px, r.integer_rms_px, r.reproj_rms_px, r.misreg_px,
              r.decode_scatter_px, r.uncertain_lsb_share, r.quality.grade.c_str(), r.correspondences, r.rotation_error_deg, r.translation_error_mm, r.seconds_render,
              r.seconds_decode, r.seconds_solve);
}

TEST(SimulatedRig, NominalMeetsEveryThreshold) {
  const auto& r = cached_run("nominal", SimSettings::preset("nominal")).report;
  print("nominal", r);
  EXPECT_GT(r.lit_pixels, 50000);
  EXPECT_GE(r.decode_valid, 0.80);
  EXPECT_LE(r.gross_errors, 0.001);
  EXPECT_LE(r.corr_rms_px, 0.30);
  EXPECT_LE(r.reproj_rms_px, 0.30);
  EXPECT_LE(r.misreg_px, 0.05);
  EXPECT_EQ(r.quality.grade, "good");
}

TEST(SimulatedRig, VeryHarshRigIsLowQualityAndNotAccepted) {
  const auto& r = cached_run("very-harsh", SimSettings::preset("very-harsh")).report;
  print("very-harsh", r);
  EXPECT_EQ(r.quality.grade, "low");
  EXPECT_FALSE(r.quality.good);
  EXPECT_FALSE(r.quality.reasons.empty());
}

// The refraction path is really exercised: at 5 and 15 degrees of incidence the apparent-surface
// solve registers, a solve that ignores the glass (the true surface as a plain pinhole target)
// does not.
class RefractionAngle : public ::testing::TestWithParam<double> {};

TEST_P(RefractionAngle, ApparentSurfaceRegistersIgnoringTheGlassDoesNot) {
  SimSettings s = SimSettings::preset("nominal");
  s.incidence_deg = GetParam();
  const std::string key = "angle" + std::to_string(GetParam());
  const auto& run = cached_run(key, s);
  print(key.c_str(), run.report);
  EXPECT_LE(run.report.misreg_px, 0.05);
  // Same correspondences, glass ignored.
  SolveOptions ignore;
  ignore.model = GlassModel::Ignore;
  ignore.ransac_threshold_px = 20.0;  // the wrong model's residuals are large, keep every point
  const auto corr = make_correspondences(run.decode, run.capture.camera_view, 2);
  const auto solved = solve_projector(corr, run.report.truth.projector.intrinsics, run.report.truth.glass, ignore);
  const double misreg = misregistration_px(run.capture, run.report.truth.projector, solved.projector,
                                           run.report.truth.glass, GlassModel::Ignore);
  std::printf("%s ignoring the glass: misreg %.3f px, reproj %.3f px\n", key.c_str(), misreg, solved.rms_px);
  EXPECT_GE(misreg, 0.3);
}

INSTANTIATE_TEST_SUITE_P(Degrees, RefractionAngle, ::testing::Values(5.0, 15.0));

// Exact correspondences (the truth, no rendering): the pose comes back to 1e-6.
TEST(SimulatedRig, NoiseFreeRigRecoversThePoseTo1e6) {
  const SimSettings s = SimSettings::preset("noise-free");
  const SimRig rig = make_sim_rig(s, prototype_surface());
  {
    // Geometry only: the exact projector coordinate of every lit camera pixel, in double precision.
    const auto view = view_surface(prototype_surface(), s.camera_width, s.camera_height, rig.camera.pose.centre(),
                                   [&](const Vec3& x, Vec2& px) { return project_through_glass(rig.camera, rig.glass, x, px); });
    std::vector<Correspondence> corr;
    for (int y = 0; y < view.height; y += 7)
      for (int x = 0; x < view.width; x += 7) {
        if (!view.hit(x, y)) continue;
        Vec2 p;
        const Vec3 X = view.point[view.index(x, y)];
        if (!project_through_glass(rig.projector, rig.glass, X, p) || !rig.projector.intrinsics.contains(p)) continue;
        corr.push_back({Vec2(x, y), p, X});
      }
    ASSERT_GT(corr.size(), 1000u);
    SolveOptions exact;
    exact.model = GlassModel::Exact;
    const auto r = solve_projector(corr, rig.projector.intrinsics, rig.glass, exact);
    const Mat3 dR = r.projector.pose.rotation * rig.projector.pose.rotation.transpose();
    const double angle = Eigen::AngleAxisd(dR).angle();
    const double centre = (r.projector.pose.centre() - rig.projector.pose.centre()).norm();
    std::printf("noise-free exact solve: rotation %.3e rad, centre %.3e mm, rms %.3e px\n", angle, centre, r.rms_px);
    EXPECT_LT(angle, 1e-6);
    EXPECT_LT(centre / rig.projector.pose.centre().norm(), 1e-6);
    EXPECT_LT(r.rms_px, 1e-6);
    // Negative control: the apparent model on the same data is close but not exact.
    const auto a = solve_projector(corr, rig.projector.intrinsics, rig.glass, {});
    EXPECT_GT((a.projector.pose.centre() - rig.projector.pose.centre()).norm(), 1e-3);
  }
}

TEST(SimulatedRig, SameSeedSameResultsOtherSeedOtherNoise) {
  SimSettings s = SimSettings::preset("nominal");
  s.projector_width = 160;
  s.projector_height = 100;
  s.camera_width = 200;
  s.camera_height = 150;
  const SimRig rig = make_sim_rig(s, prototype_surface());
  const GrayCode code(s.projector_width, s.projector_height);
  const auto a = simulate_capture(s, rig, prototype_surface(), code);
  const auto b = simulate_capture(s, rig, prototype_surface(), code);
  s.seed = 2;
  const auto c = simulate_capture(s, rig, prototype_surface(), code);
  size_t differ_ab = 0, differ_ac = 0;
  for (size_t i = 0; i < a.frames.size(); ++i) {
    differ_ab += size_t(cv::countNonZero(a.frames[i] != b.frames[i]));
    differ_ac += size_t(cv::countNonZero(a.frames[i] != c.frames[i]));
  }
  EXPECT_EQ(differ_ab, 0u);
  EXPECT_GT(differ_ac, 1000u);
  const auto& r1 = cached_run("nominal", SimSettings::preset("nominal")).report;
  const auto r2 = run_simulation(SimSettings::preset("nominal"), prototype_surface()).report;
  EXPECT_EQ(r1.decode_valid, r2.decode_valid);
  EXPECT_EQ(r1.corr_rms_px, r2.corr_rms_px);
  EXPECT_EQ(r1.reproj_rms_px, r2.reproj_rms_px);
  EXPECT_EQ(r1.misreg_px, r2.misreg_px);
}

}  // namespace
}  // namespace likeness::calib
