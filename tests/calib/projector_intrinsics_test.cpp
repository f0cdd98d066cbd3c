// One-time projector intrinsics (Moreno-Taubin) on the simulated bench: a checkerboard in known
// poses lit by the Gray-code sequence, rendered with the face rig's camera model (gamma, blur,
// noise 2 levels, 8 bits). The truth to recover is the face rig's own projector (640x400, a
// 12-degree long-throw lens), so the recovered intrinsics are then given to the manual face
// solve, where known intrinsics matter most.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "calib/intrinsics_file.h"
#include "calib/intrinsics_sim.h"
#include "calib/manual_solve.h"
#include "calib/projector_intrinsics.h"
#include "tests/calib/bench_fixture.h"
#include "tests/calib/sim_fixture.h"
#include "tests/support/expect_error.h"

namespace likeness::calib {
namespace {

using test::prototype_surface;

Intrinsics true_projector() { return make_sim_rig(SimSettings::preset("nominal"), prototype_surface()).projector.intrinsics; }

using test::BenchRun;

const BenchRun& bench_run(const std::string& key, const std::vector<BoardPlacement>& placements) {
  static std::map<std::string, BenchRun> runs;
  auto it = runs.find(key);
  if (it != runs.end()) return it->second;
  IntrinsicsBench bench;
  bench.capture = SimSettings::preset("nominal");
  bench.projector = true_projector();
  bench.placements = placements;
  return runs.emplace(key, test::run_bench(bench)).first->second;
}

const BenchRun& spread() { return bench_run("spread", spread_board_placements(12)); }

const ProjectorIntrinsics& recovered() {
  static const ProjectorIntrinsics p = [] {
    const Intrinsics t = true_projector();
    return calibrate_projector_intrinsics(spread().corners, spread().captures.board, t.width, t.height);
  }();
  return p;
}

TEST(ProjectorIntrinsics, CornersLandOnTheTrueProjectorPixels) {
  const auto& run = spread();
  double sum = 0;
  int n = 0;
  for (size_t v = 0; v < run.corners.size(); ++v) {
    const auto& c = run.corners[v];
    ASSERT_TRUE(c.problem.empty()) << c.problem;
    EXPECT_EQ(int(c.corner.size()), run.captures.board.corner_count());
    // findChessboardCorners may number the grid from either end: compare with the nearest truth.
    for (const Vec2& p : c.projector) {
      double best = 1e9;
      for (const Vec2& t : run.captures.views[v].true_projector) best = std::min(best, (p - t).norm());
      sum += best * best;
      ++n;
    }
  }
  const double rms = std::sqrt(sum / n);
  std::printf("projector corners: %d in %zu poses, RMS %.4f px from the truth\n", n, run.corners.size(), rms);
  // Measured 0.10 px: the camera's corner finder (0.12 camera px at 1.2 camera px per projector
  // pixel) sets it; a homography off by a pixel would be 10 times this.
  EXPECT_LT(rms, 0.15);
}

TEST(ProjectorIntrinsics, RecoversTheSimulatedProjector) {
  const Intrinsics t = true_projector();
  const ProjectorIntrinsics& p = recovered();
  std::printf("fx %.2f (true %.2f, std %.2f) fy %.2f (true %.2f, std %.2f) cx %.2f (true %.2f, std %.2f) "
              "cy %.2f (true %.2f, std %.2f) rms %.4f px, tilt spread %.1f deg\n",
              p.intrinsics.fx, t.fx, p.fx_std, p.intrinsics.fy, t.fy, p.fy_std, p.intrinsics.cx, t.cx, p.cx_std,
              p.intrinsics.cy, t.cy, p.cy_std, p.rms_px, p.tilt_spread_deg);
  EXPECT_EQ(p.poses, 12);
  EXPECT_LT(p.rms_px, 0.15);
  // The fit's own uncertainty is honest: every error within 3 standard deviations...
  EXPECT_LT(std::abs(p.intrinsics.fx - t.fx), 3 * p.fx_std);
  EXPECT_LT(std::abs(p.intrinsics.fy - t.fy), 3 * p.fy_std);
  EXPECT_LT(std::abs(p.intrinsics.cx - t.cx), 3 * p.cx_std);
  EXPECT_LT(std::abs(p.intrinsics.cy - t.cy), 3 * p.cy_std);
  // ...and small: focal length within 0.5% (measured 0.26%), centre within 2% of the image
  // (measured 1.3 and 2.5 px). A single face view leaves the focal length 0.4-7% off.
  EXPECT_LT(std::abs(p.intrinsics.fx / t.fx - 1), 0.005);
  EXPECT_LT(std::abs(p.intrinsics.fy / t.fy - 1), 0.005);
  EXPECT_LT(std::abs(p.intrinsics.cx - t.cx), 0.02 * t.width);
  EXPECT_LT(std::abs(p.intrinsics.cy - t.cy), 0.02 * t.height);
  EXPECT_LT(max_distortion_displacement_px(p), 1e-12);  // pinhole unless --distortion
}

// Where intrinsics matter: the manual path (10 landmarks, 1 px click noise). The recovered
// intrinsics register about as well as the true ones and clearly better than solving focal
// length and centre from the landmarks.
TEST(ProjectorIntrinsics, RecoveredIntrinsicsServeTheManualSolve) {
  const auto& s = prototype_surface();
  const SimRig rig = make_sim_rig(SimSettings::preset("nominal"), s);
  const std::vector<uint32_t> ten(prototype_landmark_vertices().begin(), prototype_landmark_vertices().begin() + 10);
  const auto misreg = [&](const Device& e) {
    double sum = 0;
    int n = 0;
    for (const auto& x : s.positions) {
      Vec2 a, b;
      if (!project_through_glass(rig.projector, rig.glass, x, a) || !rig.projector.intrinsics.contains(a)) continue;
      if (!project_with_model(e, rig.glass, GlassModel::Apparent, x, b)) return 1e9;
      sum += (a - b).norm();
      ++n;
    }
    return sum / n;
  };
  std::mt19937 rng(5);
  std::normal_distribution<double> click(0.0, 1.0);
  ManualOptions free_intrinsics;
  free_intrinsics.free_focal = free_intrinsics.free_centre = true;
  double with_truth = 0, with_file = 0, with_free = 0;
  const int trials = 20;
  for (int t = 0; t < trials; ++t) {
    std::vector<Landmark> l;
    for (uint32_t v : ten) {
      Vec2 p;
      ASSERT_TRUE(project_through_glass(rig.projector, rig.glass, s.positions[v], p));
      l.push_back({v, p + Vec2(click(rng), click(rng))});
    }
    with_truth += misreg(solve_manual(s, l, rig.projector.intrinsics, rig.glass).projector);
    with_file += misreg(solve_manual(s, l, recovered().intrinsics, rig.glass).projector);
    with_free += misreg(solve_manual(s, l, rig.projector.intrinsics, rig.glass, free_intrinsics).projector);
  }
  std::printf("manual, 10 landmarks, %d trials: true intrinsics %.3f px, recovered %.3f px, free focal+centre %.3f px\n",
              trials, with_truth / trials, with_file / trials, with_free / trials);
  EXPECT_LT(with_file, 1.15 * with_truth);
  EXPECT_LT(with_file, 0.8 * with_free);
}

TEST(ProjectorIntrinsics, TooFewPosesAreRefused) {
  const Intrinsics t = true_projector();
  const std::vector<BoardCorners> two(spread().corners.begin(), spread().corners.begin() + 2);
  ASSERT_ERROR_CONTAINS(calibrate_projector_intrinsics(two, spread().captures.board, t.width, t.height),
                        "2 usable board poses, need at least 3")
      << "two poses were accepted";
  // A pose without its board, or with too few decoded corners, is dropped and named.
  std::vector<BoardCorners> three = two;
  three.push_back(spread().corners[2]);
  three.back().problem = "the camera does not see all 8x5 inner corners in the white frame";
  three.back().name = "pose-blocked";
  ASSERT_ERROR_CONTAINS(calibrate_projector_intrinsics(three, spread().captures.board, t.width, t.height),
                        "pose-blocked: the camera does not see")
      << "a pose without its board was counted";
}

// The degenerate set: boards that all face the projector squarely (shifted only) cannot tell the
// focal length from the board's distance; the fit says so instead of returning a number.
TEST(ProjectorIntrinsics, ParallelBoardsAreRefused) {
  const Intrinsics t = true_projector();
  const auto& run = bench_run("parallel", parallel_board_placements(4));
  double accepted_fx = 0;  // set only if the fit is (wrongly) accepted, for the failure message
  const std::string e = likeness::test::error_message(
      [&] {
        accepted_fx = calibrate_projector_intrinsics(run.corners, run.captures.board, t.width, t.height).intrinsics.fx;
      },
      "parallel boards");
  ASSERT_FALSE(e.empty()) << "parallel boards were accepted: fx " << accepted_fx;
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("refused"), std::string::npos) << e;
  EXPECT_NE(e.find("uncertain"), std::string::npos) << e;
}

IntrinsicsFile sample_file() {
  IntrinsicsFile f;
  f.projector_name = "bench projector";
  f.method = "simulated";
  f.fit = recovered();
  f.board = spread().captures.board;
  return f;
}

TEST(IntrinsicsFile, RoundTripsAndFeedsTheSolve) {
  const auto dir = std::filesystem::temp_directory_path() / "likeness-intrinsics-test";
  std::filesystem::create_directories(dir);
  const IntrinsicsFile f = sample_file();
  save_intrinsics_file(f, dir / "p.intrinsics");
  const std::string text = read_file(dir / "p.intrinsics");
  EXPECT_TRUE(is_intrinsics_file(text));
  const IntrinsicsFile g = load_intrinsics_file(dir / "p.intrinsics");
  EXPECT_EQ(g.projector_name, f.projector_name);
  EXPECT_DOUBLE_EQ(g.fit.intrinsics.fx, f.fit.intrinsics.fx);
  EXPECT_DOUBLE_EQ(g.fit.intrinsics.cy, f.fit.intrinsics.cy);
  EXPECT_DOUBLE_EQ(g.fit.fx_std, f.fit.fx_std);
  EXPECT_EQ(g.fit.poses, f.fit.poses);
  EXPECT_EQ(g.board.inner_columns, f.board.inner_columns);
  const Intrinsics in = intrinsics_for_solve(g, 640, 400, "p.intrinsics");
  EXPECT_DOUBLE_EQ(in.fx, f.fit.intrinsics.fx);
  std::filesystem::remove_all(dir);
}

TEST(IntrinsicsFile, BadFilesAreRefusedNamingTheField) {
  const std::string good = format_intrinsics_file(sample_file());
  const auto parse = [](const std::string& text) { parse_intrinsics_file(text, "x.intrinsics"); };
  EXPECT_ERROR_CONTAINS(parse(good.substr(0, good.size() / 2)), "x.intrinsics: not a projector intrinsics file");
  EXPECT_ERROR_CONTAINS(parse("{\"format\": \"likeness-calibration\"}"), "not a likeness projector intrinsics file");
  auto j = nlohmann::json::parse(good);
  auto edit = [&](auto change) {
    nlohmann::json k = j;
    change(k);
    return k.dump();
  };
  EXPECT_ERROR_CONTAINS(parse(edit([](nlohmann::json& k) { k["version"] = 2; })), "version 2 is not supported");
  EXPECT_ERROR_CONTAINS(parse(edit([](nlohmann::json& k) { k["projector"].erase("fx"); })),
                        "field 'projector.fx' is missing");
  EXPECT_ERROR_CONTAINS(parse(edit([](nlohmann::json& k) { k["projector"]["fy"] = -3; })), "projector.fx/fy");
  EXPECT_ERROR_CONTAINS(parse(edit([](nlohmann::json& k) { k["projector"]["cx"] = 5000; })), "projector.cx/cy");
  EXPECT_ERROR_CONTAINS(parse(edit([](nlohmann::json& k) { k["projector"]["distortion"] = {0, 0, 0}; })),
                        "projector.distortion");
  EXPECT_ERROR_CONTAINS(parse(edit([](nlohmann::json& k) { k["board"]["inner_rows"] = 1; })), "field 'board'");
  // A lens that folds over the image is refused by the loader, naming the field.
  EXPECT_ERROR_CONTAINS(parse(edit([](nlohmann::json& k) { k["projector"]["distortion"] = {-10.0, 0, 0, 0, 0}; })),
                        "field 'projector.distortion' is refused: the lens distortion folds");
  // Another resolution, or a distortion beyond any rectilinear lens, is refused for the solve.
  const IntrinsicsFile f = sample_file();
  EXPECT_THROW(intrinsics_for_solve(f, 1280, 800, "x.intrinsics"), Error);
  // A real lens's distortion is carried to the solve whole.
  IntrinsicsFile wide = f;
  wide.fit.intrinsics.distortion = {-0.15, 0.05, 0.0005, -0.0003, 0};
  const Intrinsics carried = intrinsics_for_solve(parse_intrinsics_file(format_intrinsics_file(wide), "w"), 640, 400, "w");
  EXPECT_EQ(carried.distortion, wide.fit.intrinsics.distortion);
  IntrinsicsFile bent = f;
  bent.fit.intrinsics.distortion[0] = 4.0;  // k1 at a 12-degree lens: about 58 px at the corners
  EXPECT_ERROR_CONTAINS(intrinsics_for_solve(bent, 640, 400, "x.intrinsics"),
                        "more than any rectilinear projector lens")
      << "an implausible lens was accepted";
}

}  // namespace
}  // namespace likeness::calib
