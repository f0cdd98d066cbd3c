// The committed MediaPipe prototype: its geometry and topology, the named contours checked
// against both, and opening the mouth and eyes.
#include <algorithm>
#include <cmath>
#include <set>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "avatar/mesh/mesh.h"
#include "avatar/mesh/mesh_ops.h"
#include "tests/avatar/planted_meshes.h"

namespace likeness::mesh {
namespace {

using VertexSet = std::set<uint32_t>;

VertexSet as_set(const std::vector<uint32_t>& v) { return VertexSet(v.begin(), v.end()); }

class PrototypeFace : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { closed_ = new Mesh(load_mesh(prototype_mesh_path())); }
  static void TearDownTestSuite() {
    delete closed_;
    closed_ = nullptr;
  }

  static glm::vec3 centroid(const std::vector<uint32_t>& vertices) {
    glm::vec3 sum(0.0f);
    for (uint32_t v : vertices) sum += closed_->positions[v];
    return sum / static_cast<float>(vertices.size());
  }

  static bool has_edge(uint32_t a, uint32_t b) {
    return std::any_of(closed_->triangles.begin(), closed_->triangles.end(), [&](const auto& t) {
      const bool has_a = t[0] == a || t[1] == a || t[2] == a;
      const bool has_b = t[0] == b || t[1] == b || t[2] == b;
      return has_a && has_b;
    });
  }

  // Every consecutive pair of `path` is a mesh edge (and last-first too when `closed`).
  static void expect_mesh_path(const std::vector<uint32_t>& path, bool closed, const char* name) {
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      EXPECT_TRUE(has_edge(path[i], path[i + 1])) << name << ": " << path[i] << "-" << path[i + 1];
    }
    if (closed) {
      EXPECT_TRUE(has_edge(path.back(), path.front())) << name << ": closing edge";
    }
    EXPECT_EQ(as_set(path).size(), path.size()) << name << " repeats a vertex";
  }

  // `a` and `b` are the same cycle, up to where it starts and which way it runs.
  static bool same_cycle(const std::vector<uint32_t>& a, std::vector<uint32_t> b) {
    if (a.size() != b.size() || a.empty()) return false;
    for (int pass = 0; pass < 2; ++pass) {
      const auto at = std::find(b.begin(), b.end(), a[0]);
      if (at == b.end()) return false;
      std::rotate(b.begin(), at, b.end());
      if (a == b) return true;
      std::reverse(b.begin() + 1, b.end());
      if (a == b) return true;
    }
    return false;
  }

  static Mesh* closed_;
};

Mesh* PrototypeFace::closed_ = nullptr;

TEST_F(PrototypeFace, CountsUnitsAndExtent) {
  const Mesh& m = *closed_;
  EXPECT_EQ(m.vertex_count(), 468u);
  EXPECT_EQ(m.triangles.size(), 898u);
  EXPECT_EQ(m.units, "cm");
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : m.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  // docs/data.md: x in about [-7.7, 7.7], y in [-9.4, 8.3], z in [-2.4, 7.6].
  EXPECT_NEAR(lo.x, -7.74f, 0.01f);
  EXPECT_NEAR(hi.x, 7.74f, 0.01f);
  EXPECT_NEAR(lo.y, -9.40f, 0.01f);
  EXPECT_NEAR(hi.y, 8.26f, 0.01f);
  EXPECT_NEAR(lo.z, -2.44f, 0.01f);
  EXPECT_NEAR(hi.z, 7.59f, 0.01f);
  for (const glm::vec2& uv : m.uvs) {
    EXPECT_TRUE(uv.x >= 0.0f && uv.x <= 1.0f && uv.y >= 0.0f && uv.y <= 1.0f);
  }
}

