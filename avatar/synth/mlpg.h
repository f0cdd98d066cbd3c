#pragma once
// Maximum-likelihood parameter generation (Tokuda et al., "Speech parameter generation
// algorithms for HMM-based speech synthesis", ICASSP 2000), the smooth trajectory the paper's
// section 4 asks of the state sequence. Per motion parameter, with c the T static values, the
// observation sequence is o = W c where W stacks three T x T windows: the identity, the
// regression delta of training (hmm/deltas.h, W = 2, ends clamped) and that delta applied twice
// (the delta-delta of hmm::append_deltas). Maximising the Gaussian likelihood of o under the
// per-frame means mu and diagonal precisions U^-1 gives the normal equations
//
//   (W^T U^-1 W) c = W^T U^-1 mu,
//
// a symmetric positive definite system (positive static precisions make it so) whose band is
// 4W wide: a delta-delta row touches frames t-2W..t+2W, so two such rows overlap within 4W.
// It is solved with the band Cholesky of band_cholesky.h. Without dynamic terms (their
// precisions 0) the solution is the static means themselves.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "avatar/hmm/deltas.h"

namespace likeness::synth {

// Order of the three observation streams per frame, the order of hmm::append_deltas.
enum Stream : int { kStatic = 0, kDelta = 1, kDeltaDelta = 2 };

// One row of a window matrix: (frame, coefficient) terms over the static trajectory, sorted by
// frame, each frame once.
using WindowRow = std::vector<std::pair<Eigen::Index, double>>;

// The first-derivative regression of training over `frames` frames, row t being
//   sum_k k (c[clamp(t+k)] - c[clamp(t-k)]) / (2 sum_k k^2).
std::vector<WindowRow> delta_window(Eigen::Index frames, int window = hmm::kDeltaWindow);

// The rows of outer * inner.
std::vector<WindowRow> compose(const std::vector<WindowRow>& outer, const std::vector<WindowRow>& inner);

// [c | delta c | delta-delta c] (T x 3) by the windows above: equal to hmm::append_deltas.
Eigen::MatrixXd apply_windows(const Eigen::VectorXd& statics, int window = hmm::kDeltaWindow);

// The ML trajectory of one parameter. `means` and `precisions` are T x 3 (streams as columns);
// precisions are inverse variances, >= 0, the static ones > 0 (asserted: a bug otherwise).
Eigen::VectorXd mlpg(const Eigen::MatrixXd& means, const Eigen::MatrixXd& precisions,
                     int window = hmm::kDeltaWindow);

}  // namespace likeness::synth
