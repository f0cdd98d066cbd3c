#include "avatar/train/rest_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "avatar/common/error.h"
#include "avatar/synth/synthesize.h"

namespace likeness::train {
namespace {

// The clip's real alphas from the photograph's frame minus the synthesis, and each one's
// settling weight, over its usable frames but the photograph's own (real minus itself there,
// whatever the offset).
struct FrameErrors {
  std::vector<Eigen::VectorXd> e;
  std::vector<double> w;
};
FrameErrors frame_errors(const RestClip& c, const Eigen::MatrixXd& synthesized) {
  FrameErrors out;
  const Eigen::Index frames = std::min(synthesized.rows(), c.alphas.rows());
  for (Eigen::Index f = 0; f < frames; ++f) {
    if (!c.usable.empty() && (size_t(f) >= c.usable.size() || !c.usable[size_t(f)])) continue;
    if (f == c.photo_frame) continue;
    out.e.push_back((c.alphas.row(f) - c.alphas.row(c.photo_frame) - synthesized.row(f)).transpose());
    out.w.push_back(settle_weight(c.phones, double(f) / c.fps));
  }
  return out;
}

// Those errors fitted by least squares as offset + w settle; nothing when no frame is usable or
// the result is not finite. A clip whose weights hardly spread (nothing spoken, or all its usable
// frames in one silence) has no settling to measure: its settle is left empty (the fit leaves it
// out of the settling's map), its offset is the mean.
std::optional<RestOffsetSample> clip_offset(const RestClip& c, const Eigen::MatrixXd& synthesized) {
  if (c.photo_frame < 0 || c.photo_frame >= c.alphas.rows()) return std::nullopt;
  const FrameErrors f = frame_errors(c, synthesized);
  if (f.e.empty()) return std::nullopt;
  const double n = double(f.e.size());
  double w_mean = 0.0;
  Eigen::VectorXd e_mean = Eigen::VectorXd::Zero(c.alphas.cols());
  for (size_t i = 0; i < f.e.size(); ++i) w_mean += f.w[i] / n, e_mean += f.e[i] / n;
  double sww = 0.0;
  Eigen::VectorXd swe = Eigen::VectorXd::Zero(c.alphas.cols());
  for (size_t i = 0; i < f.e.size(); ++i)
    sww += (f.w[i] - w_mean) * (f.w[i] - w_mean), swe += (f.w[i] - w_mean) * (f.e[i] - e_mean);
  RestOffsetSample out;
  // The weights' variance below which a clip measures no settling: frames spread evenly over
  // about a tenth of the speech have this much.
  constexpr double kLeastSpread = 1e-3;
  if (sww / n > kLeastSpread) {
    out.settle = swe / sww;
    out.offset = e_mean - w_mean * out.settle;
  } else {
    out.offset = e_mean;
  }
  if (!out.offset.allFinite() || !out.settle.allFinite()) return std::nullopt;
  return out;
}

// The sum of the frames' squared distances (mode units) from offset + w settle; adds the frames
// to `frames_used`.
double squared_error(const RestClip& c, const Eigen::MatrixXd& synthesized, const Eigen::VectorXd& offset,
                     const Eigen::VectorXd& settle, int* frames_used) {
  const FrameErrors f = frame_errors(c, synthesized);
  double sum = 0.0;
  for (size_t i = 0; i < f.e.size(); ++i) sum += (f.e[i] - offset - f.w[i] * settle).squaredNorm();
  *frames_used += int(f.e.size());
  return sum;
}

}  // namespace

RestStageResult run_rest_stage(const std::vector<RestClip>& clips, const hmm::ModelSet& tied,
                               const LandmarkModel& landmarks, const std::function<void(const std::string&)>& log) {
  RestStageResult result;
  std::vector<RestOffsetSample> samples;
  std::vector<std::pair<const RestClip*, Eigen::MatrixXd>> used;  // with its synthesis, for the rms
  for (const RestClip& c : clips) {
    synth::SynthesisOptions options;
    options.fps = c.fps;
    std::optional<RestOffsetSample> sample;
    Eigen::MatrixXd synthesized;
    try {
      synthesized = synth::synthesize_motion(tied, c.phones, options).alphas;
      sample = clip_offset(c, synthesized);
    } catch (const Error& e) {
      log("warning: rest: " + c.id + " left out: " + e.what());
    }
    if (sample) sample->photo = photo_coordinates(landmarks, c.photo_shape);
    if (!sample || !sample->photo.allFinite()) {
      ++result.failed;
      continue;
    }
    samples.push_back(std::move(*sample));
    used.emplace_back(&c, std::move(synthesized));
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
  int frames_before = 0, frames_after = 0;
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(landmarks.modes.cols());
  for (size_t i = 0; i < samples.size(); ++i) {
    const auto& [clip, synthesized] = used[i];
    before += squared_error(*clip, synthesized, none, none, &frames_before);
    const auto p = predict_rest_offset(*result.model, samples[i].photo);
    after += p ? squared_error(*clip, synthesized, p->offset, p->settle, &frames_after)
               : squared_error(*clip, synthesized, none, none, &frames_after);
  }
  result.rms_before = std::sqrt(before / std::max(1, frames_before));
  result.rms_after = std::sqrt(after / std::max(1, frames_after));
  char line[200];
  std::snprintf(line, sizeof line, "rest: %zu training clips (%zu left out); frames from the synthesis %.4f -> %.4f (rms, mode units)",
                result.clips, result.failed, result.rms_before, result.rms_after);
  log(line);
  return result;
}

}  // namespace likeness::train
