#pragma once
// Gray-code structured light for a projector: a white frame, a black frame, then for every bit
// of the column code and then of the row code (most significant first) the pattern and its
// inverse. Comparing each pattern with its inverse decides a bit without a global threshold.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace likeness::calib {

struct GrayCode {
  int width = 0;
  int height = 0;

  GrayCode(int w, int h);
  int column_bits() const { return column_bits_; }
  int row_bits() const { return row_bits_; }
  int frame_count() const { return 2 + 2 * (column_bits_ + row_bits_); }

  // Frame i as an 8-bit single-channel projector image (0 or 255).
  cv::Mat frame(int i) const;

  // Index of the pattern frame (inverse = +1) for bit `b` (0 = most significant).
  int column_frame(int b) const { return 2 + 2 * b; }
  int row_frame(int b) const { return 2 + 2 * (column_bits_ + b); }

  static uint32_t to_gray(uint32_t binary) { return binary ^ (binary >> 1); }
  static uint32_t from_gray(uint32_t gray);

 private:
  int column_bits_ = 0;
  int row_bits_ = 0;
};

}  // namespace likeness::calib
