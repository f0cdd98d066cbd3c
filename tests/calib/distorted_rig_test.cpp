// The face loop with a distorted projector lens (calib/geometry.h). The simulated rig's projector
// gets a barrel distortion; its truth (CPU reference) projects through it. Figures:
// - the one-time intrinsics bench (Moreno-Taubin) with that projector recovers k1 and k2 when the
//   distortion is solved (--distortion);
// - the whole automatic loop (render, decode, solve) with the distortion known from that bench's
//   intrinsics file meets the nominal thresholds; the same capture solved with the
//   distortion zeroed (the pinhole the pipeline used to assume) misses them: the negative control;
// - the warp map baked from the distorted calibration lands each surface point where the true
//   projector puts it; the pinhole's warp does not.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "calib/intrinsics_file.h"
#include "calib/intrinsics_sim.h"
#include "calib/projector_intrinsics.h"
#include "calib/warp_map.h"
#include "tests/calib/bench_fixture.h"
#include "tests/calib/sim_fixture.h"

namespace likeness::calib {
namespace {

using test::prototype_surface;

// A barrel lens, k1 -0.45, k2 0.15 (`--projector-distortion barrel`): 7.3 px at the border of
// this 12-degree lens. Why not the k1 -0.15 of a wide lens: on a long-throw lens that moves the
// border 2.4 px but the face, in the middle, by so little that a pinhole's pose absorbs it to
// 0.039 px (exact correspondences), under the 0.05 px target: no test of anything.
SimSettings distorted_settings() {
  SimSettings s = SimSettings::preset("nominal");
  s.projector_distortion = parse_distortion("barrel");
  return s;
}

const SimRig& distorted_rig() {
  static const SimRig rig = make_sim_rig(distorted_settings(), prototype_surface());
  return rig;
}

// The bench of calib/intrinsics_sim.h with the distorted projector: its corners in the projector.
const test::BenchRun& bench() {
  static const test::BenchRun b = [] {
    IntrinsicsBench setup;
    setup.capture = SimSettings::preset("nominal");
    setup.projector = distorted_rig().projector.intrinsics;
    setup.placements = spread_board_placements(12);
    return test::run_bench(setup);
  }();
  return b;
}

// Solved with the distortion free: what `likeness calib intrinsics --simulate nominal
// --projector-distortion barrel --distortion` writes, through the file's text and back.
const IntrinsicsFile& bench_file() {
  static const IntrinsicsFile file = [] {
    IntrinsicsOptions options;
    options.solve_distortion = true;
    IntrinsicsFile f;
    f.projector_name = "barrel bench";
    f.method = "simulated";
    f.board = bench().captures.board;
    f.fit = calibrate_projector_intrinsics(bench().corners, f.board, 640, 400, options);
    return parse_intrinsics_file(format_intrinsics_file(f), "bench.intrinsics");
  }();
  return file;
}

// The largest difference between two lenses' radial distortion, in pixels of `b`'s focal length,
// over the normalised radii of `b`'s image (out to its corners): how differently they bend a ray.
double radial_difference_px(const Intrinsics& a, const Intrinsics& b) {
  double reach = 0;
  for (const Vec2& c : {Vec2(-0.5, -0.5), Vec2(b.width - 0.5, -0.5), Vec2(-0.5, b.height - 0.5), Vec2(b.width - 0.5, b.height - 0.5)})
    reach = std::max(reach, b.distorted_of_pixel(c).norm());
  const auto bend = [](const Intrinsics& in, double r) {
    const auto& k = in.distortion;
    const double r2 = r * r;
    return r * r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
  };
  double worst = 0;
  for (int i = 0; i <= 200; ++i) {
    const double r = reach * i / 200;
    worst = std::max(worst, std::abs(bend(a, r) - bend(b, r)) * b.fx);
  }
  return worst;
}

const ProjectorIntrinsics& bench_pinhole() {
  static const ProjectorIntrinsics pin =
      calibrate_projector_intrinsics(bench().corners, bench().captures.board, 640, 400, {});
  return pin;
}

TEST(DistortedRig, TheLensMovesBorderPixelsBySeveralPixels) {
  const Intrinsics& in = distorted_rig().projector.intrinsics;
  const double moved = in.max_border_displacement_px();
  std::printf("projector f %.1f px, k1 %.3f k2 %.3f: border pixels move by up to %.2f px\n", in.fx, in.distortion[0],
              in.distortion[1], moved);
  EXPECT_GT(moved, 2.0);
}

void check_the_bench_recovers_k1_and_k2() {
  const Intrinsics& t = distorted_rig().projector.intrinsics;
  const ProjectorIntrinsics& p = bench_file().fit;
  const auto& k = p.intrinsics.distortion;
  const double field = radial_difference_px(p.intrinsics, t);
  std::printf("bench: k1 %.4f (true %.4f) k2 %.4f (true %.4f); fx %.2f (true %.2f, std %.2f) cx %.2f (true %.2f, std "
              "%.2f) cy %.2f (true %.2f, std %.2f); rms %.4f px; border displacement %.3f px (true %.3f); radial "
              "distortion within %.3f px of the truth out to the corners\n",
              k[0], t.distortion[0], k[1], t.distortion[1], p.intrinsics.fx, t.fx, p.fx_std, p.intrinsics.cx, t.cx,
              p.cx_std, p.intrinsics.cy, t.cy, p.cy_std, p.rms_px, p.intrinsics.max_border_displacement_px(),
              t.max_border_displacement_px(), field);
  EXPECT_LT(p.rms_px, 0.15);
  EXPECT_LT(std::abs(k[0] - t.distortion[0]), 0.03);
  EXPECT_LT(std::abs(p.intrinsics.fx / t.fx - 1), 0.005);
  EXPECT_LT(std::abs(p.intrinsics.cx - t.cx), 3 * p.cx_std);
  EXPECT_LT(std::abs(p.intrinsics.cy - t.cy), 3 * p.cy_std);
  // k2 alone is not observable at this 12-degree lens (its whole effect at the corners is 0.09 px,
  // the corners' noise is 0.1 px) and trades with k1; the radial bend they make together is.
  EXPECT_LT(field, 0.5);
  // Negative control: the same corners fitted as a pinhole reproject worse (measured 1.57x).
  std::printf("bench as a pinhole: rms %.4f px, fx %.2f\n", bench_pinhole().rms_px, bench_pinhole().intrinsics.fx);
  EXPECT_GT(bench_pinhole().rms_px, 1.3 * p.rms_px);
}

void print(const char* name, const SimReport& r) {
  std::printf("%s: decode_valid %.4f gross %.5f corr_rms %.4f px reproj %.4f px misreg %.4f px quality %s\n", name,
              r.decode_valid, r.gross_errors, r.corr_rms_px, r.reproj_rms_px, r.misreg_px, r.quality.grade.c_str());
}

const SimRun& distorted_run() {
  static const SimRun run = [] {
    const Intrinsics known = intrinsics_for_solve(bench_file(), 640, 400, "bench.intrinsics");
    return run_simulation(distorted_settings(), prototype_surface(), {}, &known);
  }();
  return run;
}

void check_known_distortion_meets_the_nominal_thresholds() {
  const SimReport& r = distorted_run().report;
  print("distorted rig, bench intrinsics", r);
  EXPECT_GE(r.decode_valid, 0.80);
  EXPECT_LE(r.gross_errors, 0.001);
  EXPECT_LE(r.reproj_rms_px, 0.30);
  EXPECT_LE(r.misreg_px, 0.05);
  EXPECT_EQ(r.quality.grade, "good");
}

void check_the_same_capture_solved_as_a_pinhole_misses_them() {
  const SimRun& run = distorted_run();
  const auto corr = make_correspondences(run.decode, run.capture.camera_view, 2);
  const auto misreg_of = [&](const Intrinsics& in, double& reproj) {
    const SolveResult solved = solve_projector(corr, in, run.report.truth.glass, {});
    reproj = solved.rms_px;
    return misregistration_px(run.capture, run.report.truth.projector, solved.projector, run.report.truth.glass,
                              GlassModel::Apparent);
  };
  double reproj_true = 0, reproj_zeroed = 0, reproj_bench_pinhole = 0;
  const double with_truth = misreg_of(run.report.truth.projector.intrinsics, reproj_true);
  Intrinsics zeroed = run.report.truth.projector.intrinsics;
  zeroed.distortion = {};
  const double misreg_zeroed = misreg_of(zeroed, reproj_zeroed);
  const double misreg_bench_pinhole = misreg_of(bench_pinhole().intrinsics, reproj_bench_pinhole);
  std::printf("same capture: true lens reproj %.4f misreg %.4f px; distortion zeroed reproj %.4f misreg %.4f px; the "
              "bench's pinhole fit reproj %.4f misreg %.4f px\n",
              reproj_true, with_truth, reproj_zeroed, misreg_zeroed, reproj_bench_pinhole, misreg_bench_pinhole);
  EXPECT_GT(misreg_zeroed, 0.05);
  EXPECT_GT(misreg_zeroed, 2 * run.report.misreg_px);
  EXPECT_GT(misreg_bench_pinhole, 0.05);
}

// One test for the three: each process builds the bench and renders the rig once (15 s debug),
// and ctest runs every test in a process of its own.
TEST(DistortedRig, BenchRecoversTheLensWhichThenMeetsTheThresholdsAPinholeMisses) {
  {
    SCOPED_TRACE("the bench recovers k1 and k2");
    check_the_bench_recovers_k1_and_k2();
  }
  {
    SCOPED_TRACE("the known distortion meets the nominal thresholds");
    check_known_distortion_meets_the_nominal_thresholds();
  }
  {
    SCOPED_TRACE("the same capture solved as a pinhole misses them");
    check_the_same_capture_solved_as_a_pinhole_misses_them();
  }
}

// Texture coordinate -> surface point: the triangles binned by their uv bounding boxes.
class UvLookup {
 public:
  explicit UvLookup(const Surface& s) : s_(s), bins_(size_t(kBins * kBins)) {
    for (size_t t = 0; t < s.triangles.size(); ++t) {
      Vec2 lo = s.uvs[s.triangles[t][0]], hi = lo;
      for (uint32_t v : s.triangles[t]) { lo = lo.cwiseMin(s.uvs[v]); hi = hi.cwiseMax(s.uvs[v]); }
      for (int y = cell(lo.y()); y <= cell(hi.y()); ++y)
        for (int x = cell(lo.x()); x <= cell(hi.x()); ++x) bins_[size_t(y * kBins + x)].push_back(t);
    }
  }
  bool point(const Vec2& uv, Vec3& out) const {
    for (size_t t : bins_[size_t(cell(uv.y()) * kBins + cell(uv.x()))]) {
      const auto& tri = s_.triangles[t];
      const Vec2 a = s_.uvs[tri[0]], b = s_.uvs[tri[1]], c = s_.uvs[tri[2]];
      const double det = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      if (std::abs(det) < 1e-15) continue;
      const double w1 = ((uv - a).x() * (c - a).y() - (uv - a).y() * (c - a).x()) / det;
      const double w2 = ((b - a).x() * (uv - a).y() - (b - a).y() * (uv - a).x()) / det;
      if (w1 < -1e-9 || w2 < -1e-9 || w1 + w2 > 1 + 1e-9) continue;
      out = (1 - w1 - w2) * s_.positions[tri[0]] + w1 * s_.positions[tri[1]] + w2 * s_.positions[tri[2]];
      return true;
    }
    return false;
  }

