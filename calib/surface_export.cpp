#include "calib/surface_export.h"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <set>
#include <utility>
#include <string>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"

namespace likeness::calib {
namespace {

std::string header(const Surface& s, const char* comment) {
  char text[512];
  std::snprintf(text, sizeof text,
                "%s likeness engraved surface, hash %s, from %s\n"
                "%s units mm, block frame: origin at the centre of the front face, +z out of the glass\n"
                "%s block size %.2f x %.2f x %.2f mm (x y z), spans z in [%.2f, 0]\n"
                "%s face placed by adding (%.3f, %.3f, %.3f) mm to the mesh scaled by %.1f\n",
                comment, s.hash.c_str(), s.source.c_str(), comment, comment, s.block_size.x(), s.block_size.y(),
                s.block_size.z(), -s.block_size.z(), comment, s.face_offset.x(), s.face_offset.y(), s.face_offset.z(),
                s.mesh_to_mm);
  return text;
}

}  // namespace

void export_ply(const Surface& s, const std::filesystem::path& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "ply\nformat ascii 1.0\n";
    std::string h = header(s, "comment");
    out << h;
    out << "element vertex " << s.vertex_count() << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "property float s\nproperty float t\nelement face " << s.triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    char line[160];
    for (size_t i = 0; i < s.vertex_count(); ++i) {
      // PLY/OBJ texture t runs up from the bottom; the project's v runs down from the top.
      std::snprintf(line, sizeof line, "%.4f %.4f %.4f %.6f %.6f\n", s.positions[i].x(), s.positions[i].y(),
                    s.positions[i].z(), s.uvs[i].x(), 1.0 - s.uvs[i].y());
      out << line;
    }
    for (const auto& t : s.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  });
}

void export_obj(const Surface& s, const std::filesystem::path& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << header(s, "#");
    char line[160];
    for (const auto& p : s.positions) {
      std::snprintf(line, sizeof line, "v %.4f %.4f %.4f\n", p.x(), p.y(), p.z());
      out << line;
    }
    for (const auto& uv : s.uvs) {
      std::snprintf(line, sizeof line, "vt %.6f %.6f\n", uv.x(), 1.0 - uv.y());
      out << line;
    }
    for (const auto& t : s.triangles)
      out << "f " << t[0] + 1 << '/' << t[0] + 1 << ' ' << t[1] + 1 << '/' << t[1] + 1 << ' ' << t[2] + 1 << '/'
          << t[2] + 1 << '\n';
  });
}

size_t export_point_cloud(const Surface& s, double spacing_mm, const std::filesystem::path& path) {
  if (!(spacing_mm >= 0.02 && spacing_mm <= 10.0))
    throw Error("point spacing " + std::to_string(spacing_mm) + " mm is outside 0.02 to 10 mm");
  size_t count = 0;
  write_file_atomically(path, [&](std::ostream& out) {
    out << header(s, "#");
    char comment[96];
    std::snprintf(comment, sizeof comment, "# points about %.3f mm apart on the surface, one \"x y z\" per line\n", spacing_mm);
    out << comment;
    char line[96];
    // Each triangle's interior is filled on a barycentric grid fine enough for the spacing along
    // its longest edge; each edge's interior and each vertex are written once.
    std::set<std::pair<uint32_t, uint32_t>> edges;
    for (size_t t = 0; t < s.triangles.size(); ++t) {
      const Vec3 a = s.positions[s.triangles[t][0]], b = s.positions[s.triangles[t][1]], c = s.positions[s.triangles[t][2]];
      const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
      const int n = std::max(1, int(std::ceil(longest / spacing_mm)));
      for (int i = 1; i < n; ++i)  // interior rows only (edges below)
        for (int j = 1; i + j < n; ++j) {
          const Vec3 p = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
          std::snprintf(line, sizeof line, "%.4f %.4f %.4f\n", p.x(), p.y(), p.z());
          out << line;
          ++count;
        }
      for (int e = 0; e < 3; ++e) {
        const uint32_t a0 = s.triangles[t][size_t(e)], b0 = s.triangles[t][size_t((e + 1) % 3)];
        const uint32_t u = std::min(a0, b0), v = std::max(a0, b0);
        if (!edges.insert({u, v}).second) continue;  // a shared edge is written once
        const Vec3 p0 = s.positions[u], p1 = s.positions[v];
        const int m = std::max(1, int(std::ceil((p1 - p0).norm() / spacing_mm)));
        for (int k = 1; k < m; ++k) {  // end points are vertices, written once below
          const Vec3 p = p0 + (p1 - p0) * (double(k) / m);
          std::snprintf(line, sizeof line, "%.4f %.4f %.4f\n", p.x(), p.y(), p.z());
          out << line;
          ++count;
        }
      }
    }
    for (const auto& p : s.positions) {
      std::snprintf(line, sizeof line, "%.4f %.4f %.4f\n", p.x(), p.y(), p.z());
      out << line;
      ++count;
    }
  });
  return count;
}

}  // namespace likeness::calib