TEST_F(PrototypeFace, TrianglesAreCounterClockwiseSeenFromTheFront) {
  // Consistent orientation: no directed edge is used twice.
  std::set<std::pair<uint32_t, uint32_t>> directed;
  for (const auto& t : closed_->triangles) {
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_TRUE(directed.insert({t[k], t[(k + 1) % 3]}).second) << t[k] << "->" << t[(k + 1) % 3];
    }
  }
  // Facing the viewer at +z: nearly all triangles' normals point out of the head (away from a
  // point behind the face), and the projected area seen from +z is positive.
  const glm::vec3 behind(0.0f, 0.0f, -5.0f);
  size_t outward = 0;
  double projected_area = 0.0;
  for (const auto& t : closed_->triangles) {
    const glm::vec3 a = closed_->positions[t[0]], b = closed_->positions[t[1]], c = closed_->positions[t[2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::dot(n, (a + b + c) / 3.0f - behind) > 0.0f) ++outward;
    projected_area += n.z;
  }
  EXPECT_GT(projected_area, 0.0);
  EXPECT_GE(outward, 880u);  // 886 of 898; the rest are folds at the nostrils and ear edges
}

TEST_F(PrototypeFace, IsADiscBoundedByTheSilhouette) {
  const auto loops = boundary_loops(*closed_);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 36u);
  EXPECT_TRUE(same_cycle(loops[0], prototype_contours().silhouette));
  // Euler characteristic of a disc: V - E + F = 1.
  std::set<std::pair<uint32_t, uint32_t>> edges;
  for (const auto& t : closed_->triangles) {
    for (size_t k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  }
  EXPECT_EQ(468 - static_cast<long>(edges.size()) + 898, 1);
}

TEST_F(PrototypeFace, ContoursFollowMeshEdges) {
  const PrototypeContours& c = prototype_contours();
  EXPECT_EQ(c.inner_lips.size(), 20u);
  EXPECT_EQ(c.outer_lips.size(), 20u);
  EXPECT_EQ(c.left_eye_lids.size(), 16u);
  EXPECT_EQ(c.right_eye_lids.size(), 16u);
  EXPECT_EQ(c.jaw.size(), 21u);
  EXPECT_EQ(c.silhouette.size(), 36u);
  expect_mesh_path(c.inner_lips, true, "inner_lips");
  expect_mesh_path(c.outer_lips, true, "outer_lips");
  expect_mesh_path(c.left_eye_lids, true, "left_eye_lids");
  expect_mesh_path(c.right_eye_lids, true, "right_eye_lids");
  expect_mesh_path(c.jaw, false, "jaw");
  expect_mesh_path(c.silhouette, true, "silhouette");
}

TEST_F(PrototypeFace, SubjectsLeftIsPlusXAndImageRight) {
  const PrototypeContours& c = prototype_contours();
  EXPECT_GT(centroid(c.left_eye_lids).x, 2.0f);
  EXPECT_LT(centroid(c.right_eye_lids).x, -2.0f);
  for (uint32_t v : c.left_eye_lids) EXPECT_GT(closed_->uvs[v].x, 0.5f) << v;
  for (uint32_t v : c.right_eye_lids) EXPECT_LT(closed_->uvs[v].x, 0.5f) << v;
  // Both eyes lie above the mouth, which lies above the chin (152, the lowest vertex).
  EXPECT_GT(centroid(c.left_eye_lids).y, centroid(c.outer_lips).y + 3.0f);
  const auto lowest = std::min_element(closed_->positions.begin(), closed_->positions.end(),
                                       [](const glm::vec3& a, const glm::vec3& b) { return a.y < b.y; });
  EXPECT_EQ(lowest - closed_->positions.begin(), 152);
}

