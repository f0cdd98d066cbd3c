// The procedural teeth of the mouth interior (avatar/photo/mouth_interior.h) on a planted face:
// the prototype drawn into a 640 x 640 photo, so the fitted lips are the prototype's own.
// Geometry: ten separate teeth per arch with gaps, gums in front of the roots with a scalloped
// margin, the lower parts riding on the jaw. Colour: gums red, teeth light, the back darker.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/build_avatar.h"
#include "avatar/photo/face_fit.h"
#include "avatar/photo/mouth_interior.h"

namespace likeness::photo {
namespace {
namespace fs = std::filesystem;

Avatar planted_avatar() {
  const mesh::Mesh prototype = mesh::load_mesh(mesh::prototype_mesh_path());
  const PhotoFrame frame{640, 640, 0.04};
  FeaturePoints points;
  points.image_width = points.image_height = 640;
  points.source = "manual";
  const Eigen::MatrixX2d xy = prototype_feature_xy(prototype);
  for (int i = 0; i < kFeatureCount; ++i) points.xy.row(i) = frame.to_photo(Eigen::RowVector2d(xy.row(i)));
  const motion::Basis basis =
      motion::load_basis(fs::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1/motion_basis.txt");
  BuildSettings settings;
  settings.eyes = false;
  BuildReport report;
  return build_avatar(Photo{cv::Mat(640, 640, CV_8UC3, cv::Scalar(120, 140, 170)), {}}, points, prototype, basis,
                      settings, report);
}

const MouthInterior& mouth() {
  static const Avatar a = planted_avatar();
  return *a.mouth;
}

// The teeth of a set as groups of vertices joined by triangles (each tooth is its own grid).
std::vector<std::vector<uint32_t>> teeth_of(const mesh::Mesh& m, const std::string& set) {
  const auto& vs = m.vertex_sets.at(set);
  const std::set<uint32_t> in(vs.begin(), vs.end());
  std::vector<uint32_t> parent(m.vertex_count());
  for (uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
  const auto find = [&](uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& t : m.triangles)
    if (in.count(t[0]))
      for (int k = 1; k < 3; ++k) parent[find(t[k])] = find(t[0]);
  std::map<uint32_t, std::vector<uint32_t>> groups;
  for (uint32_t v : vs) groups[find(v)].push_back(v);
  std::vector<std::vector<uint32_t>> out;
  for (auto& [root, members] : groups) out.push_back(members);
  std::sort(out.begin(), out.end(), [&](const auto& a, const auto& b) { return m.positions[a[0]].x < m.positions[b[0]].x; });
  return out;
}

TEST(MouthTeeth, TenSeparateTeethPerArchWithGaps) {
  const mesh::Mesh& m = mouth().mesh;
  for (const char* set : {"upper_teeth", "lower_teeth"}) {
    const auto teeth = teeth_of(m, set);
    ASSERT_EQ(teeth.size(), 10u) << set;
    for (size_t i = 0; i + 1 < teeth.size(); ++i) {
      float right = -1e30f, left = 1e30f, width = 0.0f;
      float lo = 1e30f, hi = -1e30f;
      for (uint32_t v : teeth[i]) right = std::max(right, m.positions[v].x), lo = std::min(lo, m.positions[v].x);
      for (uint32_t v : teeth[i + 1]) left = std::min(left, m.positions[v].x), hi = std::max(hi, m.positions[v].x);
      width = right - lo;
      // A gap of about 2 x 3% of a tooth's width: visible, not a missing tooth.
      EXPECT_GT(left - right, 0.02f * width) << set << " teeth " << i << " and " << i + 1 << " touch";
      EXPECT_LT(left - right, 0.15f * width) << set << " teeth " << i << " and " << i + 1;
    }
    // The central incisors (the middle two) are the widest of the upper arch.
    if (std::string(set) == "upper_teeth") {
      const auto width = [&](const std::vector<uint32_t>& t) {
        float lo = 1e30f, hi = -1e30f;
        for (uint32_t v : t) lo = std::min(lo, m.positions[v].x), hi = std::max(hi, m.positions[v].x);
        return hi - lo;
      };
      for (size_t i : {0u, 1u, 2u, 3u, 6u, 7u, 8u, 9u}) EXPECT_LT(width(teeth[i]), width(teeth[4])) << i;
    }
  }
}

TEST(MouthTeeth, GumsInFrontWithScallopedMargin) {
  const mesh::Mesh& m = mouth().mesh;
  for (const char* arch : {"upper", "lower"}) {
    const auto& gums = m.vertex_sets.at(std::string(arch) + "_gums");
    const auto& teeth = m.vertex_sets.at(std::string(arch) + "_teeth");
    ASSERT_FALSE(gums.empty());
    // Margin vertices (uv.y 1) alternate between papillae and tooth middles: two heights.
    std::vector<float> margin;
    for (uint32_t v : gums)
      if (m.uvs[v].y > 0.5f) margin.push_back(m.positions[v].y);
    ASSERT_EQ(margin.size(), 21u) << arch;
    for (size_t i = 1; i + 1 < margin.size(); i += 2) {
      const float papilla_side = std::string(arch) == "upper" ? -1.0f : 1.0f;  // toward the biting edge
      EXPECT_GT(papilla_side * (margin[i - 1] - margin[i]), 0.0f) << arch << " margin " << i;
    }
    // In front of the teeth they cover, so the depth test draws the gum over the roots.
    float teeth_front = -1e30f;
    for (uint32_t v : teeth) teeth_front = std::max(teeth_front, m.positions[v].z);
    float gum_front = -1e30f;
    for (uint32_t v : gums) gum_front = std::max(gum_front, m.positions[v].z);
    EXPECT_GT(gum_front, teeth_front) << arch;
  }
}

TEST(MouthTeeth, LowerPartsRideOnTheJawUpperPartsStay) {
  const MouthInterior& mi = mouth();
  const auto& b = mi.basis;
  for (const char* set : {"lower_teeth", "lower_gums", "upper_teeth", "upper_gums"})
    for (uint32_t v : mi.mesh.vertex_sets.at(set)) {
      const float dy = b.fields_xyz[size_t(v) * 3 + 1];  // mode 1 (the jaw), y
      if (set[0] == 'l') EXPECT_NE(dy, 0.0f) << set << " " << v;
      else EXPECT_EQ(dy, 0.0f) << set << " " << v;
    }
}

float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

TEST(MouthTeeth, ColoursGumRedTeethLightBackDarker) {
  const MouthInterior& mi = mouth();
  const mesh::Mesh& m = mi.mesh;
  const std::vector<glm::vec3> colours = mouth_interior_colours(mi);
  ASSERT_EQ(colours.size(), m.vertex_count());
  for (uint32_t v : m.vertex_sets.at("upper_gums")) EXPECT_GT(colours[v].r, 1.8f * colours[v].g) << v;
  for (uint32_t v : m.vertex_sets.at("cavity")) EXPECT_LT(luminance(colours[v]), 0.05f);
  const auto teeth = teeth_of(m, "upper_teeth");
  // The mid-crown middle of a tooth (uv 1/3..2/3 across, 0.5 down).
  const auto mid_crown = [&](const std::vector<uint32_t>& tooth) {
    float sum = 0.0f;
    int n = 0;
    for (uint32_t v : tooth)
      if (std::abs(m.uvs[v].y - 0.5f) < 0.01f && m.uvs[v].x > 0.2f && m.uvs[v].x < 0.8f) sum += luminance(colours[v]), ++n;
    return n ? sum / float(n) : -1.0f;
  };
  const float central = mid_crown(teeth[4]), premolar = mid_crown(teeth[0]);
  EXPECT_GT(central, 0.6f);
  EXPECT_LT(premolar, 0.6f * central) << "the back of the arch is not darker";
  // The neck at the gum margin is darker and yellower than the mid-crown.
  for (uint32_t v : teeth[4])
    if (m.uvs[v].y == 0.0f && m.uvs[v].x > 0.2f && m.uvs[v].x < 0.8f) {
      EXPECT_LT(luminance(colours[v]), central);
      EXPECT_LT(colours[v].b / colours[v].r, 0.8f);
    }
}

}  // namespace
}  // namespace likeness::photo
