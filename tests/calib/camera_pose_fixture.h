#pragma once
// The simulated rig's camera as the planted truth of the camera-pose tests: the landmarks it sees
// and where, clicks with noise, and how far a recovered camera is from it.
#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "calib/manual_solve.h"
#include "calib/refraction.h"
#include "calib/sim_rig.h"
#include "calib/surface_view.h"
#include "tests/calib/sim_fixture.h"

namespace likeness::calib::camera_pose_test {

using test::prototype_surface;

inline const SimRig& nominal_rig() {
  static const SimRig rig = make_sim_rig(SimSettings::preset("nominal"), prototype_surface());
  return rig;
}

inline SurfaceView view_of(const Device& cam, const GlassFront& glass) {
  return view_surface(prototype_surface(), cam.intrinsics.width, cam.intrinsics.height, cam.pose.centre(),
                      [&](const Vec3& x, Vec2& p) { return project_through_glass(cam, glass, x, p); });
}

inline const SurfaceView& true_camera_view() {
  static const SurfaceView view = view_of(nominal_rig().camera, nominal_rig().glass);
  return view;
}

// Where the true camera sees vertex x, when it sees it at all (not hidden behind the nose or
// the brow): the surface under the nearest pixel is within 0.5 mm of it.
inline bool seen_by_true_camera(const Vec3& x, Vec2& p) {
  const SimRig& rig = nominal_rig();
  if (!project_through_glass(rig.camera, rig.glass, x, p) || !rig.camera.intrinsics.contains(p)) return false;
  const SurfaceView& v = true_camera_view();
  const int px = int(std::lround(p.x())), py = int(std::lround(p.y()));
  return v.hit(px, py) && (v.point[v.index(px, py)] - x).norm() < 0.5;
}

inline std::vector<Landmark> true_clicks() {
  std::vector<Landmark> clicks;
  for (uint32_t vertex : prototype_landmark_vertices()) {
    Vec2 p;
    if (seen_by_true_camera(prototype_surface().positions[vertex], p)) clicks.push_back({vertex, p});
  }
  return clicks;
}

// Click error of `rms_px` (the length of the error, RMS over clicks): sigma rms / sqrt 2 per axis.
inline std::vector<Landmark> noisy(std::vector<Landmark> clicks, double rms_px, uint64_t seed) {
  cv::RNG rng(seed);
  for (Landmark& l : clicks)
    l.projector += Vec2(rng.gaussian(rms_px / std::sqrt(2.0)), rng.gaussian(rms_px / std::sqrt(2.0)));
  return clicks;
}

struct PoseError {
  double vertex_mean_px = 0, vertex_max_px = 0;  // recovered vs true camera, every vertex it sees
  double position_mm = 0, rotation_deg = 0;
};

inline PoseError pose_error(const Device& recovered) {
  const SimRig& rig = nominal_rig();
  PoseError e;
  int n = 0;
  for (const Vec3& x : prototype_surface().positions) {
    Vec2 truth, got;
    if (!seen_by_true_camera(x, truth) || !project_through_glass(recovered, rig.glass, x, got)) continue;
    const double d = (got - truth).norm();
    e.vertex_mean_px += d;
    e.vertex_max_px = std::max(e.vertex_max_px, d);
    ++n;
  }
  e.vertex_mean_px /= std::max(n, 1);
  e.position_mm = (recovered.pose.centre() - rig.camera.pose.centre()).norm();
  const Mat3 d = recovered.pose.rotation * rig.camera.pose.rotation.transpose();
  e.rotation_deg = std::acos(std::clamp(0.5 * (d.trace() - 1.0), -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
  return e;
}

}  // namespace likeness::calib::camera_pose_test
