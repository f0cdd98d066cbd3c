#include "calib/sim_rig_engine.h"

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

}  // namespace

SimCapture simulate_geometry_engine(engine::Context& context, const SimRig& rig, const Surface& surface) {
  const Device& cam = rig.camera;
  const Device& proj = rig.projector;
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
      cap.true_projector.at<cv::Vec2f>(y, x) = cv::Vec2f(l[0], l[1]);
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
