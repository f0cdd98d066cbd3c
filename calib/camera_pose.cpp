#include "calib/camera_pose.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "avatar/common/error.h"
#include "calib/refraction.h"

namespace likeness::calib {

Intrinsics intrinsics_from_focal(int width, int height, double focal_px) {
  if (!(focal_px > 0) || !std::isfinite(focal_px))
    throw Error("the focal length guess must be a positive number of pixels, not " + std::to_string(focal_px));
  Intrinsics in;
  in.width = width;
  in.height = height;
  in.fx = in.fy = focal_px;
  // Pixel centres are integers (OpenCV), so the middle of a W-wide frame is (W - 1) / 2.
  in.cx = 0.5 * width - 0.5;
  in.cy = 0.5 * height - 0.5;
  return in;
}

CameraPoseSolve solve_camera_pose(const Surface& surface, const std::vector<Landmark>& clicks, int frame_width,
                                  int frame_height, const Intrinsics& intrinsics, const GlassFront& glass,
                                  const CameraPoseOptions& options) {
  if (frame_width != intrinsics.width || frame_height != intrinsics.height)
    throw Error("the camera frame is " + std::to_string(frame_width) + "x" + std::to_string(frame_height) +
                " but the camera intrinsics are for " + std::to_string(intrinsics.width) + "x" +
                std::to_string(intrinsics.height) + ": give the frame the intrinsics were measured at");
  const bool free_intrinsics = options.free_focal || options.free_centre;
  const int need = free_intrinsics ? std::max(options.min_landmarks, 8) : options.min_landmarks;
  if (int(clicks.size()) < need)
    throw Error("too few landmarks: " + std::to_string(clicks.size()) + " clicked, the camera's pose needs at least " +
                std::to_string(need) + (free_intrinsics ? " when its focal length or centre are solved too" : ""));
  for (const Landmark& l : clicks)
    if (!intrinsics.contains(l.projector)) {
      char text[200];
      std::snprintf(text, sizeof text, "landmark %u is clicked at (%.1f, %.1f), outside the %dx%d camera frame", l.vertex,
                    l.projector.x(), l.projector.y(), frame_width, frame_height);
      throw Error(text);
    }
  ManualOptions mo;
  mo.model = options.model;
  mo.free_focal = options.free_focal;
  mo.free_centre = options.free_centre;
  mo.accept_rms_px = options.accept_rms_px;
  CameraPoseSolve r;
  r.landmarks = clicks;
  r.model = options.model;
  r.solve = solve_manual(surface, clicks, intrinsics, glass, mo);  // too few / degenerate: its Error
  if (!r.solve.acceptable) {
    const auto worst = std::max_element(r.solve.residual_px.begin(), r.solve.residual_px.end());
    const size_t i = size_t(worst - r.solve.residual_px.begin());
    char text[200];
    std::snprintf(text, sizeof text, " (the worst: landmark %u, %.2f px)", clicks[i].vertex, *worst);
    throw Error("camera pose not accepted: " + r.solve.reason + text);
  }
  return r;
}

Calibration camera_calibration(const Surface& surface, const CameraPoseSolve& pose, const GlassFront& glass,
                               const std::string& camera_name) {
  Calibration c;
  c.projector_name = camera_name;
  c.projector = pose.solve.projector;
  c.glass = glass;
  c.model = pose.model;
  c.surface_hash = surface.hash;
  c.surface_source = surface.source;
  c.block_size = surface.block_size;
  for (const Landmark& l : pose.landmarks)
    c.correspondences.push_back({l.projector, l.projector, surface.positions[l.vertex]});
  const int n = int(pose.landmarks.size());
  c.stats = {"camera-pose", pose.solve.rms_px, n, n, 0.0, "good", {}};
  return c;
}

SurfaceView camera_view_of(const Surface& surface, const Calibration& camera_model) {
  const Device& cam = camera_model.projector;
  const GlassFront& glass = camera_model.glass;
  return view_surface(surface, cam.intrinsics.width, cam.intrinsics.height, cam.pose.centre(),
                      [&](const Vec3& x, Vec2& p) { return project_through_glass(cam, glass, x, p); });
}

}  // namespace likeness::calib