TEST_F(PrototypeFace, EyeContoursMirrorEachOther) {
  // The mesh is left-right symmetric; the two lid lists are written in mirrored order.
  const PrototypeContours& c = prototype_contours();
  for (size_t i = 0; i < c.left_eye_lids.size(); ++i) {
    const glm::vec3 l = closed_->positions[c.left_eye_lids[i]];
    const glm::vec3 r = closed_->positions[c.right_eye_lids[i]];
    EXPECT_NEAR(l.x, -r.x, 1e-4f) << i;
    EXPECT_NEAR(l.y, r.y, 1e-4f) << i;
    EXPECT_NEAR(l.z, r.z, 1e-4f) << i;
  }
  for (size_t i = 0; i < c.jaw.size(); ++i) {
    const glm::vec3 a = closed_->positions[c.jaw[i]];
    const glm::vec3 b = closed_->positions[c.jaw[c.jaw.size() - 1 - i]];
    EXPECT_NEAR(a.x, -b.x, 1e-4f) << i;
    EXPECT_NEAR(a.y, b.y, 1e-4f) << i;
  }
  EXPECT_EQ(c.jaw[c.jaw.size() / 2], 152u);  // the chin in the middle
  EXPECT_LT(closed_->positions[c.jaw.front()].x, 0.0f);  // starts at the subject's right ear
}

TEST_F(PrototypeFace, UpperHalvesAreAboveLowerHalves) {
  // Each loop is its upper half (corner to corner) followed by the lower half.
  const PrototypeContours& c = prototype_contours();
  const auto check = [&](const std::vector<uint32_t>& loop, size_t half, const char* name) {
    const std::vector<uint32_t> upper(loop.begin() + 1, loop.begin() + static_cast<long>(half) - 1);
    const std::vector<uint32_t> lower(loop.begin() + static_cast<long>(half), loop.end());
    EXPECT_GT(centroid(upper).y, centroid(lower).y) << name;
  };
  check(c.inner_lips, 11, "inner_lips");
  check(c.outer_lips, 11, "outer_lips");
  check(c.left_eye_lids, 9, "left_eye_lids");
  check(c.right_eye_lids, 9, "right_eye_lids");
}

TEST_F(PrototypeFace, JawIsTheLowerPartOfTheSilhouette) {
  const PrototypeContours& c = prototype_contours();
  const auto& s = c.silhouette;
  const auto start = std::find(s.begin(), s.end(), c.jaw.front());
  ASSERT_NE(start, s.end());
  // Walking the silhouette backwards from the jaw's start retraces the jaw.
  const size_t i0 = static_cast<size_t>(start - s.begin());
  for (size_t k = 0; k < c.jaw.size(); ++k) {
    EXPECT_EQ(c.jaw[k], s[(i0 + s.size() - k) % s.size()]) << k;
  }
}

TEST_F(PrototypeFace, EachBridgeIsAPolygonTriangulation) {
  const PrototypeContours& c = prototype_contours();
  Mesh m = *closed_;
  EXPECT_EQ(cut_bridge(m, c.inner_lips), 18u);
  EXPECT_EQ(cut_bridge(m, c.left_eye_lids), 14u);
  EXPECT_EQ(cut_bridge(m, c.right_eye_lids), 14u);
}

TEST_F(PrototypeFace, ContoursWithoutABridgeCutNothing) {
  // Negative controls: the outer lip line and the jaw enclose no triangle of their own, and a
  // bridge that was cut is gone.
  const PrototypeContours& c = prototype_contours();
  Mesh m = *closed_;
  EXPECT_EQ(cut_bridge(m, c.outer_lips), 0u);
  EXPECT_EQ(cut_bridge(m, c.jaw), 0u);
  ASSERT_EQ(cut_bridge(m, c.inner_lips), 18u);
  EXPECT_EQ(cut_bridge(m, c.inner_lips), 0u);
  EXPECT_EQ(m.triangles.size(), 880u);
}

