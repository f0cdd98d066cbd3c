#pragma once
// Smooth motion-parameter trajectories from a state sequence at any output frame rate: the
// state sequence is sampled at the output frames, each frame takes its state's Gaussian over
// [alpha | delta | delta-delta] (D = 3N), and MLPG (mlpg.h) gives the N static trajectories.
//
// Frame rate. The models' dynamic features were computed at the training video's rate F
// (25 fps for GRID), per frame: delta ~ d alpha/dt / F and delta-delta ~ d^2 alpha/dt^2 / F^2
// (the regression is exact on quadratics, hmm/deltas.h). The same windows applied to frames at
// R fps measure d alpha/dt / R and d^2 alpha/dt^2 / R^2. So with r = F / R the model's dynamic
// Gaussians are rescaled to the output rate:
//
//   delta:        mean * r,    variance * r^2
//   delta-delta:  mean * r^2,  variance * r^4
//
// (the spline term of mlpg.h measures the same c'' / R^2 and takes the delta-delta statistics,
// so it is rescaled with them).
//
// In continuous time this keeps the trajectory independent of R: the static term summed over
// the frames grows with R, and each dynamic term, (d alpha/dt / R - mu'/R)^2 / (v'/R^2) per
// frame, is rate-free per frame and so grows with R as well; the balance between fitting the
// means and following the learned dynamics is the same at 25, 30 or 60 fps. The window spans
// +-2 frames, a shorter time at a higher rate, so this holds for motion that is slow against
// 80 ms: the planted test (settling over 4.6 frames) agrees within 5% of its range at 25, 50
// and 75 fps, and a sentence from the committed models within 8% at 25 and 50 fps, against 22%
// without the rescaling (README.md).
#include <Eigen/Core>
#include <vector>

#include "avatar/hmm/deltas.h"
#include "avatar/hmm/model_set.h"
#include "avatar/synth/mlpg.h"
#include "avatar/synth/state_sequence.h"

namespace likeness::synth {

// The frame rate the committed models' delta features were computed at (GRID video).
inline constexpr double kModelFps = 25.0;

struct TrajectoryOptions {
  double fps = kModelFps;        // output frame rate, > 0
  double model_fps = kModelFps;  // the rate of the model's dynamic features, > 0 (the model
                                 // file does not record it)
  // Multiplies the precisions of the delta, delta-delta and spline terms: 1 is the model's
  // balance, 0 drops the dynamics and gives the step function of the states' static means.
  double dynamic_weight = 1.0;
  int window = hmm::kDeltaWindow;        // the regression window of training
  double spline_weight = kSplineWeight;  // the variational-spline term of mlpg.h; 0: pure ML
};

// Frames covering [0, duration): frame f shows time f / fps; at least 1.
int frame_count(double duration, double fps);

// For each of `frames` frames, the index into sequence.states of the state at time f / fps
// (the state with start <= t < end; the first state before it starts, the last after the end).
std::vector<int> frame_states(const StateSequence& sequence, double fps, int frames);

// frames x N static trajectories, frames = frame_count(sequence.duration, fps). Throws
// likeness::Error when the set's dimension is not a positive multiple of 3 or an option is out
// of range.
Eigen::MatrixXd generate_trajectory(const hmm::ModelSet& set, const StateSequence& sequence,
                                    const TrajectoryOptions& options = {});

// The per-frame step function of the states' static means (frames x N): what the trajectory is
// without dynamics, and what it should pass near in the middle of long states.
Eigen::MatrixXd state_means(const hmm::ModelSet& set, const StateSequence& sequence, double fps);

}  // namespace likeness::synth
