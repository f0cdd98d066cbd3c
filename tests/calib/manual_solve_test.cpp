// The manual path: 20 landmarks with 1 px click noise register the projector to the issue's
// 0.75 px mean; too few, collinear or coplanar landmarks are refused with a reason; the accept
// rule and the edit history behave.
#include <random>

#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "calib/manual_solve.h"
#include "calib/sim_rig.h"
#include "tests/calib/sim_fixture.h"
#include "tests/support/expect_error.h"

namespace likeness::calib {
namespace {

// Mean misregistration over every surface vertex the true projector sees in its image.
double mean_misregistration(const Surface& s, const SimRig& rig, const Device& estimate, GlassModel model) {
  double sum = 0;
  int n = 0;
  for (const auto& x : s.positions) {
    Vec2 t, e;
    if (!project_through_glass(rig.projector, rig.glass, x, t) || !rig.projector.intrinsics.contains(t)) continue;
    if (!project_with_model(estimate, rig.glass, model, x, e)) return 1e9;
    sum += (t - e).norm();
    ++n;
  }
  return sum / n;
}

std::vector<Landmark> clicks(const Surface& s, const SimRig& rig, const std::vector<uint32_t>& vertices, double noise,
                             std::mt19937& rng) {
  std::normal_distribution<double> click(0.0, noise);
  std::vector<Landmark> out;
  for (uint32_t v : vertices) {
    Vec2 p;
    EXPECT_TRUE(project_through_glass(rig.projector, rig.glass, s.positions[v], p));
    out.push_back({v, p + Vec2(click(rng), click(rng))});
  }
  return out;
}

TEST(ManualSolve, TwentyLandmarksWithOnePixelClickNoise) {
  const auto& s = test::prototype_surface();
  const SimRig rig = make_sim_rig(SimSettings::preset("nominal"), s);
  std::mt19937 rng(11);
  double total = 0, total10 = 0;
  const int trials = 20;
  const std::vector<uint32_t> ten(prototype_landmark_vertices().begin(), prototype_landmark_vertices().begin() + 10);
  for (int t = 0; t < trials; ++t) {
    const auto m = solve_manual(s, clicks(s, rig, prototype_landmark_vertices(), 1.0, rng), rig.projector.intrinsics, rig.glass);
    total += mean_misregistration(s, rig, m.projector, GlassModel::Apparent);
    const auto m10 = solve_manual(s, clicks(s, rig, ten, 1.0, rng), rig.projector.intrinsics, rig.glass);
    total10 += mean_misregistration(s, rig, m10.projector, GlassModel::Apparent);
  }
  std::printf("manual, 1 px click noise (per axis), %d trials: 20 points %.3f px, 10 points %.3f px mean misregistration\n",
              trials, total / trials, total10 / trials);
  EXPECT_LE(total / trials, 0.75);
  EXPECT_GT(total10 / trials, total / trials);  // more points help: the figure responds to the data
  // Exact clicks register almost perfectly (only the paraxial model's own error is left).
  const auto exact = solve_manual(s, clicks(s, rig, prototype_landmark_vertices(), 0.0, rng), rig.projector.intrinsics, rig.glass);
  EXPECT_LT(mean_misregistration(s, rig, exact.projector, GlassModel::Apparent), 0.1);
  EXPECT_TRUE(exact.acceptable);
}

TEST(ManualSolve, AcceptIsRefusedAboveOnePixelRms) {
  const auto& s = test::prototype_surface();
  const SimRig rig = make_sim_rig(SimSettings::preset("nominal"), s);
  std::mt19937 rng(5);
  const auto m = solve_manual(s, clicks(s, rig, prototype_landmark_vertices(), 4.0, rng), rig.projector.intrinsics, rig.glass);
  EXPECT_GT(m.rms_px, 1.0);
  EXPECT_FALSE(m.acceptable);
  EXPECT_NE(m.reason.find("above 1.00 px"), std::string::npos) << m.reason;
  ASSERT_EQ(m.residual_px.size(), 20u);
}

TEST(ManualSolve, BadLandmarkSetsAreRefusedWithAReason) {
  const auto& s = test::prototype_surface();
  const SimRig rig = make_sim_rig(SimSettings::preset("nominal"), s);
  std::mt19937 rng(5);
  const auto solve_clicks = [&](const std::vector<Landmark>& l, ManualOptions o = {}) {
    solve_manual(s, l, rig.projector.intrinsics, rig.glass, o);
  };
  EXPECT_ERROR_CONTAINS(solve_clicks(clicks(s, rig, {1, 4, 10, 152, 33}, 0.0, rng)), "too few points");
  // Points on one line (a surface edited so that its first 8 vertices are collinear).
  Surface line = s;
  for (uint32_t v = 0; v < 8; ++v) line.positions[v] = Vec3(1.0 * v, 2.0 * v, -50.0 - v);
  std::vector<Landmark> on_line;
  for (uint32_t v = 0; v < 8; ++v) on_line.push_back({v, Vec2(100 + v, 100 + 2 * v)});
  EXPECT_ERROR_CONTAINS(solve_manual(line, on_line, rig.projector.intrinsics, rig.glass), "collinear");
  // Midline landmarks (x = 0 plane) with a free focal length: coplanar.
  ManualOptions free;
  free.free_focal = true;
  EXPECT_ERROR_CONTAINS(solve_clicks(clicks(s, rig, {0, 1, 2, 4, 5, 6, 8, 9, 10, 152, 17}, 0.0, rng), free),
                        "coplanar");
  auto twice = clicks(s, rig, prototype_landmark_vertices(), 0.0, rng);
  twice[3].vertex = twice[2].vertex;
  EXPECT_ERROR_CONTAINS(solve_clicks(twice), "placed twice");
  auto out_of_range = clicks(s, rig, prototype_landmark_vertices(), 0.0, rng);
  out_of_range[0].vertex = 9999;
  EXPECT_ERROR_CONTAINS(solve_clicks(out_of_range), "out of range");
}

TEST(ManualSolve, SessionEditsResolveAndUndo) {
  const auto& s = test::prototype_surface();
  const SimRig rig = make_sim_rig(SimSettings::preset("nominal"), s);
  LandmarkSession session(s, rig.projector.intrinsics, rig.glass);
  std::mt19937 rng(3);
  const auto truth = clicks(s, rig, prototype_landmark_vertices(), 0.0, rng);
  for (size_t i = 0; i < 5; ++i) session.place(truth[i].vertex, truth[i].projector);
  EXPECT_FALSE(session.solve().has_value());
  EXPECT_NE(session.last_error().find("too few"), std::string::npos);
  for (size_t i = 5; i < truth.size(); ++i) session.place(truth[i].vertex, truth[i].projector);
  ASSERT_TRUE(session.solve().has_value());
  const double good = session.solve()->rms_px;
  EXPECT_LT(good, 0.2);
  session.nudge(truth[0].vertex, Vec2(25, 0));  // a bad drag
  EXPECT_GT(session.solve()->rms_px, good + 1.0);
  EXPECT_TRUE(session.undo());
  EXPECT_NEAR(session.solve()->rms_px, good, 1e-6);
  session.nudge(truth[0].vertex, Vec2(6, -4));
  const double nudged_rms = session.solve()->rms_px;
  Vec2 predicted;
  ASSERT_TRUE(project_with_model(session.solve()->projector, rig.glass, GlassModel::Apparent,
                                 s.positions[truth[0].vertex], predicted));
  session.snap(truth[0].vertex);  // onto the current solve's projection of the vertex
  EXPECT_LT((session.landmarks()[0].projector - predicted).norm(), 1e-9);
  EXPECT_LT(session.solve()->rms_px, nudged_rms);
  EXPECT_EQ(session.landmarks().size(), truth.size());
}

}  // namespace
}  // namespace likeness::calib
