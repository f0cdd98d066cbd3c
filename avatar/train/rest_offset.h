#pragma once
// The photograph's passing expression, undone for the speaker the models were trained on.
//
// An avatar moves from its photograph: every frame is rest + modes * alpha_t, and the models'
// alphas are displacements from a face at rest. A single photograph is seldom exactly at rest:
// the lips are a little parted, the jaw a little low, the tracker's points a little off. In
// GRID s1 about half of the full model's squared error in mode space is one constant per clip
// (0.230 rms, 0.161 with each clip's best constant; docs/evaluation.md).
//
// The photograph itself tells part of it. Its coordinates in the modes, measured from the speaker's
// mean face (the landmark model's reference), are the speaker's usual face plus this moment's
// expression; over the training clips, linear maps from those coordinates learn how much of a
// photograph's deviation is passing and how much stays. Two of them: the offset at the start of
// speech (real alphas from the first frame minus what the tied models synthesize for the clip's
// phones), and how much that offset changes by the end of speech, as the passing expression
// settles while the speaker talks (a mouth open in the photograph ends the sentence more closed:
// on GRID s1 the first frame's lip opening predicts the change at -0.65 correlation,
// docs/evaluation.md). Applied, frame t's alphas gain offset + settle_weight(t) * settle (eval
// first removes the offset's part along the lip opening, keep_lip_opening in
// avatar/eval/eval_run.cpp, so the photograph's lip gap starts the clip and the closures stay as
// without the offset until the speech starts; the settling then moves the lip opening too).
//
// Speaker-specific by construction: for another face, the coordinates mix in who the person is,
// which is not to be undone. So a photograph whose coordinates are far outside the training
// photographs' range (any mode beyond `max_z` standard deviations) is left as it is, and the
// avatar built for a new person's photograph does not use this at all (docs/evaluation.md).
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "avatar/speech/phone_timing.h"
#include "avatar/train/motion_stage.h"

namespace likeness::train {

struct RestOffsetModel {
  Eigen::MatrixXd weights;    // (N + 1) x N: [photo coordinates, 1] -> the offset at the start of speech
  // (N + 1) x N: [photo coordinates, 1] -> the offset's change by the end of speech; empty (no
  // change) in a version-1 file.
  Eigen::MatrixXd settle_weights;
  Eigen::VectorXd photo_mean;  // N: the training photographs' coordinates
  Eigen::VectorXd photo_sd;    // N, each > 0
  double max_z = 6.0;
  // What it was fitted against: files_fingerprint (model_files.h) of the model folder's
  // landmarks, tied set and boundary corrections. A retrained model beside an old offset (PCA
  // modes can flip sign, states move) would be applied silently; eval refuses a mismatch.
  std::string fitted_to;
  int modes() const { return int(weights.cols()); }
};

// The photograph's coordinates: modes^T (normalised shape - reference), N values.
Eigen::VectorXd photo_coordinates(const LandmarkModel& model, const Eigen::Matrix2Xd& normalised);

struct RestOffsetSample {
  Eigen::VectorXd photo;   // photo_coordinates of the clip's first usable frame
  // (real alpha from that frame - synthesized alpha) over the clip's usable frames, fitted by
  // least squares as offset + settle_weight(t) * settle (rest_stage.h); settle empty: no change.
  Eigen::VectorXd offset, settle;
};

struct RestOffsetPrediction {
  Eigen::VectorXd offset;  // at the start of speech
  Eigen::VectorXd settle;  // its change by the end of speech (zeros for a model without)
};

// The share of the settling reached at time t (seconds): 0 until the first phone that is not SIL
// starts, 1 from the end of the last one, linear between; 0 throughout when nothing is spoken.
double settle_weight(const speech::PhoneTiming& timing, double t);

// Ridge regression on the standardised coordinates (the constant is not shrunk), of the offsets
// and, from the samples that measured one (at least N + 2 of them, else none), of the settling.
// Throws
// likeness::Error with fewer samples than N + 2, samples of unequal sizes or not finite, or a
// mode that does not vary. (rest_stage.h asks for more clips than N + 2 before it fits.)
RestOffsetModel fit_rest_offset(const std::vector<RestOffsetSample>& samples, double ridge = 1e-3);

// The offset for a photograph, or nothing when it is outside the training photographs' range.
std::optional<RestOffsetPrediction> predict_rest_offset(const RestOffsetModel& model, const Eigen::VectorXd& photo);

}  // namespace likeness::train
