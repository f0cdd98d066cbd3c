#pragma once
// Stage rest of `likeness train`: MODEL/rest_offset.txt (rest_offset.h), after the hmm stage.
//
// For every training clip (the hmm stage's split; the dev clips are left out so that eval on them
// stays a held-out measure): the first usable frame's coordinates in the modes, and the mean over
// the clip of the real alphas measured from that frame minus the alphas the tied HMMs synthesize
// for the clip's phones (the phones stage's, with the boundary corrections applied as eval applies
// them). A ridge regression from the first to the second is the rest offset model.
#include <functional>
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
  int photo_frame = 0;           // the first usable frame of the track
  Eigen::Matrix2Xd photo_shape;  // that frame, normalised as the motion stage normalises
  speech::PhoneTiming phones;    // the clip's phones as synthesis sees them
};

struct RestStageResult {
  RestOffsetModel model;
  size_t clips = 0, failed = 0;          // used; left out (synthesis refused the timing)
  double rms_before = 0.0, rms_after = 0.0;  // of the clips' offsets in mode units, fitted
};

// Throws likeness::Error when too few clips are left for the fit (rest_offset.h).
RestStageResult run_rest_stage(const std::vector<RestClip>& clips, const hmm::ModelSet& tied,
                               const LandmarkModel& landmarks, double fps,
                               const std::function<void(const std::string&)>& log);

}  // namespace likeness::train
