#pragma once
// One clip's real track in the motion model's frame, and one method's score against it.
//
// The real track is normalised exactly as training normalised it (train::normalise_frame onto
// the landmark model's reference shape: a similarity fitted on the stable points, IOD = 1).
// Every method starts from the clip's first usable frame as its rest shape, as an avatar built
// from that frame as its photograph would: predicted shape = rest + sum_k alpha_k mode_k
// (train::landmarks_from_alphas). Lost frames (capture::FrameStatus::kLost, after the tracker's
// gap filling) are left out of every measure.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "avatar/capture/clip_track.h"
#include "avatar/eval/metrics.h"
#include "avatar/train/motion_stage.h"

namespace likeness::eval {

struct RealClip {
  std::vector<Eigen::Matrix2Xd> shapes;  // per frame, normalised; unusable frames hold zeros
  std::vector<bool> usable;
  std::vector<double> aperture;          // per frame, NaN where not usable
  int rest_frame = -1;                   // the first usable frame
  double fps = 25.0;
  int frames() const { return int(shapes.size()); }
};

// Throws likeness::Error naming the clip when no frame is usable.
RealClip normalise_clip(const capture::ClipTrack& track, const Eigen::Matrix2Xd& reference);

struct MethodScore {
  double mouth_squared_sum = 0.0;  // over frames and mouth points (for the pooled RMSE)
  long mouth_points = 0;           // 20 x frames compared
  double mouth_rmse_iod = 0.0;     // this clip's RMSE
  double aperture_r = 0.0;         // NaN when undefined (a constant prediction)
  std::optional<double> lag_ms;    // nullopt when undefined
  int bilabial_segments = 0, bilabial_closed = 0;  // segments with a usable window
  int frames_compared = 0;
  std::vector<double> aperture;    // per compared frame, the prediction's inner-lip opening
};

struct ScoreOptions {
  int max_lag_frames = 8;       // the lag search, +-320 ms at 25 fps
  double closure_widen = 0.040; // s on each side of a p/b/m segment
  double closure_tolerance = 0.02;  // IOD
};

// The real frames' displacements from the rest projected onto the model's modes (frames x N;
// lost frames zero): alpha_t as training computed it, but from this clip's first-frame rest.
Eigen::MatrixXd project_onto_modes(const RealClip& real, const train::LandmarkModel& model);

// Frames 0 .. min(real, predicted) - 1 are compared (frame f of alphas is time f / real.fps).
MethodScore score_method(const RealClip& real, const train::LandmarkModel& model, const Eigen::MatrixXd& alphas,
                         const std::vector<Segment>& bilabials, const ScoreOptions& options = {});

}  // namespace likeness::eval
