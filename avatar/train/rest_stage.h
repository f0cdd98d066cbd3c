#pragma once
// Stage rest of `likeness train`: MODEL/rest_offset.txt (rest_offset.h), after the hmm stage.
//
// For every training clip (the hmm stage's split; the dev clips are left out so that eval on them
// stays a held-out measure): the first usable frame's coordinates in the modes, and the real
// alphas measured from that frame minus the alphas the tied HMMs synthesize for the clip's phones
// (the phones stage's, with the boundary corrections applied as eval applies them), over the
// frames the track has (lost frames left out, as eval leaves them out), fitted per clip as an
// offset at the start of speech plus its change by the end (rest_offset.h). Ridge regressions
// from the first to those two are the rest offset model. It runs on every `train` that names it
// (about a second for 801 clips in a release build, 45-75 s in a debug one), so it never lags
// its inputs or the clip set.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "avatar/hmm/model_set.h"
#include "avatar/speech/phone_timing.h"
#include "avatar/train/motion_stage.h"
#include "avatar/train/rest_offset.h"

namespace likeness::train {

struct RestClip {
  std::string id;
  Eigen::MatrixXd alphas;        // frames x N, the motion stage's (from the clip's rest frames)
  std::vector<bool> usable;      // per frame: tracked or interpolated (lost frames are held copies)
  double fps = 25.0;             // the track's
  int photo_frame = 0;           // the first usable frame of the track
  Eigen::Matrix2Xd photo_shape;  // that frame, normalised as the motion stage normalises
  speech::PhoneTiming phones;    // the clip's phones as synthesis sees them
};

// Fewer training clips than this and no model is fitted: with N + 2 (the least a fit can take)
// the 11 clips of a 12-clip run gave dev mouth errors of 0.049 IOD against 0.029 without any
// offset; 27 clips gave 0.024, as good as 801 (measured, docs/evaluation.md).
inline size_t min_rest_clips(int modes) { return 3 * size_t(modes + 1); }

struct RestStageResult {
  std::optional<RestOffsetModel> model;     // none with fewer than min_rest_clips usable clips
  size_t clips = 0, failed = 0;             // used; left out (synthesis refused, nothing finite)
  // The training frames' distance from the synthesis (mode units), before and after the fitted
  // offset and settling.
  double rms_before = 0.0, rms_after = 0.0;
};

RestStageResult run_rest_stage(const std::vector<RestClip>& clips, const hmm::ModelSet& tied,
                               const LandmarkModel& landmarks, const std::function<void(const std::string&)>& log);

}  // namespace likeness::train
