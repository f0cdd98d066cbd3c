#include "calib/verify_crosses.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"
#include "calib/refraction.h"

namespace likeness::calib {
namespace {

// The surface point a camera pixel position sees: bilinear between the 4 pixel centres around it
// when all see the surface (a cross is never on the silhouette's edge in a usable view), else the
// nearest pixel's.
bool surface_at(const SurfaceView& view, const Vec2& p, Vec3& out) {
  const int x0 = int(std::floor(p.x())), y0 = int(std::floor(p.y()));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= view.width || y0 + 1 >= view.height) return false;
  if (view.hit(x0, y0) && view.hit(x0 + 1, y0) && view.hit(x0, y0 + 1) && view.hit(x0 + 1, y0 + 1)) {
    const double fx = p.x() - x0, fy = p.y() - y0;
    out = (1 - fx) * (1 - fy) * view.point[view.index(x0, y0)] + fx * (1 - fy) * view.point[view.index(x0 + 1, y0)] +
          (1 - fx) * fy * view.point[view.index(x0, y0 + 1)] + fx * fy * view.point[view.index(x0 + 1, y0 + 1)];
    return true;
  }
  const int xn = int(std::lround(p.x())), yn = int(std::lround(p.y()));
  if (!view.hit(xn, yn)) return false;
  out = view.point[view.index(xn, yn)];
  return true;
}

}  // namespace

RgbaImage verify_texture(const Surface& surface, const std::vector<uint32_t>& landmarks, uint32_t size, bool checker) {
  RgbaImage tex;
  if (checker) {
    tex = make_uv_checker(size, 16);
  } else {
    tex.width = tex.height = size;
    tex.pixels.assign(size_t(size) * size * 4, 0);
    for (size_t i = 3; i < tex.pixels.size(); i += 4) tex.pixels[i] = 255;
  }
  cv::Mat m(int(tex.height), int(tex.width), CV_8UC4, tex.pixels.data());
  constexpr int kShift = 4;  // sub-pixel drawing: coordinates in 1/16 texel
  const double scale = double(1 << kShift);
  const double arm = size / 64.0;
  for (uint32_t v : landmarks) {
    if (v >= surface.vertex_count()) continue;
    // Texel i's centre is at uv (i + 0.5) / size and at OpenCV pixel coordinate i.
    const double cx = surface.uvs[v].x() * size - 0.5, cy = surface.uvs[v].y() * size - 0.5;
    const auto pt = [&](double x, double y) { return cv::Point(int(std::lround(x * scale)), int(std::lround(y * scale))); };
    const cv::Scalar white(255, 255, 255, 255);
    cv::line(m, pt(cx - arm, cy), pt(cx + arm, cy), white, 2, cv::LINE_AA, kShift);
    cv::line(m, pt(cx, cy - arm), pt(cx, cy + arm), white, 2, cv::LINE_AA, kShift);
  }
  return tex;
}

