#pragma once
// The whole automatic loop on the simulated rig: render the Gray-code capture, decode it, make
// correspondences, solve the projector's pose, grade it, and measure it against the truth.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "calib/decoder.h"
#include "calib/pose_solver.h"
#include "calib/quality.h"
#include "calib/sim_rig.h"

namespace likeness::calib {

struct SimReport {
  // Figures against the truth (the keys of `likeness calib simulate --json`).
  double decode_valid = 0;   // valid decodes / truly lit camera pixels
  double gross_errors = 0;   // share of valid decodes more than 2 px from the truth
  double corr_rms_px = 0;    // sub-pixel decode error, RMS (projector pixels), gross errors excluded
  double reproj_rms_px = 0;  // solve's RMS over its inliers
  double misreg_px = 0;      // RMS on the surface: solved model vs true projection
  Quality quality;
  // Context.
  double integer_rms_px = 0;
  double decode_scatter_px = 0;
  double uncertain_lsb_share = 0;
  int lit_pixels = 0;
  int correspondences = 0;
  int inliers = 0;
  double focal_error = 0;    // relative, when the focal length was free
  double rotation_error_deg = 0;
  double translation_error_mm = 0;
  double seconds_render = 0, seconds_decode = 0, seconds_solve = 0;
  SimRig truth;
  SolveResult solve;
};

struct SimRun {
  SimCapture capture;
  DecodeResult decode;
  SimReport report;
};

// Runs the loop; solve.model picks the glass model. The solve's intrinsics are the true ones
// unless `intrinsics_guess` is given (free focal/centre start there). `geometry` renders the
// camera's view (empty: the CPU reference; see GeometryRenderer).
SimRun run_simulation(const SimSettings& settings, const Surface& surface, const SolveOptions& solve = {},
                      const Intrinsics* intrinsics_guess = nullptr, const DecodeOptions& decode = {},
                      const GeometryRenderer& geometry = {});

// RMS misregistration (projector pixels) of `estimate` against `truth` over the surface points
// the camera sees lit; the truth projects with exact refraction, the estimate with `model`.
double misregistration_px(const SimCapture& capture, const Device& truth, const Device& estimate,
                          const GlassFront& glass, GlassModel model);

nlohmann::json to_json(const SimReport& report);

}  // namespace likeness::calib
