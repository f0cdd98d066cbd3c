#pragma once
// The projector's pose (and optionally its focal length and principal point) from projector
// pixel <-> surface point correspondences: RANSAC (OpenCV's solvePnPRansac on the apparent or
// raw surface points) for a start and the outliers, then Levenberg-Marquardt on every inlier
// under the chosen glass model (apparent surface by default, exact Snell on request).
// The lens distortion is FIXED at the intrinsics' value (from the intrinsics file, zero for a
// plain pinhole): one view of a small face fills the middle of the image at nearly one depth,
// where k1's r^3 term is almost a change of focal length and p1/p2 almost a shift of the principal
// point, so freeing them would trade one for the other against decode noise. The one-time
// intrinsics (calib/projector_intrinsics.h) measure it on boards that reach the image's corners.
#include <cstdint>
#include <string>
#include <vector>

#include "calib/correspondences.h"
#include "calib/refraction.h"

namespace likeness::calib {

struct SolveOptions {
  GlassModel model = GlassModel::Apparent;
  bool free_focal = false;
  bool free_centre = false;
  double ransac_threshold_px = 2.0;
  int ransac_sample = 2000;      // points RANSAC sees
  int refine_sample = 6000;      // points the LM sees (all when fewer); exact refraction: a third
  uint64_t seed = 1;
  const Pose* initial_pose = nullptr;  // skip RANSAC and start here (manual path, live edits)
};

struct SolveResult {
  Device projector;
  std::vector<double> residual_px;  // per correspondence, under the solved model
  std::vector<char> inlier;
  int inliers = 0;
  double rms_px = 0;         // over the inliers
  double median_px = 0;
  int iterations = 0;
};

// Throws likeness::Error for too few points (< 6), collinear points, or coplanar points with
// free intrinsics, and when RANSAC finds no pose.
SolveResult solve_projector(const std::vector<Correspondence>& points, const Intrinsics& intrinsics,
                            const GlassFront& glass, const SolveOptions& options = {});

// Residuals of a given projector under a glass model.
std::vector<double> reprojection_errors(const std::vector<Correspondence>& points, const Device& projector,
                                        const GlassFront& glass, GlassModel model);

// Refuses degenerate point sets with a reason (shared with the manual path).
void check_point_geometry(const std::vector<Vec3>& points, bool free_intrinsics);

}  // namespace likeness::calib
