// Mp4Writer's RGBA -> yuv420p conversion: planted colours give BT.601 limited-range values, and a
// photograph converts as libswscale converts it (the converter Mp4Writer used before), so videos
// keep their colours.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

extern "C" {
#include <libswscale/swscale.h>
}

#include "kiosk/media/rgba_to_yuv.h"

namespace likeness::media {
namespace {

struct Yuv {
  int width, height;
  std::vector<uint8_t> y, u, v;
  Yuv(int w, int h) : width(w), height(h), y(size_t(w) * h), u(size_t(w / 2) * (h / 2)), v(u.size()) {}
  YuvPlanes planes() { return {y.data(), u.data(), v.data(), width, width / 2, width / 2}; }
};

Yuv ours(const cv::Mat& rgba) {
  Yuv out(rgba.cols, rgba.rows);
  rgba_to_yuv420p(rgba.data, rgba.cols, rgba.rows, out.planes());
  return out;
}

Yuv swscale(const cv::Mat& rgba) {
  Yuv out(rgba.cols, rgba.rows);
  SwsContext* c = sws_getContext(rgba.cols, rgba.rows, AV_PIX_FMT_RGBA, rgba.cols, rgba.rows, AV_PIX_FMT_YUV420P,
                                 SWS_BILINEAR, nullptr, nullptr, nullptr);
  const uint8_t* source[1] = {rgba.data};
  const int source_stride[1] = {rgba.cols * 4};
  uint8_t* planes[3] = {out.y.data(), out.u.data(), out.v.data()};
  const int strides[3] = {out.width, out.width / 2, out.width / 2};
  sws_scale(c, source, source_stride, 0, rgba.rows, planes, strides);
  sws_freeContext(c);
  return out;
}

TEST(RgbaToYuv, PlantedColoursGiveBt601LimitedRange) {
  struct Case {
    uint8_t r, g, b;
    int y, u, v;  // BT.601, Y 16..235, Cb/Cr 16..240
  };
  const Case cases[] = {{0, 0, 0, 16, 128, 128},     {255, 255, 255, 235, 128, 128}, {255, 0, 0, 81, 90, 240},
                        {0, 255, 0, 145, 54, 34},    {0, 0, 255, 41, 240, 110},      {128, 128, 128, 126, 128, 128}};
  for (const Case& c : cases) {
    const cv::Mat rgba(4, 6, CV_8UC4, cv::Scalar(c.r, c.g, c.b, 255));
    const Yuv yuv = ours(rgba);
    for (uint8_t y : yuv.y) ASSERT_NEAR(y, c.y, 1) << int(c.r) << "," << int(c.g) << "," << int(c.b);
    for (uint8_t u : yuv.u) ASSERT_NEAR(u, c.u, 1) << int(c.r) << "," << int(c.g) << "," << int(c.b);
    for (uint8_t v : yuv.v) ASSERT_NEAR(v, c.v, 1) << int(c.r) << "," << int(c.g) << "," << int(c.b);
  }
}

// Each chroma sample belongs to its own 2 x 2 block: a block of red among grey changes only its sample.
TEST(RgbaToYuv, ChromaIsTheMeanOfItsBlock) {
  cv::Mat rgba(8, 8, CV_8UC4, cv::Scalar(128, 128, 128, 255));
  rgba(cv::Rect(2, 4, 2, 2)).setTo(cv::Scalar(255, 0, 0, 255));
  const Yuv yuv = ours(rgba);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      const bool red = row == 2 && col == 1;
      EXPECT_NEAR(yuv.v[size_t(row * 4 + col)], red ? 240 : 128, 1) << row << "," << col;
    }
}

TEST(RgbaToYuv, PhotoConvertsAsLibswscaleDoes) {
  const cv::Mat bgr = cv::imread(std::string(LIKENESS_SOURCE_DIR) + "/avatar/photo/default/astronaut.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(bgr.empty());
  cv::Mat rgba;
  cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
  const Yuv a = ours(rgba), b = swscale(rgba);
  const auto compare = [](const std::vector<uint8_t>& x, const std::vector<uint8_t>& y, const char* plane, int max_allowed,
                          double mean_allowed) {
    int worst = 0;
    double sum = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      const int d = std::abs(int(x[i]) - int(y[i]));
      worst = std::max(worst, d);
      sum += d;
    }
    EXPECT_LE(worst, max_allowed) << plane;
    EXPECT_LE(sum / double(x.size()), mean_allowed) << plane;
    std::printf("%s: max %d, mean %.3f\n", plane, worst, sum / double(x.size()));
  };
  // Measured: Y max 1, mean 0.003; U max 8, mean 0.22; V max 6, mean 0.18 (libswscale's
  // bilinear chroma filter is not the 2 x 2 mean, so edges differ by a few levels).
  compare(a.y, b.y, "Y", 1, 0.05);
  compare(a.u, b.u, "U", 12, 0.5);
  compare(a.v, b.v, "V", 12, 0.5);
}

}  // namespace
}  // namespace likeness::media
