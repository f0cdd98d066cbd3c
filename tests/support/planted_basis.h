#pragma once
// A hand-made two-mode basis on the prototype face (until the trained motion model lands):
// mode 0 drops everything below the mouth (a jaw opening), mode 1 widens the mouth region.
#include <cmath>

#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"

namespace likeness::test {

inline motion::Basis planted_jaw_and_widen_basis(const mesh::Mesh& face) {
  // Inner-lip midpoints 13 (upper) and 14 (lower) in MediaPipe order.
  const float mouth_y = 0.5f * (face.positions.at(13).y + face.positions.at(14).y);
  motion::Basis basis;
  basis.vertex_count = static_cast<uint32_t>(face.vertex_count());
  basis.mode_count = 2;
  basis.names = {"planted_jaw", "planted_widen"};
  basis.fields_xyz.assign(size_t(2) * basis.vertex_count * 3, 0.0f);
  for (uint32_t v = 0; v < basis.vertex_count; ++v) {
    const auto& p = face.positions[v];
    float* jaw = &basis.fields_xyz[size_t(v) * 3];
    float* widen = &basis.fields_xyz[(size_t(basis.vertex_count) + v) * 3];
    jaw[1] = -0.3f * std::max(0.0f, mouth_y - p.y);
    widen[0] = 0.2f * p.x * std::exp(-(p.y - mouth_y) * (p.y - mouth_y) / 8.0f);
  }
  return basis;
}

}  // namespace likeness::test
