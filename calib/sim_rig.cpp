#include "calib/sim_rig.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"

namespace likeness::calib {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPatternUpsample = 4;  // projector pixels become 4x4 blocks: sharp pixel edges under bilinear sampling

Vec3 face_centre(const Surface& surface) {
  Vec3 lo = surface.positions[0], hi = lo;
  for (const auto& p : surface.positions) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  return 0.5 * (lo + hi);
}

double face_height(const Surface& surface) {
  double lo = surface.positions[0].y(), hi = lo;
  for (const auto& p : surface.positions) { lo = std::min(lo, p.y()); hi = std::max(hi, p.y()); }
  return hi - lo;
}

// A device at `distance` from `target`, its axis at `incidence` to the block normal, turned by
// `azimuth` about it; its image fits the face's height `fill` times.
Device place(int w, int h, double distance, double incidence_deg, double azimuth_deg, double fill, double offset_y,
             const Vec3& target, double height_mm) {
  const double inc = incidence_deg * kPi / 180, az = azimuth_deg * kPi / 180;
  const Vec3 dir(std::sin(inc) * std::cos(az), std::sin(inc) * std::sin(az), std::cos(inc));
  Device d;
  d.pose = Pose::look_at(target + distance * dir, target, Vec3::UnitY());
  const double f = fill * h * distance / height_mm;
  d.intrinsics = {w, h, f, f, 0.5 * w - 0.5 + 0.01 * w, 0.5 * h - 0.5 + offset_y * h};
  return d;
}

}  // namespace

SimSettings SimSettings::preset(const std::string& name) {
  SimSettings s;
  if (name == "nominal") return s;
  if (name == "harsh") { s.noise_levels = 5.0; s.blur_px = 1.5; return s; }
  if (name == "very-harsh") { s.noise_levels = 8.0; s.blur_px = 2.5; return s; }
  if (name == "noise-free") { s.noise_levels = 0.0; s.blur_px = 0.0; return s; }
  throw Error("unknown simulation preset '" + name + "' (nominal, harsh, very-harsh, noise-free)");
}

std::array<double, 5> parse_distortion(const std::string& text) {
  if (text == "barrel") return {-0.45, 0.15, 0, 0, 0};
  // getline yields no empty last item for a trailing comma: refused here, as an empty item is.
  if (text.empty() || text.back() == ',')
    throw Error("distortion '" + text + "' is not k1,k2,p1,p2[,k3] (numbers) or 'barrel'");
  std::array<double, 5> k{};
  std::stringstream in(text);
  std::string item;
  int n = 0;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (n >= 5 || item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(v))
      throw Error("distortion '" + text + "' is not k1,k2,p1,p2[,k3] (numbers) or 'barrel'");
    k[size_t(n++)] = v;
  }
  if (n != 4 && n != 5) throw Error("distortion '" + text + "' is not k1,k2,p1,p2[,k3] (numbers) or 'barrel'");
  return k;
}

SimRig make_sim_rig(const SimSettings& settings, const Surface& surface) {
  const Vec3 target = face_centre(surface);
  const double height = face_height(surface);
  SimRig rig;
  rig.glass.index = settings.glass_index;
  rig.projector = place(settings.projector_width, settings.projector_height, settings.projector_distance_mm,
                        settings.incidence_deg, 15.0, 0.85, 0.05, target, height);
  rig.projector.intrinsics.distortion = settings.projector_distortion;
  if (const std::string why = check_distortion(rig.projector.intrinsics); !why.empty())
    throw Error("simulated rig: " + why);
  rig.camera = place(settings.camera_width, settings.camera_height, settings.camera_distance_mm,
                     settings.camera_incidence_deg, 200.0, 0.8, 0.0, target, height);
  return rig;
}

