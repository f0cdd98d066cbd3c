#pragma once
// The printed checkerboard of the one-time projector intrinsics calibration (Moreno-Taubin):
// its inner corners are the calibration points; its frame has x along the rows of corners,
// y along the columns, z = 0 on the board, millimetres, origin at the first inner corner.
#include <vector>

#include <opencv2/core.hpp>

#include "calib/geometry.h"
#include "calib/surface.h"

namespace likeness::calib {

struct Checkerboard {
  int inner_columns = 8;  // corners along x (squares: inner_columns + 1)
  int inner_rows = 5;     // corners along y
  double square_mm = 20.0;
  double margin_squares = 1.0;  // white paper around the squares (corner finders need a white border)

  int corner_count() const { return inner_columns * inner_rows; }
  // Corner k = row * inner_columns + column, in the board frame (mm, z = 0): the order of
  // cv::findChessboardCorners.
  std::vector<cv::Point3f> object_points() const;
  Vec3 corner(int k) const;
  // The paper's extent in the board frame: [lo, hi] in x and y.
  Vec2 paper_lo() const;
  Vec2 paper_hi() const;
  // Reflectance at a board-frame point: dark squares 0.25, white squares and margin 0.9 (matte
  // print: the dark squares still return enough projector light to decode).
  float albedo(double x_mm, double y_mm) const;
  // Throws likeness::Error for a board OpenCV cannot find (fewer than 3x3 inner corners) or a
  // non-positive square.
  void check() const;
};

// The board's paper as a surface in a bench frame (x_bench = board_to_bench.rotation * x_board +
// translation): a grid of `cells` x `cells` quads so that view_surface's interpolation, linear in
// the image, stays close to the perspective-correct point; uv spans the paper (0..1).
Surface make_board_surface(const Checkerboard& board, const Pose& board_to_bench, int cells = 24);

}  // namespace likeness::calib
