#include "calib/warp_map.h"

#include <cmath>

#include <cstdio>
#include <cstring>
#include <string>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "calib/surface_view.h"

namespace likeness::calib {

size_t WarpMap::valid_count() const {
  size_t n = 0;
  for (size_t i = 2; i < uvm.size(); i += 3) n += uvm[i] > 0.5f ? 1 : 0;
  return n;
}

WarpMap bake_warp_map(const Calibration& c, const Surface& surface) {
  check_matches(c, surface.hash, c.output_width(), c.output_height(), "warp map");
  const auto view = view_surface(surface, c.output_width(), c.output_height(), c.projector.pose.centre(),
                                 [&](const Vec3& x, Vec2& px) { return project_with_model(c.projector, c.glass, c.model, x, px); });
  WarpMap map;
  map.width = view.width;
  map.height = view.height;
  map.uvm.assign(size_t(map.width) * map.height * 3, 0.0f);
  for (size_t i = 0; i < view.triangle.size(); ++i) {
    if (view.triangle[i] < 0) continue;
    map.uvm[3 * i] = float(view.uv[i].x());
    map.uvm[3 * i + 1] = float(view.uv[i].y());
    map.uvm[3 * i + 2] = 1.0f;
  }
  return map;
}

// File: the text line "likeness-warp 1 WIDTH HEIGHT\n", then WIDTH * HEIGHT * 3 little-endian
// 32-bit floats (u, v, mask per pixel, rows top-down). A plain format because a 3-channel float
// TIFF did not round-trip through OpenCV 4.6 here (the mask came back holding another channel).
void save_warp_map(const WarpMap& map, const std::filesystem::path& path) {
  static_assert(sizeof(float) == 4);
  const std::string header = "likeness-warp 1 " + std::to_string(map.width) + " " + std::to_string(map.height) + "\n";
  std::vector<unsigned char> bytes(header.begin(), header.end());
  const auto* raw = reinterpret_cast<const unsigned char*>(map.uvm.data());
  bytes.insert(bytes.end(), raw, raw + map.uvm.size() * sizeof(float));
  write_bytes_atomically(path, bytes);
}

WarpMap load_warp_map(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  const size_t eol = bytes.find('\n');
  int w = 0, h = 0, version = 0;
  char magic[16] = {0};
  if (eol == std::string::npos || eol > 64 ||
      std::sscanf(bytes.substr(0, eol).c_str(), "%15s %d %d %d", magic, &version, &w, &h) != 4 ||
      std::string(magic) != "likeness-warp")
    throw Error(path.string() + ": not a warp map (no 'likeness-warp 1 WIDTH HEIGHT' header)");
  if (version != 1) throw Error(path.string() + ": warp map version " + std::to_string(version) + " is not supported");
  if (w < 1 || h < 1 || w > 16384 || h > 16384) throw Error(path.string() + ": warp map size is out of range");
  const size_t expected = size_t(w) * h * 3 * sizeof(float);
  if (bytes.size() - eol - 1 != expected)
    throw Error(path.string() + ": warp map is truncated or too long (" + std::to_string(bytes.size() - eol - 1) +
                " bytes of pixels, expected " + std::to_string(expected) + ")");
  WarpMap map;
  map.width = w;
  map.height = h;
  map.uvm.resize(size_t(w) * h * 3);
  std::memcpy(map.uvm.data(), bytes.data() + eol + 1, expected);
  for (size_t i = 0; i < map.uvm.size(); i += 3) {
    const float u = map.uvm[i], v = map.uvm[i + 1], k = map.uvm[i + 2];
    if (!std::isfinite(u) || !std::isfinite(v) || (k != 0.0f && k != 1.0f))
      throw Error(path.string() + ": warp map pixel " + std::to_string(i / 3) + " holds a non-finite value or a mask other than 0/1");
  }
  return map;
}

}  // namespace likeness::calib