SimCapture simulate_geometry(const SimRig& rig, const Surface& surface) {
  SimCapture cap;
  const auto& cam = rig.camera;
  const auto& proj = rig.projector;
  cap.camera_view = view_surface(surface, cam.intrinsics.width, cam.intrinsics.height, cam.pose.centre(),
                                 [&](const Vec3& x, Vec2& px) { return project_through_glass(cam, rig.glass, x, px); });
  const SurfaceView proj_view =
      view_surface(surface, proj.intrinsics.width, proj.intrinsics.height, proj.pose.centre(),
                   [&](const Vec3& x, Vec2& px) { return project_through_glass(proj, rig.glass, x, px); });

  const int w = cam.intrinsics.width, h = cam.intrinsics.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cap.true_projector = cv::Mat(h, w, CV_32FC2, cv::Scalar(nan, nan));
  cap.lit = cv::Mat::zeros(h, w, CV_8U);
  cv::Mat shade = cv::Mat::zeros(h, w, CV_32F);
  const Vec3 proj_centre = proj.pose.centre();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = cap.camera_view.index(x, y);
      if (cap.camera_view.triangle[i] < 0) continue;
      const Vec3& X = cap.camera_view.point[i];
      Vec2 p;
      if (!project_through_glass(proj, rig.glass, X, p) || !proj.intrinsics.contains(p)) continue;
      // Shadow test: the projector's nearest surface point along that pixel must be this one.
      const int px = int(std::lround(p.x())), py = int(std::lround(p.y()));
      const size_t j = proj_view.index(std::clamp(px, 0, proj_view.width - 1), std::clamp(py, 0, proj_view.height - 1));
      if (proj_view.triangle[j] < 0) continue;
      if ((X - proj_centre).norm() > proj_view.distance[j] + 1.0) continue;
      const auto& tri = surface.triangles[size_t(cap.camera_view.triangle[i])];
      const Vec3 nrm = (surface.positions[tri[1]] - surface.positions[tri[0]])
                           .cross(surface.positions[tri[2]] - surface.positions[tri[0]]).normalized();
      const Vec3 light = (entry_point(rig.glass, proj_centre, X) - X).normalized();
      cap.true_projector.at<cv::Vec2f>(y, x) = cv::Vec2f(float(p.x()), float(p.y()));
      cap.lit.at<uint8_t>(y, x) = 255;
      // Engraved micro-cracks scatter in all directions; a cosine term still darkens flanks.
      shade.at<float>(y, x) = float(0.35 + 0.65 * std::abs(nrm.dot(light)));
    }
  }
  cap.shade = shade;
  return cap;
}

SimCapture simulate_capture(const SimSettings& settings, const SimRig& rig, const Surface& surface,
                            const GrayCode& code, const GeometryRenderer& geometry) {
  if (code.width != rig.projector.intrinsics.width || code.height != rig.projector.intrinsics.height)
    throw Error("simulate: the Gray code is not for this projector's resolution");
  SimCapture cap = geometry ? geometry(rig, surface) : simulate_geometry(rig, surface);
  cv::RNG rng(settings.seed);
  cap.frames.reserve(size_t(code.frame_count()));
  for (int i = 0; i < code.frame_count(); ++i) cap.frames.push_back(render_camera_frame(settings, cap, code.frame(i), rng));
  return cap;
}

cv::Mat render_camera_frame(const SimSettings& settings, const SimCapture& geometry, const cv::Mat& projector_frame,
                            cv::RNG& rng) {
  CV_Assert(projector_frame.type() == CV_8U);
  // Projector light: gamma and black level, sampled through the cam -> projector map.
  cv::Mat lut(1, 256, CV_32F);
  for (int v = 0; v < 256; ++v)
    lut.at<float>(v) = float(settings.projector_black + (1.0 - settings.projector_black) * std::pow(v / 255.0, settings.gamma));
  cv::Mat big, light;
  cv::resize(projector_frame, big, cv::Size(), kPatternUpsample, kPatternUpsample, cv::INTER_NEAREST);
  cv::Mat big_f(big.size(), CV_32F);
  for (int y = 0; y < big.rows; ++y) {
    const auto* in = big.ptr<uint8_t>(y);
    auto* out = big_f.ptr<float>(y);
    for (int x = 0; x < big.cols; ++x) out[x] = lut.at<float>(in[x]);
  }
  // Continuous projector coordinate u (pixel centres at integers) -> upsampled k*u + (k-1)/2.
  const float scale = float(kPatternUpsample), offset = 0.5f * float(kPatternUpsample - 1);
  cv::Mat map(geometry.true_projector.size(), CV_32FC2);
  for (int y = 0; y < map.rows; ++y) {
    const auto* in = geometry.true_projector.ptr<cv::Vec2f>(y);
    auto* out = map.ptr<cv::Vec2f>(y);
    for (int x = 0; x < map.cols; ++x)
      out[x] = std::isnan(in[x][0]) ? cv::Vec2f(-10.f, -10.f) : cv::Vec2f(in[x][0] * scale + offset, in[x][1] * scale + offset);
  }
  cv::remap(big_f, light, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat radiance = light.mul(geometry.shade) * settings.white_levels + settings.ambient_levels;
  if (settings.blur_px > 0) cv::GaussianBlur(radiance, radiance, cv::Size(), settings.blur_px);
  if (settings.noise_levels > 0) {
    cv::Mat noise(radiance.size(), CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, settings.noise_levels);
    radiance += noise;
  }
  cv::Mat out;
  radiance.convertTo(out, CV_8U);  // rounds and saturates like a sensor's 8-bit output
  return out;
}

}  // namespace likeness::calib
