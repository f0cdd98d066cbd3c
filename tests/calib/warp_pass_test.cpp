// The engine's warp pass against a CPU reference of the same sampling, on a planted map and on
// a map baked from the simulated rig; a shifted map is shown to fail the same comparison.
#include <cmath>

#include <gtest/gtest.h>

#include "avatar/common/image_io.h"
#include "calib/calibration_file.h"
#include "calib/sim_rig.h"
#include "calib/warp_map.h"
#include "engine/warp_pass.h"
#include "tests/calib/sim_fixture.h"
#include "tests/support/golden.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {

// Bilinear, clamp-to-edge, texel centres at (i + 0.5) / size: what a linear sampler does.
std::array<double, 3> sample(const RgbaImage& t, double u, double v) {
  const double x = u * t.width - 0.5, y = v * t.height - 0.5;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  std::array<double, 3> out{0, 0, 0};
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const int xi = std::clamp(x0 + dx, 0, int(t.width) - 1), yi = std::clamp(y0 + dy, 0, int(t.height) - 1);
      const double w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
      for (int c = 0; c < 3; ++c) out[size_t(c)] += w * t.pixels[(size_t(yi) * t.width + xi) * 4 + c];
    }
  return out;
}

RgbaImage cpu_warp(const calib::WarpMap& map, const RgbaImage& tex) {
  RgbaImage out;
  out.width = uint32_t(map.width);
  out.height = uint32_t(map.height);
  out.pixels.assign(size_t(map.width) * map.height * 4, 0);
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const size_t i = size_t(y) * map.width + x;
      out.pixels[4 * i + 3] = 255;
      if (!map.valid(x, y)) continue;
      const auto c = sample(tex, map.uvm[3 * i], map.uvm[3 * i + 1]);
      for (int k = 0; k < 3; ++k) out.pixels[4 * i + k] = uint8_t(std::lround(c[size_t(k)]));
    }
  return out;
}

RgbaImage gpu_warp(engine::Context& context, const calib::WarpMap& map, const RgbaImage& tex) {
  const engine::Pixels p = engine::render_warp_offscreen(
      context, {uint32_t(map.width), uint32_t(map.height), map.uvm}, {tex.width, tex.height, tex.pixels});
  return {p.width, p.height, p.rgba};
}

class WarpPassTest : public test::VulkanTest {};

TEST_F(WarpPassTest, PlantedMapMatchesTheCpuReference) {
  calib::WarpMap map;
  map.width = 96;
  map.height = 64;
  map.uvm.assign(size_t(96) * 64 * 3, 0.0f);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 96; ++x) {
      const size_t i = size_t(y) * 96 + x;
      const double dx = x - 48, dy = y - 32;
      if (dx * dx + dy * dy > 28 * 28) continue;  // off the surface: black
      // A rotated, scaled lookup, so rows of the map are not rows of the texture.
      map.uvm[3 * i] = float(0.5 + 0.012 * dx - 0.004 * dy);
      map.uvm[3 * i + 1] = float(0.5 + 0.004 * dx + 0.012 * dy);
      map.uvm[3 * i + 2] = 1.0f;
    }
  const RgbaImage tex = make_uv_checker(128, 8);
  const RgbaImage gpu = gpu_warp(context(), map, tex);
  const RgbaImage cpu = cpu_warp(map, tex);
  test::Tolerance tol;
  tol.max_channel_difference = 3;
  tol.max_fraction_over = 0.0;
  const auto r = test::compare_images(cpu, gpu, tol);
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_EQ(gpu.pixels[0], 0);  // a corner is off the surface
  // Negative control: the same map shifted by a fraction of a checker cell is caught.
  calib::WarpMap shifted = map;
  for (size_t i = 0; i < shifted.uvm.size(); i += 3) shifted.uvm[i] += 0.03f;
  EXPECT_FALSE(test::compare_images(cpu, gpu_warp(context(), shifted, tex), tol).passed);
}

TEST_F(WarpPassTest, SimulatedRigVerifyImageIsGolden) {
  // The texture-space checker through the map baked from the simulated rig's true projector:
  // what `likeness calib verify` projects.
  const auto& surface = test::prototype_surface();
  const calib::SimRig rig = calib::make_sim_rig(calib::SimSettings::preset("nominal"), surface);
  const calib::WarpMap map =
      calib::bake_warp_map(test::calibration_of(rig.projector, rig.glass, calib::GlassModel::Apparent), surface);
  const RgbaImage tex = make_uv_checker(512, 16);
  const RgbaImage gpu = gpu_warp(context(), map, tex);
  test::Tolerance tol;
  tol.max_channel_difference = 3;
  tol.max_fraction_over = 0.0;
  const auto r = test::compare_images(cpu_warp(map, tex), gpu, tol);
  EXPECT_TRUE(r.passed) << r.message;
  const auto g = test::compare_to_golden(gpu, "calib_verify_checker", {});
  EXPECT_TRUE(g.passed) << g.message;
}

TEST_F(WarpPassTest, AMapWhoseSizeDoesNotMatchItsDataIsRefused) {
  const std::vector<float> uvm(10, 0.0f);
  const std::vector<uint8_t> px(4, 255);
  EXPECT_THROW(engine::render_warp_offscreen(context(), {4, 4, uvm}, {1, 1, px}), std::invalid_argument);
}

}  // namespace
}  // namespace likeness
