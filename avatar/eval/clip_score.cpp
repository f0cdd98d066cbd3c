#include "avatar/eval/clip_score.h"

#include <cmath>
#include <limits>

#include "avatar/common/error.h"

namespace likeness::eval {

RealClip normalise_clip(const capture::ClipTrack& track, const Eigen::Matrix2Xd& reference) {
  RealClip clip;
  clip.fps = track.fps;
  const int frames = track.frame_count();
  clip.shapes.assign(size_t(frames), Eigen::Matrix2Xd::Zero(2, capture::kPointCount));
  clip.usable.assign(size_t(frames), false);
  clip.aperture.assign(size_t(frames), std::numeric_limits<double>::quiet_NaN());
  for (int f = 0; f < frames; ++f) {
    if (track.status[size_t(f)] == capture::FrameStatus::kLost) continue;
    clip.shapes[size_t(f)] = train::normalise_frame(train::frame_points(track, f), reference);
    clip.usable[size_t(f)] = true;
    clip.aperture[size_t(f)] = inner_lip_aperture(clip.shapes[size_t(f)]);
    if (clip.rest_frame < 0) clip.rest_frame = f;
  }
  if (clip.rest_frame < 0) throw Error("clip '" + track.clip_id + "': no usable frame in its track");
  return clip;
}

Eigen::MatrixXd project_onto_modes(const RealClip& real, const train::LandmarkModel& model) {
  Eigen::MatrixXd alphas = Eigen::MatrixXd::Zero(real.frames(), model.modes.cols());
  const Eigen::Matrix2Xd& rest = real.shapes[size_t(real.rest_frame)];
  for (int f = 0; f < real.frames(); ++f) {
    if (!real.usable[size_t(f)]) continue;
    const Eigen::Matrix2Xd d = real.shapes[size_t(f)] - rest;
    alphas.row(f) = (model.modes.transpose() * Eigen::Map<const Eigen::VectorXd>(d.data(), d.size())).transpose();
  }
  return alphas;
}

MethodScore score_method(const RealClip& real, const train::LandmarkModel& model, const Eigen::MatrixXd& alphas,
                         const std::vector<Segment>& bilabials, const ScoreOptions& options) {
  MethodScore score;
  const int frames = std::min(real.frames(), int(alphas.rows()));
  const Eigen::Matrix2Xd& rest = real.shapes[size_t(real.rest_frame)];
  std::vector<double> predicted(size_t(frames), 0.0);
  const std::vector<double> truth(real.aperture.begin(), real.aperture.begin() + frames);
  for (int f = 0; f < frames; ++f) {
    const Eigen::Matrix2Xd shape = train::landmarks_from_alphas(model, rest, alphas.row(f).transpose());
    predicted[size_t(f)] = inner_lip_aperture(shape);
    if (!real.usable[size_t(f)]) continue;
    score.mouth_squared_sum += mouth_squared_error(shape, real.shapes[size_t(f)]);
    score.mouth_points += kMouthPoints;
    ++score.frames_compared;
  }
  score.mouth_rmse_iod =
      score.mouth_points > 0 ? std::sqrt(score.mouth_squared_sum / double(score.mouth_points))
                             : std::numeric_limits<double>::quiet_NaN();
  score.aperture_r = pearson_r(predicted, truth);
  score.aperture = predicted;
  if (const auto lag = best_lag_frames(predicted, truth, options.max_lag_frames)) score.lag_ms = *lag * 1000.0 / real.fps;
  for (const Segment& s : bilabials)
    if (const auto closed = closure_reached(predicted, truth, real.fps, s, options.closure_widen,
                                            options.closure_tolerance)) {
      ++score.bilabial_segments;
      score.bilabial_closed += *closed ? 1 : 0;
    }
  return score;
}

}  // namespace likeness::eval
