#pragma once
// The automatic path after the capture: decode the camera's Gray-code frames, make projector
// pixel <-> surface point correspondences through the camera's view of the surface, solve the
// projector, grade the result, and write the calibration the way `calib simulate --out` writes
// its own (calibration.json, warp.warp, residuals.png, coverage.png). The same steps as
// calib/simulate.cpp's loop, without the truth a real rig does not have.
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "calib/calibration_file.h"
#include "calib/decoder.h"
#include "calib/gray_code.h"
#include "calib/pose_solver.h"
#include "calib/quality.h"
#include "calib/surface.h"
#include "calib/surface_view.h"

namespace likeness::ui {

struct CaptureSolve {
  calib::DecodeResult decode;
  std::vector<calib::Correspondence> correspondences;  // every 2nd valid camera pixel: the solve's input
  calib::SolveResult solve;
  calib::Quality quality;
  double decode_valid_share = 0;  // valid / lit camera pixels
  double uncertain_lsb_share = 0;
};

// `frames`: the camera's grey frames in GrayCode frame order. `camera_view`: the surface as the
// camera sees it (its model and pose relative to the block). Throws likeness::Error for a
// capture the decoder refuses (projector off, overexposed, wrong frame count), a camera view of
// another size than the frames, or a solve that finds no pose.
CaptureSolve solve_capture(const std::vector<cv::Mat>& frames, const calib::GrayCode& code,
                           const calib::SurfaceView& camera_view, const calib::Intrinsics& intrinsics,
                           const calib::GlassFront& glass, const calib::SolveOptions& options);

// The calibration file's content for a solved capture.
calib::Calibration capture_calibration(const CaptureSolve& result, const calib::Surface& surface,
                                       const calib::GlassFront& glass, calib::GlassModel model,
                                       const std::string& projector_name);

// Writes calibration.json, warp.warp, residuals.png and coverage.png into `dir` (created).
// The calibration file is written last, atomically: a failure before it leaves an earlier
// calibration.json in place.
void write_capture_outputs(const CaptureSolve& result, const calib::Calibration& calibration,
                           const calib::Surface& surface, const cv::Mat& white_frame, const std::filesystem::path& dir);

}  // namespace likeness::ui
