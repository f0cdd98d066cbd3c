#include "calib/sim_rig_engine.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "avatar/common/error.h"
#include "engine/camera_view_pass.h"

namespace likeness::calib {
namespace {

struct VertexInDevice {
  Vec2 pixel = Vec2::Zero();
  bool ok = false;
};

std::vector<VertexInDevice> project_vertices(const Surface& surface, const Device& device, const GlassFront& glass) {
  std::vector<VertexInDevice> out(surface.vertex_count());
  for (size_t v = 0; v < out.size(); ++v) out[v].ok = project_through_glass(device, glass, surface.positions[v], out[v].pixel);
  return out;
}

// The engine rasterises pinhole devices only (engine/ knows nothing of lenses). A distorted
// projector is handed over as the pinhole with its focal lengths whose image covers the ideal
// (undistorted) field of the whole distorted image, 2 px beyond; its pixels are carried through
// the lens on the CPU afterwards (pinhole pixel -> ideal normalised -> distort -> pixel). The
// shadow map is as good in that pinhole image as in any other of the same scale.
Intrinsics pinhole_cover(const Intrinsics& lens) {
  if (!lens.distorted()) return lens;
  // The lens is one-to-one (check_distortion), so the field's extremes lie on the image's border.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  const int steps = 256;
  for (int side = 0; side < 4; ++side)
    for (int s = 0; s <= steps; ++s) {
      const double t = double(s) / steps;
      const double px = side < 2 ? -0.5 + t * lens.width : (side == 2 ? -0.5 : lens.width - 0.5);
      const double py = side < 2 ? (side == 0 ? -0.5 : lens.height - 0.5) : -0.5 + t * lens.height;
      const Vec2 ideal = lens.to_normalised(Vec2(px, py));
      x0 = std::min(x0, ideal.x());
      x1 = std::max(x1, ideal.x());
      y0 = std::min(y0, ideal.y());
      y1 = std::max(y1, ideal.y());
    }
  constexpr double kMargin = 2.0;  // pixels
  Intrinsics pin;
  pin.fx = lens.fx;
  pin.fy = lens.fy;
  pin.cx = kMargin - 0.5 - lens.fx * x0;  // x0 lands kMargin inside the left edge
  pin.cy = kMargin - 0.5 - lens.fy * y0;
  pin.width = int(std::ceil(lens.fx * (x1 - x0) + 2 * kMargin));
  pin.height = int(std::ceil(lens.fy * (y1 - y0) + 2 * kMargin));
  return pin;
}

}  // namespace

SimCapture simulate_geometry_engine(engine::Context& context, const SimRig& rig, const Surface& surface) {
  const Device& cam = rig.camera;
  const Device& lens = rig.projector;
  const Device proj{pinhole_cover(lens.intrinsics), lens.pose};  // what the engine rasterises
  const Vec3 cam_centre = cam.pose.centre(), proj_centre = proj.pose.centre();
  const auto in_camera = project_vertices(surface, cam, rig.glass);
  const auto in_projector = project_vertices(surface, proj, rig.glass);

  std::vector<engine::CameraViewCorner> camera_corners, projector_corners;
  camera_corners.reserve(surface.triangles.size() * 3);
  projector_corners.reserve(surface.triangles.size() * 3);
  for (size_t t = 0; t < surface.triangles.size(); ++t) {
    const auto& tri = surface.triangles[t];
    const Vec3 nrm = (surface.positions[tri[1]] - surface.positions[tri[0]])
                         .cross(surface.positions[tri[2]] - surface.positions[tri[0]]).normalized();
    engine::CameraViewCorner c[3];
    bool camera_sees = true, projector_sees = true;
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = tri[size_t(k)];
      const Vec3& X = surface.positions[v];
      camera_sees = camera_sees && in_camera[v].ok;
      projector_sees = projector_sees && in_projector[v].ok;
      // The same shading as the CPU path (calib/sim_rig.cpp), evaluated at the corner.
      const Vec3 light = (entry_point(rig.glass, proj_centre, X) - X).normalized();
      auto& o = c[k];
      o.camera_x = float(in_camera[v].pixel.x());
      o.camera_y = float(in_camera[v].pixel.y());
      o.camera_distance = float((X - cam_centre).norm());
      o.projector_x = float(in_projector[v].pixel.x());
      o.projector_y = float(in_projector[v].pixel.y());
      o.projector_distance = float((X - proj_centre).norm());
      o.shade = float(0.35 + 0.65 * std::abs(nrm.dot(light)));
      o.projector_ok = in_projector[v].ok ? 1.0f : 0.0f;
      o.x = float(X.x());
      o.y = float(X.y());
      o.z = float(X.z());
      o.u = float(surface.uvs[v].x());
      o.v = float(surface.uvs[v].y());
      o.triangle = float(t);
      o.projector_w = float(proj.pose.to_device(apparent_point(rig.glass, X)).z());
    }
    if (camera_sees) camera_corners.insert(camera_corners.end(), c, c + 3);
    if (projector_sees) projector_corners.insert(projector_corners.end(), c, c + 3);
  }