 private:
  static constexpr int kBins = 64;
  static int cell(double u) { return std::clamp(int(u * kBins), 0, kBins - 1); }
  const Surface& s_;
  std::vector<std::vector<size_t>> bins_;
};

struct Landing {
  double median = 0, max = 0;
  size_t pixels = 0;
};

// For every 2nd projector pixel the map lights: the surface point its uv names, projected by the
// true projector (exact refraction, the true lens); the distance to the pixel is the error.
Landing warp_landing(const WarpMap& map, const SimRig& rig, const UvLookup& lookup) {
  std::vector<double> e;
  for (int y = 0; y < map.height; y += 2)
    for (int x = 0; x < map.width; x += 2) {
      const size_t i = size_t(y) * size_t(map.width) + size_t(x);
      if (map.uvm[3 * i + 2] < 0.5f) continue;
      Vec3 X;
      Vec2 p;
      if (!lookup.point(Vec2(map.uvm[3 * i], map.uvm[3 * i + 1]), X) ||
          !project_through_glass(rig.projector, rig.glass, X, p))
        continue;
      e.push_back((p - Vec2(x, y)).norm());
    }
  Landing l;
  l.pixels = e.size();
  if (e.empty()) return l;
  std::sort(e.begin(), e.end());
  l.median = e[e.size() / 2];
  l.max = e.back();
  return l;
}

TEST(DistortedRig, TheWarpLandsWhereTheTrueProjectorPutsTheSurface) {
  const Surface& s = prototype_surface();
  const SimRig& rig = distorted_rig();
  const UvLookup lookup(s);
  const auto warp_of = [&](const Device& projector) {
    return bake_warp_map(test::calibration_of(projector, rig.glass, GlassModel::Exact), s);
  };
  const Landing good = warp_landing(warp_of(rig.projector), rig, lookup);
  // The method's own floor: the same measure on the pinhole rig (the bake interpolates linearly
  // inside each projected triangle, the exact refraction is not linear there).
  const SimRig plain = make_sim_rig(SimSettings::preset("nominal"), s);
  const Landing floor = warp_landing(bake_warp_map(test::calibration_of(plain.projector, plain.glass, GlassModel::Exact), s),
                                     plain, lookup);
  Device pinhole = rig.projector;
  pinhole.intrinsics.distortion = {};
  const Landing bad = warp_landing(warp_of(pinhole), rig, lookup);
  std::printf("warp on the distorted rig: %zu pixels, median %.4f px, max %.4f px; pinhole rig (floor): median %.4f px, "
              "max %.4f px; distortion ignored: median %.3f px, max %.3f px\n",
              good.pixels, good.median, good.max, floor.median, floor.max, bad.median, bad.max);
  EXPECT_GT(good.pixels, 20000u);
  // Within the floor's own figures plus 20% (the lens bends the triangles a little).
  EXPECT_LT(good.median, 1.2 * floor.median + 1e-3);
  EXPECT_LT(good.max, 1.2 * floor.max + 1e-3);
  EXPECT_GT(bad.median, 5 * good.median);
}

}  // namespace
}  // namespace likeness::calib
