// The calibration file round-trips, refuses every kind of damage with a reason naming the field,
// refuses another surface or resolution, and a failed save keeps the previous good file.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "calib/calibration_file.h"
#include "calib/sim_rig.h"
#include "calib/warp_map.h"
#include "tests/support/expect_error.h"
#include "tests/support/replaced_once.h"
#include "tests/calib/sim_fixture.h"

namespace likeness::calib {
namespace {

namespace fs = std::filesystem;

Calibration planted() {
  const auto& surface = test::prototype_surface();
  const SimRig rig = make_sim_rig(SimSettings::preset("nominal"), surface);
  Calibration c;
  c.projector_name = "test projector";
  c.projector = rig.projector;
  c.glass = rig.glass;
  c.surface_hash = surface.hash;
  c.surface_source = surface.source;
  c.block_size = surface.block_size;
  for (uint32_t v = 0; v < 30; ++v) {
    Vec2 p;
    project_through_glass(rig.projector, rig.glass, surface.positions[v], p);
    c.correspondences.push_back({Vec2(v, 2.0 * v), p, surface.positions[v]});
  }
  c.stats = {"simulated", 0.12, 30, 30, 0.95, "good", {}};
  return c;
}

void parse_cal_json(const std::string& text) { parse_calibration(text, "cal.json"); }

TEST(CalibrationFile, RoundTripsEveryField) {
  const Calibration c = planted();
  const Calibration d = parse_calibration(format_calibration(c), "mem");
  EXPECT_EQ(d.projector_name, c.projector_name);
  EXPECT_EQ(d.projector.intrinsics.width, 640);
  EXPECT_DOUBLE_EQ(d.projector.intrinsics.fx, c.projector.intrinsics.fx);
  EXPECT_LT((d.projector.pose.rotation - c.projector.pose.rotation).norm(), 1e-15);
  EXPECT_LT((d.projector.pose.translation - c.projector.pose.translation).norm(), 1e-12);
  EXPECT_EQ(d.surface_hash, c.surface_hash);
  ASSERT_EQ(d.correspondences.size(), c.correspondences.size());
  EXPECT_LT((d.correspondences[7].surface - c.correspondences[7].surface).norm(), 1e-12);
  EXPECT_EQ(d.stats.quality, "good");
  EXPECT_EQ(d.model, GlassModel::Apparent);
}

TEST(CalibrationFile, DamageIsRefusedWithTheField) {
  const std::string good = format_calibration(planted());
  EXPECT_ERROR_CONTAINS(parse_cal_json(good.substr(0, good.size() / 2)), "JSON error");
  EXPECT_ERROR_CONTAINS(parse_cal_json("{\"format\": \"something-else\"}"), "not a likeness calibration");
  EXPECT_ERROR_CONTAINS(parse_cal_json(likeness::test::replaced_once(good, "\"version\": 1", "\"version\": 7")), "version 7");
  EXPECT_ERROR_CONTAINS(parse_cal_json(likeness::test::replaced_once(good, "\"index\": 1.52", "\"index\": 0.5")), "glass.index");
  EXPECT_ERROR_CONTAINS(parse_cal_json(likeness::test::replaced_once(good, "\"model\": \"apparent\"", "\"model\": \"wavy\"")), "glass.model");
  EXPECT_ERROR_CONTAINS(parse_cal_json(likeness::test::replaced_once(good, "\"width\": 640", "\"width\": -3")), "projector.width");
  EXPECT_ERROR_CONTAINS(parse_cal_json(likeness::test::replaced_once(good, "\"hash\": \"", "\"hash\": \"0")), "surface.hash");
  EXPECT_ERROR_CONTAINS(parse_cal_json(likeness::test::replaced_once(good, "\"fx\": ", "\"fx\": \"x\", \"unused\": ")), "projector.fx");
  EXPECT_ERROR_CONTAINS(parse_cal_json(likeness::test::replaced_once(good, "\"rotation\": [", "\"rotation\": [2.0,")), "projector.rotation");
  EXPECT_ERROR_CONTAINS(parse_cal_json(likeness::test::replaced_once(good, "\"stats\"", "\"statz\"")), "'stats' is missing");
}

TEST(CalibrationFile, AnotherSurfaceOrResolutionIsRefused) {
  const Calibration c = planted();
  EXPECT_NO_THROW(check_matches(c, c.surface_hash, 640, 400, "cal.json"));
  ASSERT_ERROR_CONTAINS(check_matches(c, "0123456789abcdef", 640, 400, "cal.json"), "not for this surface");
  ASSERT_ERROR_CONTAINS(check_matches(c, c.surface_hash, 1280, 800, "cal.json"),
                        "640x400 projector output, not 1280x800");
  // The surface hash changes with the geometry (a moved vertex) and with the placement.
  Surface moved = test::prototype_surface();
  moved.positions[100].x() += 0.01;
  EXPECT_NE(surface_hash(moved), c.surface_hash);
  Placement deeper;
  deeper.front_margin_mm = 12;
  EXPECT_NE(load_surface(mesh::prototype_mesh_path(), deeper).hash, c.surface_hash);
}

TEST(CalibrationFile, AFailedSaveKeepsThePreviousGoodFile) {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "calib";
  fs::create_directories(dir);
  const fs::path path = dir / "keep.json";
  const Calibration c = planted();
  save_calibration(c, path);
  const std::string before = read_file(path);
  EXPECT_THROW(save_calibration(c, "/proc/likeness-no-such-dir/cal.json"), Error);
  EXPECT_EQ(read_file(path), before);
  EXPECT_NO_THROW(load_calibration(path));
}

TEST(WarpMap, BakesTextureCoordinatesAndRoundTrips) {
  const auto& surface = test::prototype_surface();
  const Calibration c = planted();
  const WarpMap map = bake_warp_map(c, surface);
  EXPECT_GT(map.valid_count(), size_t(0.2 * 640 * 400));
  EXPECT_LT(map.valid_count(), size_t(640 * 400));
  // The nose tip (vertex 1) lands where the calibrated projector sends it, with its own uv.
  Vec2 p;
  ASSERT_TRUE(project_with_model(c.projector, c.glass, c.model, surface.positions[1], p));
  const int x = int(std::lround(p.x())), y = int(std::lround(p.y()));
  ASSERT_TRUE(map.valid(x, y));
  const size_t i = 3 * (size_t(y) * 640 + x);
  EXPECT_NEAR(map.uvm[i], surface.uvs[1].x(), 0.01);
  EXPECT_NEAR(map.uvm[i + 1], surface.uvs[1].y(), 0.01);
  EXPECT_FALSE(map.valid(0, 0));  // the corner misses the face
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "calib";
  fs::create_directories(dir);
  save_warp_map(map, dir / "warp.warp");
  const WarpMap back = load_warp_map(dir / "warp.warp");
  EXPECT_EQ(back.width, 640);
  EXPECT_EQ(back.uvm, map.uvm);
  // A calibration for another surface bakes nothing.
  Calibration other = c;
  other.surface_hash = "0000000000000000";
  EXPECT_THROW(bake_warp_map(other, surface), Error);
  // Garbage is not a warp map.
  std::ofstream(dir / "not_a_map.warp") << "garbage";
  EXPECT_THROW(load_warp_map(dir / "not_a_map.warp"), Error);
}

}  // namespace
}  // namespace likeness::calib
