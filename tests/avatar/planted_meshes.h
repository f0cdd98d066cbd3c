#pragma once
// Small meshes with known answers, built in code so a test states its truth next to its input.
#include <set>
#include <utility>

#include "avatar/mesh/mesh.h"

namespace likeness::mesh::testing {

// A flat grid of `side` x `side` vertices in the z = 0 plane (vertex x + side * y at (x, y)),
// two counter-clockwise triangles per quad, leaving out the quads listed in `holes` (by their
// lower-left corner). Holes that share no vertex with each other or the rim are simple loops.
inline Mesh planted_grid(uint32_t side, const std::set<std::pair<uint32_t, uint32_t>>& holes = {}) {
  Mesh mesh;
  mesh.units = "mm";
  for (uint32_t y = 0; y < side; ++y) {
    for (uint32_t x = 0; x < side; ++x) {
      mesh.positions.emplace_back(static_cast<float>(x), static_cast<float>(y), 0.0f);
      mesh.uvs.emplace_back(static_cast<float>(x) / static_cast<float>(side - 1),
                            1.0f - static_cast<float>(y) / static_cast<float>(side - 1));
    }
  }
  for (uint32_t y = 0; y + 1 < side; ++y) {
    for (uint32_t x = 0; x + 1 < side; ++x) {
      if (holes.count({x, y}) != 0) continue;
      const uint32_t v00 = x + side * y;
      const uint32_t v10 = v00 + 1;
      const uint32_t v01 = v00 + side;
      const uint32_t v11 = v01 + 1;
      mesh.triangles.push_back({v00, v10, v11});
      mesh.triangles.push_back({v00, v11, v01});
    }
  }
  return mesh;
}

}  // namespace likeness::mesh::testing
