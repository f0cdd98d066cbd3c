#include "avatar/train/rest_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "avatar/common/error.h"
#include "avatar/synth/synthesize.h"

namespace likeness::train {

RestStageResult run_rest_stage(const std::vector<RestClip>& clips, const hmm::ModelSet& tied,
                               const LandmarkModel& landmarks, double fps,
                               const std::function<void(const std::string&)>& log) {
  RestStageResult result;
  synth::SynthesisOptions options;
  options.fps = fps;
  std::vector<RestOffsetSample> samples;
  for (const RestClip& c : clips) {
    Eigen::MatrixXd synthesized;
    try {
      synthesized = synth::synthesize_motion(tied, c.phones, options).alphas;
    } catch (const Error& e) {
      log("warning: rest: " + c.id + " left out: " + e.what());
      ++result.failed;
      continue;
    }
    const Eigen::Index frames = std::min(synthesized.rows(), c.alphas.rows());
    if (frames < 1 || c.photo_frame < 0 || c.photo_frame >= c.alphas.rows()) {
      ++result.failed;
      continue;
    }
    // The real motion measured from the photograph, as eval measures it.
    const Eigen::MatrixXd real = c.alphas.topRows(frames).rowwise() - c.alphas.row(c.photo_frame);
    RestOffsetSample s;
    s.photo = photo_coordinates(landmarks, c.photo_shape);
    s.offset = (real - synthesized.topRows(frames)).colwise().mean().transpose();
    samples.push_back(std::move(s));
  }
  result.clips = samples.size();
  result.model = fit_rest_offset(samples);
  double before = 0.0, after = 0.0;
  for (const auto& s : samples) {
    before += s.offset.squaredNorm();
    if (const auto p = predict_rest_offset(result.model, s.photo)) after += (s.offset - *p).squaredNorm();
    else after += s.offset.squaredNorm();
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
