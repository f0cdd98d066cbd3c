#include "calib/surface_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace likeness::calib {

SurfaceView view_surface(const Surface& surface, int width, int height, const Vec3& eye,
                         const VertexProjection& project) {
  SurfaceView view;
  view.width = width;
  view.height = height;
  const size_t n = size_t(width) * height;
  view.triangle.assign(n, -1);
  view.point.assign(n, Vec3::Zero());
  view.uv.assign(n, Vec2::Zero());
  view.distance.assign(n, std::numeric_limits<double>::infinity());

  std::vector<Vec2> px(surface.vertex_count());
  std::vector<char> ok(surface.vertex_count());
  std::vector<double> dist(surface.vertex_count());
  for (size_t v = 0; v < surface.vertex_count(); ++v) {
    ok[v] = project(surface.positions[v], px[v]) ? 1 : 0;
    dist[v] = (surface.positions[v] - eye).norm();
  }
  for (size_t t = 0; t < surface.triangles.size(); ++t) {
    const auto& tri = surface.triangles[t];
    if (!ok[tri[0]] || !ok[tri[1]] || !ok[tri[2]]) continue;
    const Vec2 a = px[tri[0]], b = px[tri[1]], c = px[tri[2]];
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(area) < 1e-12) continue;
    const int x0 = std::max(0, int(std::ceil(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(width - 1, int(std::floor(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, int(std::ceil(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(height - 1, int(std::floor(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Vec2 p(x, y);
        const double w1 = ((p - a).x() * (c - a).y() - (p - a).y() * (c - a).x()) / area;
        const double w2 = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / area;
        const double w0 = 1.0 - w1 - w2;
        constexpr double kEdge = -1e-9;  // shared edges: a pixel on one is taken by both
        if (w0 < kEdge || w1 < kEdge || w2 < kEdge) continue;
        const double d = w0 * dist[tri[0]] + w1 * dist[tri[1]] + w2 * dist[tri[2]];
        const size_t i = view.index(x, y);
        if (d >= view.distance[i]) continue;
        view.distance[i] = d;
        view.triangle[i] = int32_t(t);
        view.point[i] = w0 * surface.positions[tri[0]] + w1 * surface.positions[tri[1]] + w2 * surface.positions[tri[2]];
        view.uv[i] = w0 * surface.uvs[tri[0]] + w1 * surface.uvs[tri[1]] + w2 * surface.uvs[tri[2]];
      }
    }
  }
  // The distance stored is the interpolated vertex distance (z-buffer); replace it with the
  // point's own distance so callers can compare it with another device's view.
  for (size_t i = 0; i < n; ++i)
    if (view.triangle[i] >= 0) view.distance[i] = (view.point[i] - eye).norm();
  return view;
}

}  // namespace likeness::calib
