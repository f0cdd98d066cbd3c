#include "avatar/synth/trajectory.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "avatar/common/error.h"
#include "avatar/synth/mlpg.h"

namespace likeness::synth {
namespace {

void check_rate(double fps, const char* what) {
  if (!std::isfinite(fps) || !(fps > 0.0) || fps > 1000.0)
    throw Error(std::string(what) + " " + std::to_string(fps) + " is not in (0, 1000] fps");
}

int static_dim(const hmm::ModelSet& set) {
  if (set.dim <= 0 || set.dim % 3 != 0)
    throw Error("the model set's dimension " + std::to_string(set.dim) +
                " is not 3N (static parameters, deltas, delta-deltas)");
  return set.dim / 3;
}

}  // namespace

int frame_count(double duration, double fps) {
  check_rate(fps, "frame rate");
  if (!std::isfinite(duration) || duration < 0.0) throw Error("duration " + std::to_string(duration) + " is not >= 0");
  const double frames = std::ceil(duration * fps - 1e-9);
  if (frames > 1e7) throw Error("duration " + std::to_string(duration) + " s is too long");
  return std::max(1, static_cast<int>(frames));
}

std::vector<int> frame_states(const StateSequence& sequence, double fps, int frames) {
  if (sequence.states.empty()) throw Error("the state sequence is empty");
  std::vector<int> out(static_cast<size_t>(frames));
  size_t k = 0;
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    while (k + 1 < sequence.states.size() && t >= sequence.states[k].end) ++k;
    out[static_cast<size_t>(f)] = static_cast<int>(k);
  }
  return out;
}

namespace {

// MLPG at `fps`, with the model's dynamic statistics rescaled from `model_fps` (see the header).
Eigen::MatrixXd generate_at_rate(const hmm::ModelSet& set, const StateSequence& sequence,
                                 const TrajectoryOptions& options) {
  const int n = static_dim(set);
  const int frames = frame_count(sequence.duration, options.fps);
  const std::vector<int> states = frame_states(sequence, options.fps, frames);
  const double r = options.model_fps / options.fps;
  // Scale of each stream's mean at the output rate (variances scale by the square).
  const double scale[3] = {1.0, r, r * r};
  const double weight[3] = {1.0, options.dynamic_weight, options.dynamic_weight};

  const Windows windows = make_windows(frames, options.window, options.spline_weight);
  Eigen::MatrixXd out(frames, n);
  Eigen::MatrixXd means(frames, 3), precisions(frames, 3);
  for (int d = 0; d < n; ++d) {
    for (int f = 0; f < frames; ++f) {
      const hmm::State& state = set.states[static_cast<size_t>(sequence.states[static_cast<size_t>(states[f])].pool_state)];
      for (int s = 0; s < 3; ++s) {
        const Eigen::Index column = s * n + d;
        means(f, s) = state.mean[column] * scale[s];
        precisions(f, s) = weight[s] / (state.variance[column] * scale[s] * scale[s]);
      }
    }
    out.col(d) = mlpg(means, precisions, windows);
  }
  return out;
}

}  // namespace

Eigen::MatrixXd generate_trajectory(const hmm::ModelSet& set, const StateSequence& sequence,
                                    const TrajectoryOptions& options) {
  static_dim(set);
  check_rate(options.fps, "output frame rate");
  check_rate(options.model_fps, "model frame rate");
  if (!std::isfinite(options.dynamic_weight) || options.dynamic_weight < 0.0)
    throw Error("dynamic weight " + std::to_string(options.dynamic_weight) + " is not a finite number >= 0");
  if (!std::isfinite(options.spline_weight) || options.spline_weight < 0.0)
    throw Error("spline weight " + std::to_string(options.spline_weight) + " is not a finite number >= 0");
  if (options.window < 1) throw Error("regression window " + std::to_string(options.window) + " is not >= 1");
  if (options.fps >= options.model_fps) return generate_at_rate(set, sequence, options);
  // An output rate below the model's: the trajectory is generated in the model's own time base
  // (the rescaling would squeeze dynamics learned over 2 model frames into 2 coarser frames)
  // and sampled at the output frames, linearly between the model-rate frames around each.
  TrajectoryOptions model_rate = options;
  model_rate.fps = options.model_fps;
  const Eigen::MatrixXd fine = generate_at_rate(set, sequence, model_rate);
  const int frames = frame_count(sequence.duration, options.fps);
  Eigen::MatrixXd out(frames, fine.cols());
  const Eigen::Index last = fine.rows() - 1;
  for (int f = 0; f < frames; ++f) {
    const double x = f * options.model_fps / options.fps;
    const Eigen::Index i = std::min<Eigen::Index>(static_cast<Eigen::Index>(x), last);
    const Eigen::Index j = std::min<Eigen::Index>(i + 1, last);
    const double w = std::clamp(x - static_cast<double>(i), 0.0, 1.0);
    out.row(f) = (1.0 - w) * fine.row(i) + w * fine.row(j);
  }
  return out;
}

Eigen::MatrixXd state_means(const hmm::ModelSet& set, const StateSequence& sequence, double fps) {
  const int n = static_dim(set);
  const int frames = frame_count(sequence.duration, fps);
  const std::vector<int> states = frame_states(sequence, fps, frames);
  Eigen::MatrixXd out(frames, n);
  for (int f = 0; f < frames; ++f)
    out.row(f) = set.states[static_cast<size_t>(sequence.states[static_cast<size_t>(states[f])].pool_state)]
                     .mean.head(n)
                     .transpose();
  return out;
}

}  // namespace likeness::synth
