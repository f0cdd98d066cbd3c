#include "avatar/photo/mouth_interior.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "avatar/common/error.h"

namespace likeness::photo {
namespace {

struct Grid {
  uint32_t first = 0, columns = 0, rows = 0;
};

// A (columns + 1) x (rows + 1) grid of vertices from `at(s, t)`, s, t in [0, 1], t down.
template <typename At>
Grid add_grid(mesh::Mesh& m, uint32_t columns, uint32_t rows, At at) {
  Grid g{uint32_t(m.vertex_count()), columns, rows};
  for (uint32_t r = 0; r <= rows; ++r)
    for (uint32_t c = 0; c <= columns; ++c) {
      m.positions.push_back(at(double(c) / columns, double(r) / rows));
      m.uvs.emplace_back(0.0f, 0.0f);
    }
  for (uint32_t r = 0; r < rows; ++r)
    for (uint32_t c = 0; c < columns; ++c) {
      const uint32_t a = g.first + r * (columns + 1) + c, b = a + 1, d = a + columns + 1, e = d + 1;
      // Row r + 1 lies below row r (y decreases), column c + 1 to the right: a, d, e and a, e, b
      // run counter-clockwise seen from +z.
      m.triangles.push_back({a, d, e});
      m.triangles.push_back({a, e, b});
    }
  return g;
}

std::vector<uint32_t> range(uint32_t first, uint32_t end) {
  std::vector<uint32_t> out;
  for (uint32_t v = first; v < end; ++v) out.push_back(v);
  return out;
}

// The face surface's depth at (x, y): the front-most face triangle over that point, or nothing
// where no triangle covers it (the open mouth itself).
std::optional<double> face_depth_at(const mesh::Mesh& face, double x, double y) {
  std::optional<double> depth;
  for (const auto& t : face.triangles) {
    const glm::vec3 &a = face.positions[t[0]], &b = face.positions[t[1]], &c = face.positions[t[2]];
    const double d = (double(b.y) - c.y) * (double(a.x) - c.x) + (double(c.x) - b.x) * (double(a.y) - c.y);
    if (std::abs(d) < 1e-12) continue;
    const double l1 = ((double(b.y) - c.y) * (x - c.x) + (double(c.x) - b.x) * (y - c.y)) / d;
    const double l2 = ((double(c.y) - a.y) * (x - c.x) + (double(a.x) - c.x) * (y - c.y)) / d;
    const double l3 = 1.0 - l1 - l2;
    if (l1 < 0 || l2 < 0 || l3 < 0) continue;
    const double z = l1 * a.z + l2 * b.z + l3 * c.z;
    if (!depth || z > *depth) depth = z;
  }
  return depth;
}

// Keeps every vertex at least `margin` behind the face surface in front of it: the cavity is
// wider and deeper than the lip opening, and where the cheeks and chin curve back faster than
// it does it would otherwise show through the skin as dark patches.
void keep_behind_face(mesh::Mesh& m, uint32_t first, uint32_t end, const mesh::Mesh& face, double margin) {
  for (uint32_t v = first; v < end; ++v) {
    glm::vec3& p = m.positions[v];
    if (const auto z = face_depth_at(face, p.x, p.y); z && p.z > *z - margin) p.z = float(*z - margin);
  }
}

}  // namespace

MouthInterior build_mouth_interior(const mesh::Mesh& face, const motion::Basis& face_basis) {
  const auto it = face.vertex_sets.find("inner_lips");
  if (it == face.vertex_sets.end() || face.vertex_count() <= kChinVertex)
    throw Error("the fitted face has no inner-lip contour");
  if (face_basis.vertex_count != face.vertex_count()) throw Error("the basis does not belong to the fitted face");
  // The inner lips' extent: corners (x), and the upper and lower inner lip middles (13, 14).
  double x_lo = 1e30, x_hi = -1e30, z_front = 1e30;
  for (uint32_t v : it->second) {
    x_lo = std::min(x_lo, double(face.positions[v].x));
    x_hi = std::max(x_hi, double(face.positions[v].x));
    z_front = std::min(z_front, double(face.positions[v].z));
  }
  const double width = x_hi - x_lo, mid = 0.5 * (x_lo + x_hi);
  if (!(width > 0)) throw Error("the fitted mouth has no width");
  const double y_upper = face.positions[13].y, y_lower = face.positions[14].y;

  MouthInterior out;
  mesh::Mesh& m = out.mesh;
  m.units = face.units;
  const double cavity_top = y_upper + 0.15 * width, cavity_bottom = y_lower - 0.8 * width;
  const Grid cavity = add_grid(m, 8, 6, [&](double s, double t) {
    const double x = x_lo - 0.2 * width + s * 1.4 * width;
    const double side = std::abs(2.0 * s - 1.0);  // 0 middle, 1 sides
    return glm::vec3(float(x), float(cavity_top + t * (cavity_bottom - cavity_top)),
                     float(z_front - 1.2 + 0.7 * side * side));
  });
  const auto arch = [&](double top, double bottom) {
    return [=](double s, double t) {
      const double x = mid + (s - 0.5) * 0.7 * width;
      const double side = std::abs(2.0 * s - 1.0);
      return glm::vec3(float(x), float(top + t * (bottom - top)), float(z_front - 0.35 - 0.6 * side * side));
    };
  };
  const Grid upper = add_grid(m, 8, 1, arch(y_upper + 0.15 * width, y_upper - 0.16 * width));
  const Grid lower = add_grid(m, 8, 1, arch(y_lower + 0.10 * width, y_lower - 0.20 * width));
  const uint32_t cavity_end = upper.first, upper_end = lower.first, lower_end = uint32_t(m.vertex_count());
  keep_behind_face(m, cavity.first, lower_end, face, 0.3);
  m.vertex_sets["cavity"] = range(cavity.first, cavity_end);
  m.vertex_sets["upper_teeth"] = range(upper.first, upper_end);
  m.vertex_sets["lower_teeth"] = range(lower.first, lower_end);

  motion::Basis& b = out.basis;
  b.vertex_count = uint32_t(m.vertex_count());
  b.mode_count = face_basis.mode_count;
  b.blend_shape_count = face_basis.blend_shape_count;
  b.names = face_basis.names;
  b.fields_xyz.assign(size_t(b.field_count()) * b.vertex_count * 3, 0.0f);
  for (uint32_t f = 0; f < face_basis.mode_count; ++f) {
    const float* chin = &face_basis.fields_xyz[(size_t(f) * face_basis.vertex_count + kChinVertex) * 3];
    for (uint32_t v = 0; v < b.vertex_count; ++v) {
      float weight = 0.0f;
      if (v >= lower.first) weight = 1.0f;  // the lower teeth ride on the jaw
      else if (v < cavity_end) {            // the cavity's floor goes down with the jaw, its roof stays
        const double t = (cavity_top - double(m.positions[v].y)) / (cavity_top - cavity_bottom);
        weight = float(std::clamp(t, 0.0, 1.0));
      }
      for (int k = 0; k < 3; ++k) b.fields_xyz[(size_t(f) * b.vertex_count + v) * 3 + size_t(k)] = weight * chin[k];
    }
  }
  return out;
}

}  // namespace likeness::photo
