// The animated avatar through the warp: the prototype avatar's face texture carries bright dots
// at known vertices' texture coordinates; it is drawn in face space and sampled through the warp
// map the simulated rig's true projector gives; each dot must appear where that projector puts
// the surface point it belongs to (exact refraction), within 1 px. For a deformed pose the
// truth is the rest surface's point under the vertex's new position along the view axis (what a
// viewer in front of the block sees the moved chin lie on). Negative controls: a map from a
// projector turned by 0.2 degrees, and the rest position standing in for the moved one, fail.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "calib/calibration_file.h"
#include "calib/sim_rig.h"
#include "calib/warp_map.h"
#include "kiosk/app/face_space_projection.h"
#include "kiosk/app/prototype_avatar.h"
#include "tests/calib/sim_fixture.h"
#include "tests/support/planted_basis.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {

// Away from the eye and mouth openings and the mesh's border (a dot cut by a hole or an edge
// would shift its centroid): nose tip and bridge, between the brows, forehead, both cheeks, the
// chin's front, below the lower lip. Where the surface turns fast (nose, cheeks) a round dot's
// centroid moves by up to 0.65 px through the map itself (the CPU reference shows the same).
const std::vector<uint32_t> kDots = {1, 6, 9, 151, 50, 280, 200, 18};
constexpr uint32_t kChin = 200;
constexpr uint32_t kTextureSize = 1024;

RgbaImage dot_texture(const calib::Surface& s) {
  RgbaImage t;
  t.width = t.height = kTextureSize;
  t.pixels.assign(size_t(kTextureSize) * kTextureSize * 4, 0);
  for (size_t i = 3; i < t.pixels.size(); i += 4) t.pixels[i] = 255;
  for (uint32_t v : kDots) {
    const double cu = s.uvs[v].x() * kTextureSize - 0.5, cv = s.uvs[v].y() * kTextureSize - 0.5;
    for (int y = int(cv) - 12; y <= int(cv) + 12; ++y)
      for (int x = int(cu) - 12; x <= int(cu) + 12; ++x) {
        if (x < 0 || y < 0 || x >= int(kTextureSize) || y >= int(kTextureSize)) continue;
        const double r2 = (x - cu) * (x - cu) + (y - cv) * (y - cv);
        const double g = 255.0 * std::exp(-r2 / (2 * 4.0 * 4.0));
        uint8_t* p = &t.pixels[(size_t(y) * kTextureSize + x) * 4];
        p[0] = p[1] = p[2] = uint8_t(std::max(double(p[0]), std::round(g)));
      }
  }
  return t;
}

// Intensity centroid of the red channel within `radius` of `around`.
calib::Vec2 centroid(const RgbaImage& img, const calib::Vec2& around, int radius) {
  double sw = 0, sx = 0, sy = 0;
  for (int y = int(around.y()) - radius; y <= int(around.y()) + radius; ++y)
    for (int x = int(around.x()) - radius; x <= int(around.x()) + radius; ++x) {
      if (x < 0 || y < 0 || x >= int(img.width) || y >= int(img.height)) continue;
      const double w = img.pixels[(size_t(y) * img.width + x) * 4];
      sw += w, sx += w * x, sy += w * y;
    }
  if (sw <= 0) return {std::numeric_limits<double>::quiet_NaN(), 0};
  return {sx / sw, sy / sw};
}

calib::WarpMap map_for(const calib::Surface& s, const calib::Device& projector, const calib::GlassFront& glass) {
  return calib::bake_warp_map(test::calibration_of(projector, glass, calib::GlassModel::Exact), s);
}

// The rest surface's point under model (x, y), front-most along +z, in the block frame.
bool rest_point_under(const calib::Surface& s, double x, double y, calib::Vec3& out) {
  double best = -std::numeric_limits<double>::infinity();
  const calib::Vec2 p(x * s.mesh_to_mm + s.face_offset.x(), y * s.mesh_to_mm + s.face_offset.y());
  for (const auto& t : s.triangles) {
    const calib::Vec3 &a = s.positions[t[0]], &b = s.positions[t[1]], &c = s.positions[t[2]];
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (std::abs(det) < 1e-12) continue;
    const double w1 = ((p.x() - a.x()) * (c.y() - a.y()) - (p.y() - a.y()) * (c.x() - a.x())) / det;
    const double w2 = ((b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x())) / det;
    if (w1 < 0 || w2 < 0 || w1 + w2 > 1) continue;
    const calib::Vec3 q = (1 - w1 - w2) * a + w1 * b + w2 * c;
    if (q.z() > best) { best = q.z(); out = q; }
  }
  return std::isfinite(best);
}

class FaceSpaceProjectionTest : public test::VulkanTest {
 protected:
  const calib::Surface& surface = test::prototype_surface();
  const calib::SimRig rig = calib::make_sim_rig(calib::SimSettings::preset("nominal"), surface);
  mesh::Mesh face = mesh::load_mesh(mesh::prototype_mesh_path());

  app::AvatarAssets avatar() const {
    return app::make_prototype_avatar(test::planted_jaw_and_widen_basis(face), dot_texture(surface), {});
  }
  RgbaImage project(const calib::WarpMap& map, float jaw) {
    app::FaceSpaceProjection projection(context(), avatar(), {uint32_t(map.width), uint32_t(map.height), map.uvm});
    const std::vector<float> alphas = {jaw, 0.0f};
    app::AvatarPose pose;
    pose.alphas = alphas;
    return projection.render_frame(pose);
  }
};

