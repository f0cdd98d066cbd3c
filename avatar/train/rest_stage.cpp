#include "avatar/train/rest_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "avatar/common/error.h"
#include "avatar/synth/synthesize.h"

namespace likeness::train {
namespace {

// The clip's mean of (real alphas from the photograph's frame - synthesized), over its usable
// frames; nothing when no frame is usable or the result is not finite.
std::optional<Eigen::VectorXd> clip_offset(const RestClip& c, const Eigen::MatrixXd& synthesized) {
  const Eigen::Index frames = std::min(synthesized.rows(), c.alphas.rows());
  if (c.photo_frame < 0 || c.photo_frame >= c.alphas.rows()) return std::nullopt;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(c.alphas.cols());
  int used = 0;
  for (Eigen::Index f = 0; f < frames; ++f) {
    if (!c.usable.empty() && (size_t(f) >= c.usable.size() || !c.usable[size_t(f)])) continue;
    sum += (c.alphas.row(f) - c.alphas.row(c.photo_frame) - synthesized.row(f)).transpose();
    ++used;
  }
  if (used == 0 || !sum.allFinite()) return std::nullopt;
  return Eigen::VectorXd(sum / double(used));
}

}  // namespace

RestStageResult run_rest_stage(const std::vector<RestClip>& clips, const hmm::ModelSet& tied,
                               const LandmarkModel& landmarks, const std::function<void(const std::string&)>& log) {
  RestStageResult result;
  std::vector<RestOffsetSample> samples;
  for (const RestClip& c : clips) {
    synth::SynthesisOptions options;
    options.fps = c.fps;
    std::optional<Eigen::VectorXd> offset;
    try {
      offset = clip_offset(c, synth::synthesize_motion(tied, c.phones, options).alphas);
    } catch (const Error& e) {
      log("warning: rest: " + c.id + " left out: " + e.what());
    }
    Eigen::VectorXd photo;
    if (offset) photo = photo_coordinates(landmarks, c.photo_shape);
    if (!offset || !photo.allFinite()) {
      ++result.failed;
      continue;
    }
    samples.push_back({std::move(photo), std::move(*offset)});
  }
  result.clips = samples.size();
  const size_t needed = min_rest_clips(int(landmarks.modes.cols()));
  if (samples.size() < needed) {
    log("rest: " + std::to_string(samples.size()) + " training clips with phones and a track, " +
        std::to_string(needed) + " needed: no rest offset");
    return result;
  }
  result.model = fit_rest_offset(samples);
  double before = 0.0, after = 0.0;
  for (const auto& s : samples) {
    before += s.offset.squaredNorm();
    const auto p = predict_rest_offset(*result.model, s.photo);
    after += p ? (s.offset - *p).squaredNorm() : s.offset.squaredNorm();
  }
  result.rms_before = std::sqrt(before / double(samples.size()));
  result.rms_after = std::sqrt(after / double(samples.size()));
  char line[200];
  std::snprintf(line, sizeof line, "rest: %zu training clips (%zu left out); clip offsets %.4f -> %.4f (rms, mode units)",
                result.clips, result.failed, result.rms_before, result.rms_after);
  log(line);
  return result;
}

}  // namespace likeness::train