RgbaImage verify_spot_texture(const Surface& surface, uint32_t vertex, uint32_t size, const Calibration& calibration,
                              double sigma_px) {
  RgbaImage tex;
  tex.width = tex.height = size;
  tex.pixels.assign(size_t(size) * size * 4, 0);
  for (size_t i = 3; i < tex.pixels.size(); i += 4) tex.pixels[i] = 255;
  if (vertex >= surface.vertex_count()) return tex;
  const Vec3& X = surface.positions[vertex];
  const auto project = [&](const Vec3& x, Vec2& p) {
    return project_with_model(calibration.projector, calibration.glass, calibration.model, x, p);
  };
  Vec2 pv;
  if (!project(X, pv)) return tex;
  // mm per projector pixel around the vertex, from its neighbours in the mesh; and the largest
  // texels per mm, to size the texture region worth rasterising.
  double mm_per_px = 0, texels_per_mm = 0;
  int neighbours = 0;
  for (const auto& tri : surface.triangles) {
    if (tri[0] != vertex && tri[1] != vertex && tri[2] != vertex) continue;
    for (uint32_t u : tri) {
      Vec2 pu;
      if (u == vertex || !project(surface.positions[u], pu) || (pu - pv).norm() < 1e-9) continue;
      const double mm = (surface.positions[u] - X).norm();
      mm_per_px += mm / (pu - pv).norm();
      texels_per_mm = std::max(texels_per_mm, (surface.uvs[u] - surface.uvs[vertex]).norm() * size / mm);
      ++neighbours;
    }
  }
  if (neighbours == 0) return tex;
  const double sigma_mm = sigma_px * mm_per_px / neighbours;
  const double reach_mm = 4 * sigma_mm;
  const double cx = surface.uvs[vertex].x() * size - 0.5, cy = surface.uvs[vertex].y() * size - 0.5;
  // Texels within reach (generously: the stretchiest neighbour direction, twice).
  const double reach_texels = 2 * reach_mm * texels_per_mm + 2;
  const int tx0 = std::max(0, int(cx - reach_texels)), tx1 = std::min(int(size) - 1, int(cx + reach_texels) + 1);
  const int ty0 = std::max(0, int(cy - reach_texels)), ty1 = std::min(int(size) - 1, int(cy + reach_texels) + 1);
  // Each texel's surface point: the triangles rasterised in texture space (uv is one-to-one).
  for (const auto& tri : surface.triangles) {
    Vec2 t[3];
    for (int k = 0; k < 3; ++k) t[k] = surface.uvs[tri[size_t(k)]] * double(size) - Vec2(0.5, 0.5);
    const double area = (t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x();
    if (std::abs(area) < 1e-12) continue;
    const int x0 = std::max(tx0, int(std::ceil(std::min({t[0].x(), t[1].x(), t[2].x()}))));
    const int x1 = std::min(tx1, int(std::floor(std::max({t[0].x(), t[1].x(), t[2].x()}))));
    const int y0 = std::max(ty0, int(std::ceil(std::min({t[0].y(), t[1].y(), t[2].y()}))));
    const int y1 = std::min(ty1, int(std::floor(std::max({t[0].y(), t[1].y(), t[2].y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Vec2 q(x, y);
        const double w1 = ((q - t[0]).x() * (t[2] - t[0]).y() - (q - t[0]).y() * (t[2] - t[0]).x()) / area;
        const double w2 = ((t[1] - t[0]).x() * (q - t[0]).y() - (t[1] - t[0]).y() * (q - t[0]).x()) / area;
        const double w0 = 1 - w1 - w2;
        if (w0 < -1e-9 || w1 < -1e-9 || w2 < -1e-9) continue;
        const Vec3 S = w0 * surface.positions[tri[0]] + w1 * surface.positions[tri[1]] + w2 * surface.positions[tri[2]];
        const double d2 = (S - X).squaredNorm();
        if (d2 > reach_mm * reach_mm) continue;
        const auto level = uint8_t(std::lround(255.0 * std::exp(-0.5 * d2 / (sigma_mm * sigma_mm))));
        uint8_t* px = &tex.pixels[4 * (size_t(y) * size + size_t(x))];
        px[0] = px[1] = px[2] = std::max(px[0], level);
      }
  }
  return tex;
}

VerifyCamera make_verify_camera(const Surface& surface, const Device& camera, const GlassFront& glass) {
  VerifyCamera c{camera, glass, {}};
  c.view = view_surface(surface, camera.intrinsics.width, camera.intrinsics.height, camera.pose.centre(),
                        [&](const Vec3& x, Vec2& p) { return project_through_glass(camera, glass, x, p); });
  return c;
}

VerifyMeasurement measure_verify_crosses(const std::vector<cv::Mat>& crosses, const cv::Mat& dark, const cv::Mat& white,
                                         const Surface& surface,
                                         const VerifyCamera& camera, const Calibration& calibration,
                                         const std::vector<uint32_t>& landmarks, const VerifyOptions& options) {
  const int w = camera.device.intrinsics.width, h = camera.device.intrinsics.height;
  if (crosses.size() != landmarks.size())
    throw Error("verify: " + std::to_string(crosses.size()) + " cross frames for " + std::to_string(landmarks.size()) +
                " landmarks");
  const auto check = [&](const cv::Mat& f) {
    if (f.type() != CV_8U || f.cols != w || f.rows != h)
      throw Error("verify: a camera frame is " + std::to_string(f.cols) + "x" + std::to_string(f.rows) +
                  " (8-bit grey expected), the camera's model is " + std::to_string(w) + "x" + std::to_string(h));
  };
  check(dark);
  check(white);
  for (const cv::Mat& f : crosses) check(f);
  cv::Mat range;  // what a fully lit pixel returns over the dark frame
  cv::subtract(white, dark, range, cv::noArray(), CV_32F);

  VerifyMeasurement out;
  const int r = options.search_radius_px;
  for (size_t k = 0; k < landmarks.size(); ++k) {
    const uint32_t v = landmarks[k];
    CrossResult c;
    c.vertex = v;
    if (v >= surface.vertex_count()) continue;
    cv::Mat diff;  // the share of the projector's full light each pixel gets
    cv::subtract(crosses[k], dark, diff, cv::noArray(), CV_32F);
    for (int y = 0; y < h; ++y) {
      float* d = diff.ptr<float>(y);
      const float* rg = range.ptr<float>(y);
      for (int x = 0; x < w; ++x)
        d[x] = rg[x] >= float(options.min_contrast_levels) ? d[x] / rg[x] : 0.0f;
    }
    const Vec3& X = surface.positions[v];
    Vec2 p_cal;
    if (!project_through_glass(camera.device, camera.glass, X, c.camera_expected) ||
        !project_with_model(calibration.projector, calibration.glass, calibration.model, X, p_cal)) {
      out.crosses.push_back(c);
      continue;
    }
    const int x0 = std::max(0, int(std::lround(c.camera_expected.x())) - r);
    const int y0 = std::max(0, int(std::lround(c.camera_expected.y())) - r);
    const int x1 = std::min(w - 1, int(std::lround(c.camera_expected.x())) + r);
    const int y1 = std::min(h - 1, int(std::lround(c.camera_expected.y())) + r);
    // The whole search window must be surface the camera sees (not its silhouette, where a
    // cross is cut off and its centroid moves).
    bool whole = x1 - x0 == 2 * r && y1 - y0 == 2 * r;
    double peak = 0;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        peak = std::max(peak, double(diff.at<float>(y, x)));
        whole = whole && camera.view.hit(x, y) && range.at<float>(y, x) >= float(options.min_contrast_levels);
      }
    if (!whole || peak < options.min_peak_share) {
      out.crosses.push_back(c);
      continue;
    }
    // Centroid of what stands above a fifth of the peak: the spot's symmetric core; the noise
    // floor around it adds nothing.
    const double floor_level = 0.2 * peak;
    double sw = 0, sx = 0, sy = 0;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double wgt = double(diff.at<float>(y, x)) - floor_level;
        if (wgt <= 0) continue;
        sw += wgt;
        sx += wgt * x;
        sy += wgt * y;
      }
    c.camera_seen = Vec2(sx / sw, sy / sw);
    Vec3 S;
    Vec2 p_seen;
    if (!surface_at(camera.view, c.camera_seen, S) ||
        !project_with_model(calibration.projector, calibration.glass, calibration.model, S, p_seen)) {
      out.crosses.push_back(c);
      continue;
    }
    c.found = true;
    c.error_mm = (S - X).norm();
    c.error_px = (p_seen - p_cal).norm();
    out.crosses.push_back(c);
    ++out.found;
    out.mean_px += c.error_px;
    out.mean_mm += c.error_mm;
    out.max_px = std::max(out.max_px, c.error_px);
    out.max_mm = std::max(out.max_mm, c.error_mm);
  }
  if (out.found == 0)
    throw Error("verify: no landmark cross was found in the camera image (is the projector on, the camera's model "
                "right, the pattern in view?)");
  out.mean_px /= out.found;
  out.mean_mm /= out.found;
  return out;
}

}  // namespace likeness::calib
