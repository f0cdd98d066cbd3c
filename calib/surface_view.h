#pragma once
// What a device sees of the surface: for each pixel centre, the nearest surface point, its
// texture coordinate and its distance. The mesh's vertices are projected by the caller's
// projection (straight, apparent or exact refraction) and each triangle is filled with a z-buffer,
// interpolating linearly in the image; the points found lie exactly on the mesh's triangles.
#include <cstdint>
#include <functional>
#include <vector>

#include "calib/surface.h"

namespace likeness::calib {

struct SurfaceView {
  int width = 0;
  int height = 0;
  std::vector<int32_t> triangle;  // per pixel, -1 where no surface is seen
  std::vector<Vec3> point;        // block frame, mm
  std::vector<Vec2> uv;
  std::vector<double> distance;   // from the device centre, mm (straight line to the point)

  bool hit(int x, int y) const { return triangle[size_t(y) * width + x] >= 0; }
  size_t index(int x, int y) const { return size_t(y) * width + x; }
};

// project(point, pixel) returns false for a vertex the device cannot see.
using VertexProjection = std::function<bool(const Vec3&, Vec2&)>;

SurfaceView view_surface(const Surface& surface, int width, int height, const Vec3& eye,
                         const VertexProjection& project);

}  // namespace likeness::calib
