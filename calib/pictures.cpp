#include "calib/pictures.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "avatar/common/image_io.h"

namespace likeness::calib {

cv::Mat residual_map(const std::vector<Correspondence>& points, const SolveResult& solve, int width, int height,
                     double full_scale_px) {
  cv::Mat out = cv::Mat::zeros(height, width, CV_8UC3);
  for (size_t i = 0; i < points.size() && i < solve.residual_px.size(); ++i) {
    const int x = int(std::lround(points[i].projector.x())), y = int(std::lround(points[i].projector.y()));
    if (x < 0 || y < 0 || x >= width || y >= height) continue;
    cv::Vec3b colour(255, 0, 255);
    if (solve.inlier[i]) {
      const double t = std::clamp(solve.residual_px[i] / full_scale_px, 0.0, 1.0);
      // green -> yellow -> red (BGR)
      colour = t < 0.5 ? cv::Vec3b(0, 255, uint8_t(510 * t)) : cv::Vec3b(0, uint8_t(255 * (2 - 2 * t)), 255);
    }
    out.at<cv::Vec3b>(y, x) = colour;
  }
  return out;
}

cv::Mat coverage_map(const cv::Mat& white_frame, const DecodeResult& decode) {
  cv::Mat out;
  cv::cvtColor(white_frame, out, cv::COLOR_GRAY2BGR);
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      auto& p = out.at<cv::Vec3b>(y, x);
      if (decode.valid.at<uint8_t>(y, x)) p = cv::Vec3b(uint8_t(p[0] / 2), uint8_t(128 + p[1] / 2), uint8_t(p[2] / 2));
      else if (decode.lit.at<uint8_t>(y, x)) p = cv::Vec3b(uint8_t(p[0] / 2), uint8_t(p[1] / 2), uint8_t(128 + p[2] / 2));
    }
  return out;
}

cv::Mat wireframe_overlay(const cv::Mat& background, const Surface& surface, const Device& device,
                          const GlassFront& glass, GlassModel model, const cv::Scalar& colour) {
  cv::Mat out;
  if (background.channels() == 1) cv::cvtColor(background, out, cv::COLOR_GRAY2BGR);
  else out = background.clone();
  std::vector<cv::Point2f> px(surface.vertex_count());
  std::vector<char> ok(surface.vertex_count());
  for (size_t v = 0; v < surface.vertex_count(); ++v) {
    Vec2 p;
    ok[v] = project_with_model(device, glass, model, surface.positions[v], p) ? 1 : 0;
    px[v] = cv::Point2f(float(p.x()), float(p.y()));
  }
  for (const auto& t : surface.triangles)
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = t[size_t(e)], b = t[size_t((e + 1) % 3)];
      if (a < b && ok[a] && ok[b]) cv::line(out, px[a], px[b], colour, 1, cv::LINE_AA);
    }
  return out;
}

void save_picture(const cv::Mat& image, const std::filesystem::path& path) {
  cv::Mat rgba;
  if (image.channels() == 1) cv::cvtColor(image, rgba, cv::COLOR_GRAY2RGBA);
  else cv::cvtColor(image, rgba, cv::COLOR_BGR2RGBA);
  RgbaImage out;
  out.width = uint32_t(rgba.cols);
  out.height = uint32_t(rgba.rows);
  out.pixels.assign(rgba.data, rgba.data + rgba.total() * 4);
  save_png(out, path);
}

}  // namespace likeness::calib
