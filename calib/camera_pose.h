#pragma once
// The camera's own model relative to the glass block, for the automatic path (`calib capture`)
// and `calib verify --camera`: the installer clicks landmarks of the surface on the face as one
// camera frame shows it, and the camera's pose (and focal length and centre when its intrinsics
// are not known) is solved from those clicks through the glass. The same solve as the manual
// projector path (calib/manual_solve.h) with the camera in the projector's place; the result is
// written as a calibration file whose "projector" entry is the camera, which is what
// `--camera-model` reads.
#include <string>
#include <vector>

#include "calib/calibration_file.h"
#include "calib/manual_solve.h"
#include "calib/surface_view.h"

namespace likeness::calib {

struct CameraPoseOptions {
  // The capture and verify paths see through the glass with the exact refraction
  // (project_through_glass), so the camera is solved under the same model by default.
  GlassModel model = GlassModel::Exact;
  bool free_focal = false;
  bool free_centre = false;
  double accept_rms_px = 1.0;
  int min_landmarks = 6;  // 8 when focal length or centre are free (they need the extra clicks)
};

struct CameraPoseSolve {
  ManualSolve solve;  // solve.projector is the camera
  std::vector<Landmark> landmarks;
  GlassModel model = GlassModel::Exact;  // the solve's, recorded in the file
};

// `intrinsics` carry the frame's size (the clicked image's) and the known or guessed focal length
// and centre. Throws likeness::Error naming the cause when the frame is not the intrinsics' size,
// a click lies outside the frame, there are too few clicks, the clicks are degenerate (collinear,
// or coplanar with free intrinsics), or the fit's RMS is above options.accept_rms_px (the
// residuals are in the message, the worst landmark named).
CameraPoseSolve solve_camera_pose(const Surface& surface, const std::vector<Landmark>& clicks, int frame_width,
                                  int frame_height, const Intrinsics& intrinsics, const GlassFront& glass,
                                  const CameraPoseOptions& options = {});

// A guess from a focal length alone: the centre in the middle of the frame.
Intrinsics intrinsics_from_focal(int width, int height, double focal_px);

// The calibration file `--camera-model` reads (method "camera-pose", the clicks kept as
// correspondences with the camera pixel in both pixel slots).
Calibration camera_calibration(const Surface& surface, const CameraPoseSolve& pose, const GlassFront& glass,
                               const std::string& camera_name);

// What the camera of a `--camera-model` file sees of the surface, per pixel (the capture path's
// camera view), exactly refracted as the file's glass says.
SurfaceView camera_view_of(const Surface& surface, const Calibration& camera_model);

}  // namespace likeness::calib
