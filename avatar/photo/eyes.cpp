#include "avatar/photo/eyes.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"
#include "avatar/photo/texture_synthesis.h"

namespace likeness::photo {
namespace {

constexpr double kEyeballPerIris = 12.0 / 5.85;

cv::Vec3b mean_colour(const cv::Mat& image, const cv::Mat& mask, cv::Vec3b fallback) {
  if (cv::countNonZero(mask) == 0) return fallback;
  const cv::Scalar m = cv::mean(image, mask);
  return cv::Vec3b(cv::saturate_cast<uint8_t>(m[0]), cv::saturate_cast<uint8_t>(m[1]), cv::saturate_cast<uint8_t>(m[2]));
}

Eyeball build_one(const cv::Mat& photo, const mesh::Mesh& fitted, const PhotoFrame& frame, const std::string& side,
                  unsigned seed, std::vector<std::string>& warnings, EyeDiagnostics& diag) {
  const auto& lids = fitted.vertex_sets.at(side + "_eye");
  std::vector<cv::Point2f> polygon;
  float deepest = 1e30f;
  for (uint32_t v : lids) {
    polygon.emplace_back(fitted.uvs[v].x * float(frame.width), fitted.uvs[v].y * float(frame.height));
    deepest = std::min(deepest, fitted.positions[v].z);
  }
  const cv::Rect2f bounds = cv::boundingRect(polygon);
  const double eye_width = std::max(double(bounds.width), 4.0);
  // The search region: the opening's box grown by a quarter of the eye's width each way.
  const int pad = int(std::ceil(0.25 * eye_width));
  cv::Rect roi(int(std::floor(bounds.x)) - pad, int(std::floor(bounds.y)) - pad, int(std::ceil(bounds.width)) + 2 * pad,
               int(std::ceil(bounds.height)) + 2 * pad);
  roi &= cv::Rect(0, 0, photo.cols, photo.rows);
  if (roi.width < 8 || roi.height < 4) throw Error("the " + side + " eye region is too small or outside the photo");
  cv::Mat grey;
  cv::cvtColor(photo(roi), grey, cv::COLOR_BGR2GRAY);
  cv::Mat opening = cv::Mat::zeros(roi.size(), CV_8UC1);
  std::vector<cv::Point> local;
  for (const auto& p : polygon) local.emplace_back(int(std::lround(p.x - float(roi.x))), int(std::lround(p.y - float(roi.y))));
  cv::fillPoly(opening, std::vector<std::vector<cv::Point>>{local}, cv::Scalar(255));
  // The lid margins (lashes) are strong edges too: only the inside votes.
  cv::Mat inside;
  cv::erode(opening, inside, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3)));

  Circle iris;
  bool found = cv::countNonZero(inside) >= 8;
  if (found) {
    iris = find_iris(grey, std::max(1.5, 0.14 * eye_width), std::max(2.5, 0.32 * eye_width), inside);
    found = cv::pointPolygonTest(local, cv::Point2f(float(iris.x), float(iris.y)), false) >= 0;
  }
  if (!found) {
    const cv::Moments m = cv::moments(opening, true);
    iris.x = m.m00 > 0 ? m.m10 / m.m00 : 0.5 * roi.width;
    iris.y = m.m00 > 0 ? m.m01 / m.m00 : 0.5 * roi.height;
    iris.radius = 0.2 * eye_width;
    warnings.push_back("no iris found in the " + side + " eye: it is assumed at the opening's centre");
  }
  const double cx = iris.x + roi.x, cy = iris.y + roi.y;  // photo pixels
  double radius = kEyeballPerIris * iris.radius;
  for (const auto& p : polygon) radius = std::max(radius, std::hypot(double(p.x) - cx, double(p.y) - cy) + 1.0);