  engine::CameraViewScene scene;
  scene.camera_width = uint32_t(cam.intrinsics.width);
  scene.camera_height = uint32_t(cam.intrinsics.height);
  scene.projector_width = uint32_t(proj.intrinsics.width);
  scene.projector_height = uint32_t(proj.intrinsics.height);
  scene.camera_corners = camera_corners;
  scene.projector_corners = projector_corners;
  scene.shadow_tolerance = 1.0f;  // mm, the CPU path's
  engine::CameraViewImages images;
  try {
    images = engine::render_camera_view(context, scene);
  } catch (const std::invalid_argument& e) {
    throw Error(std::string("simulate (engine renderer): ") + e.what());
  }

  SimCapture cap;
  const int w = cam.intrinsics.width, h = cam.intrinsics.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cap.true_projector = cv::Mat(h, w, CV_32FC2, cv::Scalar(nan, nan));
  cap.lit = cv::Mat::zeros(h, w, CV_8U);
  cap.shade = cv::Mat::zeros(h, w, CV_32F);
  SurfaceView& view = cap.camera_view;
  view.width = w;
  view.height = h;
  const size_t n = size_t(w) * size_t(h);
  view.triangle.assign(n, -1);
  view.point.assign(n, Vec3::Zero());
  view.uv.assign(n, Vec2::Zero());
  view.distance.assign(n, std::numeric_limits<double>::infinity());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = view.index(x, y);
      const float* s = &images.surface[4 * i];
      if (s[3] < 0) continue;
      view.triangle[i] = int32_t(std::lround(s[3]));
      view.point[i] = Vec3(s[0], s[1], s[2]);
      view.uv[i] = Vec2(images.texture[4 * i], images.texture[4 * i + 1]);
      view.distance[i] = (view.point[i] - cam_centre).norm();
      const float* l = &images.lighting[4 * i];
      if (l[3] < 0.5f) continue;
      Vec2 p(l[0], l[1]);
      if (lens.intrinsics.distorted()) {
        // Lit in the pinhole cover; through the lens it may still fall outside the real image.
        const Vec2 ideal((p.x() - proj.intrinsics.cx) / proj.intrinsics.fx, (p.y() - proj.intrinsics.cy) / proj.intrinsics.fy);
        if (!lens.intrinsics.in_field(ideal)) continue;
        p = lens.intrinsics.to_pixel(ideal);
        if (!lens.intrinsics.contains(p)) continue;
      }
      cap.true_projector.at<cv::Vec2f>(y, x) = cv::Vec2f(float(p.x()), float(p.y()));
      cap.lit.at<uint8_t>(y, x) = 255;
      cap.shade.at<float>(y, x) = l[2];
    }
  return cap;
}

GeometryRenderer engine_geometry(engine::Context& context) {
  return [&context](const SimRig& rig, const Surface& surface) { return simulate_geometry_engine(context, rig, surface); };
}

SimRenderer parse_sim_renderer(const std::string& name) {
  if (name == "cpu") return SimRenderer::Cpu;
  if (name == "engine") return SimRenderer::Engine;
  throw Error("unknown renderer '" + name + "' (cpu, engine)");
}

}  // namespace likeness::calib
