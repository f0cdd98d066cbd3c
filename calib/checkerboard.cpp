#include "calib/checkerboard.h"

#include <cmath>
#include <string>

#include "avatar/common/error.h"

namespace likeness::calib {

void Checkerboard::check() const {
  if (inner_columns < 3 || inner_rows < 3 || inner_columns > 64 || inner_rows > 64)
    throw Error("checkerboard: " + std::to_string(inner_columns) + "x" + std::to_string(inner_rows) +
                " inner corners (need 3 to 64 each way)");
  if (!(square_mm > 0) || !(margin_squares >= 0))
    throw Error("checkerboard: the square size must be positive and the margin not negative");
}

std::vector<cv::Point3f> Checkerboard::object_points() const {
  std::vector<cv::Point3f> out;
  out.reserve(size_t(corner_count()));
  for (int k = 0; k < corner_count(); ++k) {
    const Vec3 c = corner(k);
    out.emplace_back(float(c.x()), float(c.y()), 0.0f);
  }
  return out;
}

Vec3 Checkerboard::corner(int k) const {
  return Vec3((k % inner_columns) * square_mm, (k / inner_columns) * square_mm, 0.0);
}

Vec2 Checkerboard::paper_lo() const { return Vec2(-(1 + margin_squares) * square_mm, -(1 + margin_squares) * square_mm); }

Vec2 Checkerboard::paper_hi() const {
  return Vec2((inner_columns + margin_squares) * square_mm, (inner_rows + margin_squares) * square_mm);
}

float Checkerboard::albedo(double x_mm, double y_mm) const {
  // Squares span [-1, inner] squares in each direction around the corners.
  const double sx = x_mm / square_mm, sy = y_mm / square_mm;
  if (sx < -1 || sy < -1 || sx >= inner_columns || sy >= inner_rows) return 0.9f;
  const int ix = int(std::floor(sx)), iy = int(std::floor(sy));
  return ((ix + iy) & 1) == 0 ? 0.25f : 0.9f;
}

Surface make_board_surface(const Checkerboard& board, const Pose& board_to_bench, int cells) {
  board.check();
  Surface s;
  s.source = "checkerboard";
  const Vec2 lo = board.paper_lo(), hi = board.paper_hi();
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      const double u = double(i) / cells, v = double(j) / cells;
      const Vec3 local(lo.x() + u * (hi.x() - lo.x()), lo.y() + v * (hi.y() - lo.y()), 0.0);
      s.positions.push_back(board_to_bench.to_device(local));
      s.uvs.emplace_back(u, v);
    }
  const auto at = [&](int i, int j) { return uint32_t(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      s.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      s.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  s.hash = surface_hash(s);
  return s;
}

}  // namespace likeness::calib
