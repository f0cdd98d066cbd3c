#include "kiosk/app/photo_avatar.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "avatar/common/error.h"
#include "avatar/photo/mouth_interior.h"

namespace likeness::app {
namespace {

const float* field_at(const motion::Basis& b, uint32_t field, uint32_t vertex) {
  return &b.fields_xyz[(size_t(field) * b.vertex_count + vertex) * 3];
}

}  // namespace

engine::MouthGeometry mouth_geometry(const photo::MouthInterior& mouth, const motion::Basis& face_basis) {
  const mesh::Mesh& m = mouth.mesh;
  const motion::Basis& b = mouth.basis;
  if (b.vertex_count != m.vertex_count())
    throw Error("mouth interior: its basis has " + std::to_string(b.vertex_count) + " vertices, its mesh " +
                std::to_string(m.vertex_count()));
  if (b.field_count() > face_basis.field_count() || photo::kChinVertex >= face_basis.vertex_count)
    throw Error("mouth interior: its basis does not belong to this face's basis");
  // Teeth, gums and cavity are unlit: their shading is made with the geometry (tooth gaps, gum
  // line, darkening toward the back; photo::mouth_interior_colours).
  const std::vector<glm::vec3> colours = photo::mouth_interior_colours(mouth);
  engine::MouthGeometry g;
  g.vertices.resize(m.vertex_count());
  for (uint32_t v = 0; v < m.vertex_count(); ++v) {
    // The share w minimises sum over fields |field_v - w chin|^2; the package's rigid jaw makes
    // the residual zero, anything else cannot be drawn by anchoring and is refused.
    double along = 0.0, chin_sq = 0.0, own_sq = 0.0;
    for (uint32_t f = 0; f < b.field_count(); ++f) {
      const float* own = field_at(b, f, v);
      const float* chin = field_at(face_basis, f, photo::kChinVertex);
      for (int k = 0; k < 3; ++k) {
        along += double(own[k]) * chin[k];
        chin_sq += double(chin[k]) * chin[k];
        own_sq += double(own[k]) * own[k];
      }
    }
    const double w = chin_sq > 0.0 ? along / chin_sq : 0.0;
    const double residual = own_sq - w * along;
    if (residual > 1e-6 * std::max(1.0, own_sq))
      throw Error("mouth interior: vertex " + std::to_string(v) + " does not move as a share of the jaw");
    engine::MouthVertex& out = g.vertices[v];
    out.position = m.positions[v];
    out.anchor = photo::kChinVertex;
    out.weight = float(w);
    out.color = glm::vec4(colours[v], 1.0f);
  }
  for (const auto& t : m.triangles) g.indices.insert(g.indices.end(), t.begin(), t.end());
  return g;
}

AvatarAssets assets_from_avatar(const photo::Avatar& avatar) {
  AvatarAssets a;
  a.mesh = avatar.mesh;
  a.basis = avatar.basis;
  a.face_texture = avatar.texture;
  a.background = avatar.texture;  // the photograph, also under the face (the mesh covers it all)
  const photo::PhotoFrame& frame = avatar.frame;
  const Eigen::RowVector2d lo = frame.to_avatar({0.0, double(frame.height)});
  const Eigen::RowVector2d hi = frame.to_avatar({double(frame.width), 0.0});
  a.background_lo = {float(lo.x()), float(lo.y())};
  a.background_hi = {float(hi.x()), float(hi.y())};
  if (avatar.eyes)
    for (const photo::Eyeball& e : *avatar.eyes)
      a.eyes.push_back({{float(e.centre.x()), float(e.centre.y()), float(e.centre.z())}, float(e.radius), e.texture});
  if (avatar.mouth) a.mouth = mouth_geometry(*avatar.mouth, avatar.basis);
  return a;
}

}  // namespace likeness::app