// The texture sampled through the map on the CPU (bilinear, as the sampler): the same dots
// without face space, to tell the map's own error from the pass's.
RgbaImage cpu_warp(const calib::WarpMap& map, const RgbaImage& t) {
  RgbaImage out;
  out.width = uint32_t(map.width);
  out.height = uint32_t(map.height);
  out.pixels.assign(size_t(map.width) * map.height * 4, 0);
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const size_t i = size_t(y) * map.width + x;
      if (!map.valid(x, y)) continue;
      const double fx = double(map.uvm[3 * i]) * t.width - 0.5, fy = double(map.uvm[3 * i + 1]) * t.height - 0.5;
      const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
      double c = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int xi = std::clamp(x0 + dx, 0, int(t.width) - 1), yi = std::clamp(y0 + dy, 0, int(t.height) - 1);
          c += (dx ? fx - x0 : 1 - fx + x0) * (dy ? fy - y0 : 1 - fy + y0) * t.pixels[(size_t(yi) * t.width + xi) * 4];
        }
      out.pixels[4 * i] = uint8_t(std::lround(c));
    }
  return out;
}

TEST_F(FaceSpaceProjectionTest, RestPoseDotsLandWhereTheTrueProjectorPutsThem) {
  const calib::WarpMap map = map_for(surface, rig.projector, rig.glass);
  const RgbaImage out = project(map, 0.0f);
  const RgbaImage reference = cpu_warp(map, dot_texture(surface));
  ASSERT_EQ(out.width, uint32_t(rig.projector.intrinsics.width));
  double worst = 0;
  for (uint32_t v : kDots) {
    calib::Vec2 truth;
    ASSERT_TRUE(calib::project_through_glass(rig.projector, rig.glass, surface.positions[v], truth));
    const calib::Vec2 seen = centroid(out, truth, 5);
    const calib::Vec2 cpu = centroid(reference, truth, 5);
    const double e = (seen - truth).norm();
    std::printf("vertex %3u: truth (%.2f, %.2f) seen (%.2f, %.2f) error %.3f px; texture through the map on the CPU "
                "(%.2f, %.2f)\n", v, truth.x(), truth.y(), seen.x(), seen.y(), e, cpu.x(), cpu.y());
    EXPECT_LT(e, 1.0) << "vertex " << v;
    // Face space at rest is the texture itself: the GPU frame matches the CPU sampling.
    EXPECT_LT((seen - cpu).norm(), 0.05) << "vertex " << v;
    worst = std::max(worst, e);
  }
  std::printf("rest pose: worst dot error %.3f px\n", worst);
}

TEST_F(FaceSpaceProjectionTest, AMapFromAProjectorTurnedByAFifthOfADegreeFails) {
  // Turned about its own centre (about 6.7 px across the image at f = 1925 px).
  calib::Device turned = rig.projector;
  const calib::Vec3 centre = turned.pose.centre();
  turned.pose.rotation = Eigen::AngleAxisd(0.2 * 3.14159265358979323846 / 180, calib::Vec3::UnitY()).toRotationMatrix() *
                         turned.pose.rotation;
  turned.pose.translation = -turned.pose.rotation * centre;
  const RgbaImage out = project(map_for(surface, turned, rig.glass), 0.0f);
  int misplaced = 0;
  for (uint32_t v : kDots) {
    calib::Vec2 truth;
    ASSERT_TRUE(calib::project_through_glass(rig.projector, rig.glass, surface.positions[v], truth));
    const calib::Vec2 seen = centroid(out, truth, 9);
    if (!(seen - truth).allFinite() || (seen - truth).norm() > 1.0) ++misplaced;
  }
  EXPECT_EQ(misplaced, int(kDots.size()));
}

TEST_F(FaceSpaceProjectionTest, AnOpenJawMovesTheChinDotOntoTheSurfaceBelowIt) {
  const float jaw = 0.4f;
  const RgbaImage out = project(map_for(surface, rig.projector, rig.glass), jaw);
  const auto basis = test::planted_jaw_and_widen_basis(face);
  const auto& p = face.positions[kChin];
  const double moved_y = p.y + jaw * basis.fields_xyz[size_t(kChin) * 3 + 1];
  const double moved_x = p.x + jaw * basis.fields_xyz[size_t(kChin) * 3];
  calib::Vec3 under;
  ASSERT_TRUE(rest_point_under(surface, moved_x, moved_y, under));
  calib::Vec2 truth, rest;
  ASSERT_TRUE(calib::project_through_glass(rig.projector, rig.glass, under, truth));
  ASSERT_TRUE(calib::project_through_glass(rig.projector, rig.glass, surface.positions[kChin], rest));
  const calib::Vec2 seen = centroid(out, truth, 5);
  std::printf("chin, jaw %.1f: rest (%.2f, %.2f), truth (%.2f, %.2f), seen (%.2f, %.2f): error %.3f px, moved %.2f px\n",
              jaw, rest.x(), rest.y(), truth.x(), truth.y(), seen.x(), seen.y(), (seen - truth).norm(),
              (truth - rest).norm());
  EXPECT_LT((seen - truth).norm(), 1.0);
  // The negative control: the chin's rest pixel is far from where the dot now is.
  EXPECT_GT((truth - rest).norm(), 3.0);
  EXPECT_GT((seen - rest).norm(), 3.0);
}

}  // namespace
}  // namespace likeness
