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
// It is solved with the band Cholesky of band_cholesky.h (not Eigen's SimplicialLDLT: the band
// is known, so no ordering or symbolic step is needed).
//
// The variational-spline term. The W = 2 regression delta has the frequency response
// (i/5)(sin w + 2 sin 2w), which is zero at w = pi and at cos w = -1/4 (w = 1.82 rad: a period
// of 3.45 frames, 7.2 Hz at 25 fps), and the delta-delta is its square. At those frequencies
// the dynamic terms say nothing, so the pure ML trajectory keeps the step function's content
// there and ripples at about 7 Hz (measured on the committed GRID models: the high-pass part of
// a sentence's trajectory has 4x the RMS it has with the term below). The paper generates its
// trajectories with a variational spline ([4] of the paper); here that is one more observation
// per frame: the plain second difference [1, -2, 1] (no zero but w = 0) of the same
// acceleration the state expects (its delta-delta mean), with spline_weight times the
// delta-delta precision. It measures what the delta-delta measures where both see (slow motion,
// where both are c''), so a small weight leaves the ML fit nearly as it is (0.05: the fit to
// the state means changes by 8%) and fills the blind frequencies. spline_weight = 0 is pure ML.
// Without dynamic terms (their precisions 0) the solution is the static means themselves.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "avatar/hmm/deltas.h"

namespace likeness::synth {

// Order of the three observation streams per frame, the order of hmm::append_deltas.
enum Stream : int { kStatic = 0, kDelta = 1, kDeltaDelta = 2 };

// The default weight of the spline term (see above).
inline constexpr double kSplineWeight = 0.05;

// One row of a window matrix: (frame, coefficient) terms over the static trajectory, sorted by
// frame, each frame once.
using WindowRow = std::vector<std::pair<Eigen::Index, double>>;

// The first-derivative regression of training over `frames` frames, row t being
//   sum_k k (c[clamp(t+k)] - c[clamp(t-k)]) / (2 sum_k k^2).
std::vector<WindowRow> delta_window(Eigen::Index frames, int window = hmm::kDeltaWindow);

// c[clamp(t+1)] - 2 c[t] + c[clamp(t-1)].
std::vector<WindowRow> second_difference(Eigen::Index frames);

// The rows of outer * inner.
std::vector<WindowRow> compose(const std::vector<WindowRow>& outer, const std::vector<WindowRow>& inner);

struct Windows {
  std::vector<WindowRow> delta, delta_delta, spline;  // one row per frame each
  Eigen::Index bandwidth = 0;                         // of W^T U^-1 W: 4W
  double spline_weight = 0.0;
};

Windows make_windows(Eigen::Index frames, int window = hmm::kDeltaWindow, double spline_weight = kSplineWeight);

// [c | delta c | delta-delta c] (T x 3): equal to hmm::append_deltas.
Eigen::MatrixXd apply_windows(const Eigen::VectorXd& statics, const Windows& windows);

// The trajectory of one parameter. `means` and `precisions` are T x 3 (streams as columns);
// precisions are inverse variances, >= 0, the static ones > 0 (asserted: a bug otherwise).
Eigen::VectorXd mlpg(const Eigen::MatrixXd& means, const Eigen::MatrixXd& precisions, const Windows& windows);

}  // namespace likeness::synth
