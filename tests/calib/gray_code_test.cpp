// Gray-code patterns and the decoder on ideal and planted captures.
#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "calib/decoder.h"
#include "calib/gray_code.h"
#include "tests/support/expect_error.h"

namespace likeness::calib {
namespace {

// The camera sees the projector 1:1 with an offset: camera (x, y) <- projector (x - 3, y - 2).
std::vector<cv::Mat> ideal_capture(const GrayCode& code, int w, int h, int low = 20, int high = 220) {
  std::vector<cv::Mat> frames;
  for (int i = 0; i < code.frame_count(); ++i) {
    const cv::Mat p = code.frame(i);
    cv::Mat c(h, w, CV_8U, cv::Scalar(low - 10));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int px = x - 3, py = y - 2;
        if (px < 0 || py < 0 || px >= code.width || py >= code.height) continue;
        c.at<uint8_t>(y, x) = p.at<uint8_t>(py, px) ? uint8_t(high) : uint8_t(low);
      }
    frames.push_back(c);
  }
  return frames;
}

TEST(GrayCode, FrameCountsMatchOpenCVs) {
  EXPECT_EQ(GrayCode(1280, 800).frame_count(), 44);  // 42 + white + black (docs/calibration facts)
  EXPECT_EQ(GrayCode(1024, 768).frame_count(), 42);
  EXPECT_EQ(GrayCode(640, 400).frame_count(), 40);
  for (uint32_t v = 0; v < 2000; ++v) EXPECT_EQ(GrayCode::from_gray(GrayCode::to_gray(v)), v);
}

TEST(GrayCode, NeighbouringColumnsDifferInOneBit) {
  const GrayCode code(100, 10);
  for (int x = 0; x + 1 < 100; ++x) {
    int changes = 0;
    for (int b = 0; b < code.column_bits(); ++b)
      changes += code.frame(code.column_frame(b)).at<uint8_t>(0, x) != code.frame(code.column_frame(b)).at<uint8_t>(0, x + 1);
    EXPECT_EQ(changes, 1) << x;
  }
  // Inverses are inverses.
  EXPECT_EQ(cv::countNonZero(code.frame(3) + code.frame(2) != 255), 0);
}

TEST(Decoder, IdealCaptureDecodesExactly) {
  const GrayCode code(160, 100);
  const auto frames = ideal_capture(code, 170, 110);
  const auto r = decode_gray_code(frames, code);
  int checked = 0;
  for (int y = 10; y < 95; ++y)
    for (int x = 10; x < 155; ++x) {
      ASSERT_EQ(r.integer.at<cv::Vec2i>(y, x), cv::Vec2i(x - 3, y - 2)) << x << "," << y;
      const auto p = r.projector.at<cv::Vec2f>(y, x);
      EXPECT_NEAR(p[0], x - 3, 1e-3);
      EXPECT_NEAR(p[1], y - 2, 1e-3);
      ++checked;
    }
  EXPECT_GT(checked, 10000);
  // Outside the projector's image nothing is lit and nothing decodes.
  EXPECT_EQ(r.lit.at<uint8_t>(0, 0), 0);
  EXPECT_EQ(r.valid.at<uint8_t>(0, 0), 0);
}

TEST(Decoder, AFlippedCoarseBitIsDroppedNotDecoded) {
  const GrayCode code(160, 100);
  auto frames = ideal_capture(code, 170, 110);
  // Swap pattern and inverse of the second column bit at one pixel: a gross error.
  std::swap(frames[4].at<uint8_t>(50, 60), frames[5].at<uint8_t>(50, 60));
  const auto r = decode_gray_code(frames, code);
  EXPECT_EQ(r.valid.at<uint8_t>(50, 60), 0);
  EXPECT_GE(r.dropped_as_outliers, 1);
  EXPECT_EQ(r.valid.at<uint8_t>(50, 62), 255);
}

TEST(Decoder, UncertainFinestBitsAreTolerated) {
  const GrayCode code(160, 100);
  auto frames = ideal_capture(code, 170, 110);
  // Wash out the finest column bit everywhere (pattern == inverse): still decodes, to within a pixel.
  const int lsb = code.column_frame(code.column_bits() - 1);
  frames[size_t(lsb)].setTo(120);
  frames[size_t(lsb + 1)].setTo(120);
  auto r = decode_gray_code(frames, code);
  EXPECT_GT(r.uncertain_lsb_pixels, 10000);
  EXPECT_NEAR(r.projector.at<cv::Vec2f>(50, 60)[0], 57, 1.0);
  // With no uncertain bits allowed the same capture decodes nothing.
  DecodeOptions strict;
  strict.uncertain_lsbs = 0;
  r = decode_gray_code(frames, code, strict);
  EXPECT_EQ(r.valid_pixels, 0);
}

TEST(Decoder, ProjectorOffAndOverexposureAreRefused) {
  const GrayCode code(64, 40);
  auto dark = ideal_capture(code, 70, 50, 20, 20);  // nothing changes: projector off
  EXPECT_ERROR_CONTAINS(decode_gray_code(dark, code), "projector on");
  auto bright = ideal_capture(code, 70, 50, 20, 255);
  ASSERT_ERROR_CONTAINS(decode_gray_code(bright, code), "overexposed") << "overexposed capture accepted";
  auto missing = ideal_capture(code, 70, 50);
  missing.pop_back();
  EXPECT_THROW(decode_gray_code(missing, code), Error);
}

}  // namespace
}  // namespace likeness::calib
