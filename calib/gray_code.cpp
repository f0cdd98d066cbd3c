#include "calib/gray_code.h"

#include "avatar/common/error.h"

namespace likeness::calib {
namespace {

int bits_for(int n) {
  int bits = 0;
  while ((1 << bits) < n) ++bits;
  return bits;
}

}  // namespace

GrayCode::GrayCode(int w, int h) : width(w), height(h), column_bits_(bits_for(w)), row_bits_(bits_for(h)) {
  if (w < 2 || h < 2 || w > 16384 || h > 16384)
    throw Error("Gray code: projector size " + std::to_string(w) + "x" + std::to_string(h) + " is out of range");
}

uint32_t GrayCode::from_gray(uint32_t gray) {
  uint32_t binary = gray;
  for (uint32_t shift = gray >> 1; shift != 0; shift >>= 1) binary ^= shift;
  return binary;
}

cv::Mat GrayCode::frame(int i) const {
  if (i < 0 || i >= frame_count()) throw Error("Gray code: no frame " + std::to_string(i));
  if (i == 0) return cv::Mat(height, width, CV_8U, cv::Scalar(255));
  if (i == 1) return cv::Mat(height, width, CV_8U, cv::Scalar(0));
  const int k = (i - 2) / 2;
  const bool inverse = (i - 2) % 2 == 1;
  const bool columns = k < column_bits_;
  const int bit = columns ? column_bits_ - 1 - k : row_bits_ - 1 - (k - column_bits_);
  cv::Mat out(height, width, CV_8U);
  for (int y = 0; y < height; ++y) {
    auto* row = out.ptr<uint8_t>(y);
    for (int x = 0; x < width; ++x) {
      const uint32_t code = to_gray(uint32_t(columns ? x : y));
      const bool on = ((code >> bit) & 1u) != 0;
      row[x] = (on != inverse) ? 255 : 0;
    }
  }
  return out;
}

}  // namespace likeness::calib
