#include "calib/surface.h"

#include <cstdio>
#include <cmath>
#include <limits>

#include "avatar/common/error.h"

namespace likeness::calib {
namespace {

double unit_to_mm(const std::string& units, const std::string& source) {
  if (units == "mm") return 1.0;
  if (units == "cm") return 10.0;
  if (units == "m") return 1000.0;
  throw Error(source + ": mesh units '" + units + "' are not mm, cm or m");
}

struct Fnv {
  uint64_t h = 1469598103934665603ull;
  void bytes(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) { h ^= p[i]; h *= 1099511628211ull; }
  }
  // Values are rounded to 1 micrometre (and 1e-6 in uv) so that a mesh written and read back
  // as text keeps its hash.
  void value(double v, double scale) {
    const long long q = static_cast<long long>(std::llround(v * scale));
    bytes(&q, sizeof q);
  }
};

}  // namespace

Surface make_surface(const mesh::Mesh& mesh, const std::string& source, const Placement& placement) {
  if (mesh.positions.empty() || mesh.triangles.empty()) throw Error(source + ": the surface mesh is empty");
  Surface s;
  s.source = source;
  s.mesh_to_mm = unit_to_mm(mesh.units, source);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const auto& p : mesh.positions) {
    const Vec3 q = Vec3(p.x, p.y, p.z) * s.mesh_to_mm;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  s.face_offset = Vec3(-0.5 * (lo.x() + hi.x()), -0.5 * (lo.y() + hi.y()), -hi.z() - placement.front_margin_mm);
  const double m = placement.side_margin_mm;
  s.block_size = Vec3(hi.x() - lo.x() + 2 * m, hi.y() - lo.y() + 2 * m, hi.z() - lo.z() + placement.front_margin_mm + m);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    s.positions.push_back(Vec3(p.x, p.y, p.z) * s.mesh_to_mm + s.face_offset);
    s.uvs.push_back(Vec2(mesh.uvs[i].x, mesh.uvs[i].y));
  }
  s.triangles = mesh.triangles;
  s.hash = surface_hash(s);
  return s;
}

Surface load_surface(const std::filesystem::path& mesh_path, const Placement& placement) {
  return make_surface(mesh::load_mesh(mesh_path), mesh_path.string(), placement);
}

std::string surface_hash(const Surface& surface) {
  Fnv f;
  const uint64_t counts[2] = {surface.positions.size(), surface.triangles.size()};
  f.bytes(counts, sizeof counts);
  for (size_t i = 0; i < surface.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) f.value(surface.positions[i][k], 1e3);
    for (int k = 0; k < 2; ++k) f.value(surface.uvs[i][k], 1e6);
  }
  for (const auto& t : surface.triangles) f.bytes(t.data(), sizeof(uint32_t) * 3);
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(f.h));
  return text;
}

}  // namespace likeness::calib
