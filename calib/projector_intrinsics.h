#pragma once
// One-time projector intrinsics per projector model (Moreno & Taubin, "Simple, accurate, and
// robust projector-camera calibration", 2012): for several poses of a printed checkerboard the
// camera finds the board's inner corners in its white-lit frame; the Gray-code sequence decoded
// on the board gives camera -> projector correspondences; a homography fitted to those around
// each corner (the board is a plane, so the map is a homography locally, whatever the camera's
// lens) carries the corner into projector pixels with sub-pixel accuracy; cv::calibrateCamera on
// the projector corners of all poses gives the projector's focal lengths, principal point and,
// on request, its distortion. The camera needs no calibration of its own.
#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "calib/checkerboard.h"
#include "calib/decoder.h"
#include "calib/geometry.h"
#include "calib/gray_code.h"

namespace likeness::calib {

struct CornerOptions {
  int window_px = 12;             // half-size of the camera window around a corner for its homography
  double min_valid_share = 0.5;   // of the window's pixels that must have decoded
  double homography_ransac_px = 1.0;  // projector pixels
  DecodeOptions decode;
};

// One board pose: the board's corners in the camera and in the projector.
struct BoardCorners {
  std::string name;                 // e.g. the folder it came from
  bool board_found = false;         // the camera found every inner corner
  std::vector<int> corner;          // board corner index (Checkerboard::corner) of each entry below
  std::vector<Vec2> camera;         // sub-pixel, in the white frame
  std::vector<Vec2> projector;      // through the local homography
  int corners_without_decode = 0;   // corners whose window had too few decoded pixels
  std::string problem;              // why the pose gives no corners, empty when it does
};

// Finds the board in frames[0] (the white frame), decodes the sequence and places each corner
// in the projector. A pose whose board is not found or whose decode fails is returned with
// `problem` set (the calibration drops it and says why); a wrong frame count throws.
BoardCorners locate_projector_corners(const std::vector<cv::Mat>& frames, const GrayCode& code,
                                      const Checkerboard& board, const CornerOptions& options = {},
                                      const std::string& name = "");

struct IntrinsicsOptions {
  bool solve_distortion = false;  // k1, k2 free (p1 p2 k3 zero, see the .cpp); otherwise the best pinhole
  int min_poses = 3;              // Zhang: fewer planar poses cannot fix fx, fy, cx, cy
  double min_corner_share = 0.8;  // a pose needs this share of the board's corners in the projector
  // Refuse when fx or fy is this uncertain (relative standard deviation), or cx, cy (share of the
  // image size). About twice what 8 to 12 well-tilted poses give a 12-degree long-throw lens on
  // the simulated bench (0.5% and 1.6%); a set of boards that all face the projector squarely is
  // 100 times beyond.
  double max_focal_std = 0.01;
  double max_centre_std = 0.03;
  double min_tilt_spread_deg = 10.0;  // largest angle between two poses' board normals
  double max_rms_px = 1.0;        // reprojection RMS of the projector corners
};

struct ProjectorIntrinsics {
  Intrinsics intrinsics;  // its distortion (OpenCV order k1 k2 p1 p2 k3) is zero unless solved
  double rms_px = 0;                   // reprojection RMS over every corner of every pose used
  double fx_std = 0, fy_std = 0, cx_std = 0, cy_std = 0;  // standard deviations, pixels
  double tilt_spread_deg = 0;
  int poses = 0;
  int corners = 0;
  std::vector<std::string> dropped;  // poses not used, each with its reason
};

// Throws likeness::Error with the reason when the poses cannot give trustworthy intrinsics:
// too few usable poses, boards that all face the projector the same way, uncertainty above the
// limits, or a reprojection RMS above max_rms_px.
ProjectorIntrinsics calibrate_projector_intrinsics(const std::vector<BoardCorners>& poses, const Checkerboard& board,
                                                   int width, int height, const IntrinsicsOptions& options = {});

// Largest displacement (pixels) the distortion causes anywhere on the image's border.
inline double max_distortion_displacement_px(const ProjectorIntrinsics& p) {
  return p.intrinsics.max_border_displacement_px();
}

}  // namespace likeness::calib
