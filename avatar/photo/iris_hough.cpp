#include "avatar/photo/iris_hough.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"

namespace likeness::photo {

Circle find_iris(const cv::Mat& grey, double min_radius, double max_radius, const cv::Mat& mask) {
  if (grey.empty() || grey.type() != CV_8UC1) throw Error("iris search: the eye image is empty or not 8-bit grey");
  if (!(min_radius >= 1.0) || !(max_radius > min_radius)) throw Error("iris search: bad radius range");
  if (!mask.empty() && (mask.size() != grey.size() || mask.type() != CV_8UC1))
    throw Error("iris search: the mask differs from the image in size or type");
  cv::Mat smooth, gx, gy;
  cv::GaussianBlur(grey, smooth, cv::Size(3, 3), 0.8);
  cv::Sobel(smooth, gx, CV_32F, 1, 0, 3);
  cv::Sobel(smooth, gy, CV_32F, 0, 1, 3);
  const int w = grey.cols, h = grey.rows;
  // Edge pixels: the strongest quarter of the gradients inside the mask.
  std::vector<float> magnitudes;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x)
      if (mask.empty() || mask.at<uint8_t>(y, x)) magnitudes.push_back(std::hypot(gx.at<float>(y, x), gy.at<float>(y, x)));
  if (magnitudes.size() < 8) throw Error("iris search: the eye region has too few pixels");
  std::nth_element(magnitudes.begin(), magnitudes.begin() + long(magnitudes.size() * 3 / 4), magnitudes.end());
  const float threshold = std::max(magnitudes[magnitudes.size() * 3 / 4], 1e-3f);

  const double step = 0.5;
  const int radii = int(std::floor((max_radius - min_radius) / step)) + 1;
  std::vector<float> acc(size_t(radii) * size_t(w) * size_t(h), 0.0f);
  const auto cell = [&](int r, int x, int y) -> float& { return acc[(size_t(r) * size_t(h) + size_t(y)) * size_t(w) + size_t(x)]; };
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      if (!mask.empty() && !mask.at<uint8_t>(y, x)) continue;
      const float dx = gx.at<float>(y, x), dy = gy.at<float>(y, x);
      const float m = std::hypot(dx, dy);
      if (m < threshold) continue;
      // The gradient points to the brighter side; the centre lies the other way.
      const double ux = -dx / m, uy = -dy / m;
      // Votes weigh by edge strength: the iris-sclera edge is the strongest in an eye; the
      // pupil's weaker ring (and lashes, skin texture) must not outvote it.
      const float vote = m / threshold;
      for (int r = 0; r < radii; ++r) {
        const double radius = min_radius + r * step;
        const double cx = x + ux * radius, cy = y + uy * radius;
        const int x0 = int(std::floor(cx)), y0 = int(std::floor(cy));
        if (x0 < 0 || y0 < 0 || x0 + 1 >= w || y0 + 1 >= h) continue;
        const float fx = float(cx - x0), fy = float(cy - y0);
        cell(r, x0, y0) += vote * (1 - fx) * (1 - fy);
        cell(r, x0 + 1, y0) += vote * fx * (1 - fy);
        cell(r, x0, y0 + 1) += vote * (1 - fx) * fy;
        cell(r, x0 + 1, y0 + 1) += vote * fx * fy;
      }
    }
  }
  // Each slice smoothed (votes of a slightly noisy edge spread over a pixel or two) and divided
  // by the circumference.
  for (int r = 0; r < radii; ++r) {
    cv::Mat slice(h, w, CV_32F, &cell(r, 0, 0));
    cv::GaussianBlur(slice, slice, cv::Size(5, 5), 1.0);
    slice /= float(2.0 * CV_PI * (min_radius + r * step));
  }
  size_t best = 0;
  for (size_t i = 1; i < acc.size(); ++i)
    if (acc[i] > acc[best]) best = i;
  const int br = int(best / (size_t(w) * size_t(h)));
  const int by = int((best / size_t(w)) % size_t(h));
  const int bx = int(best % size_t(w));
  Circle c;
  c.score = acc[best];
  // Sub-pixel centre: centroid of the 3 x 3 neighbourhood above half the peak.
  double sx = 0, sy = 0, sw = 0;
  for (int y = std::max(0, by - 1); y <= std::min(h - 1, by + 1); ++y)
    for (int x = std::max(0, bx - 1); x <= std::min(w - 1, bx + 1); ++x) {
      const double v = cell(br, x, y) - 0.5 * c.score;
      if (v <= 0) continue;
      sx += v * x;
      sy += v * y;
      sw += v;
    }
  c.x = sw > 0 ? sx / sw : bx;
  c.y = sw > 0 ? sy / sw : by;
  double offset = 0;
  if (br > 0 && br + 1 < radii) {
    const double a = cell(br - 1, bx, by), b = cell(br, bx, by), d = cell(br + 1, bx, by);
    const double denominator = a - 2 * b + d;
    if (denominator < 0) offset = std::clamp(0.5 * (a - d) / denominator, -0.5, 0.5);
  }
  c.radius = min_radius + (br + offset) * step;
  return c;
}

}  // namespace likeness::photo