TEST_F(PrototypeFace, OpeningLeavesTheSilhouetteMouthAndEyes) {
  const Mesh open = open_prototype(*closed_);
  const PrototypeContours& c = prototype_contours();
  EXPECT_EQ(open.triangles.size(), 898u - 18u - 28u);
  EXPECT_EQ(open.positions.size(), 468u);
  const auto loops = boundary_loops(open);
  ASSERT_EQ(loops.size(), 4u);
  EXPECT_EQ(loops[0].size(), 36u);
  EXPECT_EQ(loops[1].size(), 20u);
  EXPECT_EQ(loops[2].size(), 16u);
  EXPECT_EQ(loops[3].size(), 16u);
  EXPECT_TRUE(same_cycle(loops[0], c.silhouette));
  EXPECT_TRUE(same_cycle(loops[1], c.inner_lips));
  EXPECT_EQ(as_set(loops[1]), as_set(open.vertex_sets.at("inner_lips")));
  // The two eye holes, in whichever order the sort left them.
  const VertexSet left = as_set(open.vertex_sets.at("left_eye"));
  const VertexSet right = as_set(open.vertex_sets.at("right_eye"));
  EXPECT_TRUE((as_set(loops[2]) == left && as_set(loops[3]) == right) ||
              (as_set(loops[2]) == right && as_set(loops[3]) == left));
  EXPECT_TRUE(same_cycle(as_set(loops[2]) == left ? loops[2] : loops[3], c.left_eye_lids));
  EXPECT_TRUE(same_cycle(as_set(loops[2]) == right ? loops[2] : loops[3], c.right_eye_lids));
  EXPECT_NO_THROW(validate_mesh(open, "opened"));
}

TEST_F(PrototypeFace, OpenedMeshCarriesTheNamedSets) {
  const Mesh open = open_prototype(*closed_);
  const auto& sets = open.vertex_sets;
  for (const char* name : {"inner_lips", "outer_lips", "lips", "left_eye", "right_eye", "jaw", "silhouette"}) {
    EXPECT_EQ(sets.count(name), 1u) << name;
  }
  EXPECT_EQ(sets.size(), 7u);
  EXPECT_EQ(sets.at("silhouette").size(), 36u);
  EXPECT_EQ(sets.at("jaw").size(), 21u);

  // "lips" is the lip surface: both lip contours and what lies between, nothing beyond.
  const VertexSet lips = as_set(sets.at("lips"));
  EXPECT_TRUE(std::is_sorted(sets.at("lips").begin(), sets.at("lips").end()));
  for (uint32_t v : sets.at("inner_lips")) EXPECT_EQ(lips.count(v), 1u) << v;
  for (uint32_t v : sets.at("outer_lips")) EXPECT_EQ(lips.count(v), 1u) << v;
  EXPECT_EQ(lips.size(), 80u);
  float min_x = INFINITY, max_x = -INFINITY;
  for (uint32_t v : sets.at("outer_lips")) {
    min_x = std::min(min_x, open.positions[v].x);
    max_x = std::max(max_x, open.positions[v].x);
  }
  for (uint32_t v : lips) {
    EXPECT_GE(open.positions[v].x, min_x - 1e-4f) << v;
    EXPECT_LE(open.positions[v].x, max_x + 1e-4f) << v;
  }
}

TEST_F(PrototypeFace, OpenedMeshRoundTripsThroughTheFormat) {
  const Mesh open = open_prototype(*closed_);
  const Mesh back = parse_mesh(format_mesh(open), "opened");
  EXPECT_EQ(back.triangles, open.triangles);
  EXPECT_EQ(back.vertex_sets, open.vertex_sets);
}

TEST(OpenPrototype, RejectsAMeshThatIsNotThePrototype) {
  EXPECT_THROW(open_prototype(testing::planted_grid(5)), Error);
  // Right vertex count, wrong topology: the bridges are not there to cut.
  Mesh impostor = testing::planted_grid(22);  // 484 vertices
  impostor.positions.resize(468);
  impostor.uvs.resize(468);
  impostor.triangles.clear();
  EXPECT_THROW(open_prototype(impostor), Error);
}

}  // namespace
}  // namespace likeness::mesh
