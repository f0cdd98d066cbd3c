#pragma once
// Whether a calibration is good enough to accept, judged only from what a real rig knows (no
// truth): decode coverage, reprojection RMS, the share of inliers and how many points there are.
#include <string>
#include <vector>

namespace likeness::calib {

struct QualityInputs {
  double decode_valid_share = 0;  // valid / lit camera pixels
  double reproj_rms_px = 0;
  double inlier_share = 0;
  int correspondences = 0;
  double decode_scatter_px = 0;   // integer codes about their local planes (DecodeResult::fit_residual_px)
  double uncertain_lsb_share = 0; // valid pixels whose finest bits were uncertain
};

struct QualityRules {
  double min_decode_valid_share = 0.5;
  double max_reproj_rms_px = 0.5;
  double min_inlier_share = 0.9;
  int min_correspondences = 500;
  // Clean rounding alone scatters 0.29 px; a blurred or noisy capture whose finest stripes are
  // lost scatters more, and its sub-pixel figures rest on coarser bits than they seem to.
  double max_decode_scatter_px = 0.6;
  double max_uncertain_lsb_share = 0.5;
};

struct Quality {
  bool good = false;
  std::string grade;                 // "good" or "low"
  std::vector<std::string> reasons;  // why "low", in words an installer can act on
};

Quality grade_quality(const QualityInputs& in, const QualityRules& rules = {});

}  // namespace likeness::calib