  const int n = std::clamp(int(std::ceil(2.0 * radius)), 32, 64);
  cv::Mat map_x(n, n, CV_32F), map_y(n, n, CV_32F);
  cv::Mat in_disc = cv::Mat::zeros(n, n, CV_8UC1), in_iris = cv::Mat::zeros(n, n, CV_8UC1);
  cv::Mat visible = cv::Mat::zeros(n, n, CV_8UC1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = ((i + 0.5) / n * 2.0 - 1.0) * radius, y = ((j + 0.5) / n * 2.0 - 1.0) * radius;
      map_x.at<float>(j, i) = float(cx + x);
      map_y.at<float>(j, i) = float(cy + y);
      const bool disc = x * x + y * y < radius * radius;
      in_disc.at<uint8_t>(j, i) = disc ? 255 : 0;
      in_iris.at<uint8_t>(j, i) = x * x + y * y < iris.radius * iris.radius ? 255 : 0;
      const int lx = int(std::lround(cx + x)) - roi.x, ly = int(std::lround(cy + y)) - roi.y;
      const bool seen = lx >= 0 && ly >= 0 && lx < roi.width && ly < roi.height && inside.at<uint8_t>(ly, lx) != 0;
      visible.at<uint8_t>(j, i) = disc && seen ? 255 : 0;
    }
  cv::Mat texture;
  cv::remap(photo, texture, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::Mat sclera_mask = in_disc & ~in_iris;
  const cv::Mat iris_seen = visible & in_iris, sclera_seen = visible & sclera_mask;
  const cv::Mat iris_fill = in_iris & ~visible, sclera_fill = sclera_mask & ~visible;
  diag.synthesized_texels = cv::countNonZero(iris_fill) + cv::countNonZero(sclera_fill);
  const cv::Vec3b sclera_mean = mean_colour(texture, sclera_seen, cv::Vec3b(215, 220, 225));
  const cv::Vec3b iris_mean = mean_colour(texture, iris_seen, cv::Vec3b(60, 70, 90));
  texture.setTo(cv::Scalar(sclera_mean), ~in_disc);  // never seen; keeps the rim's filtering clean
  SynthesisSettings settings;
  // An iris is 15-30 texels across: a 7-wide window would find few sources (5, then 3, below).
  settings.seed = seed;
  cv::Mat known = visible.clone();
  const auto complete = [&](const cv::Mat& fill, const cv::Mat& source, cv::Vec3b fallback, const char* part) {
    // A small eye may hold no whole 5 x 5 window of sclera: try 3 x 3 before giving up.
    for (int window : {5, 3}) {
      settings.window = window;
      try {
        synthesize_texture(texture, known, fill, source, settings);
        known |= fill;
        return;
      } catch (const Error&) {
      }
    }
    texture.setTo(cv::Scalar(fallback), fill);
    warnings.push_back(std::string("too little of the ") + side + " eye's " + part +
                       " is visible to synthesise from: filled with its mean colour");
    known |= fill;
  };
  complete(iris_fill, iris_seen, iris_mean, "iris");
  complete(sclera_fill, sclera_seen, sclera_mean, "sclera");

  Eyeball eye;
  const Eigen::RowVector2d centre = frame.to_avatar(Eigen::RowVector2d(cx, cy));
  eye.radius = radius * frame.cm_per_pixel;
  eye.iris_radius = iris.radius * frame.cm_per_pixel;
  eye.centre = Eigen::Vector3d(centre.x(), centre.y(), double(deepest) - 0.02 - eye.radius);
  cv::Mat rgba;
  cv::cvtColor(texture, rgba, cv::COLOR_BGR2RGBA);
  eye.texture.width = eye.texture.height = uint32_t(n);
  eye.texture.pixels.assign(rgba.datastart, rgba.dataend);
  diag.iris = Circle{cx, cy, iris.radius, iris.score};
  diag.eyeball_radius_px = radius;
  return eye;
}

}  // namespace

std::array<Eyeball, 2> build_eyeballs(const cv::Mat& photo_bgr, const mesh::Mesh& fitted, const PhotoFrame& frame,
                                      unsigned seed, std::vector<std::string>& warnings,
                                      std::array<EyeDiagnostics, 2>* diagnostics) {
  if (!fitted.vertex_sets.count("right_eye") || !fitted.vertex_sets.count("left_eye"))
    throw Error("the fitted face has no eye contours");
  std::array<EyeDiagnostics, 2> local;
  std::array<EyeDiagnostics, 2>& diag = diagnostics ? *diagnostics : local;
  return {build_one(photo_bgr, fitted, frame, "right", seed, warnings, diag[0]),
          build_one(photo_bgr, fitted, frame, "left", seed + 1, warnings, diag[1])};
}

}  // namespace likeness::photo
