#pragma once
// Forward-backward over a network in the log domain (log_math.h for why). Rows are frames,
// columns network nodes. HTK conventions: the utterance starts through the entry arcs and must
// leave through an exit arc after the last frame, so
//   P(O) = sum_j alpha_{T-1}(j) a_exit(j) = sum_j a_entry(j) b_j(o_0) beta_0(j).
#include "avatar/hmm/gaussian.h"
#include "avatar/hmm/log_math.h"
#include "avatar/hmm/network.h"

namespace likeness::hmm {

using LogMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct ForwardBackward {
  LogMatrix log_alpha, log_beta;  // T x nodes
  double log_likelihood = kLogZero;  // kLogZero when the network cannot emit the frames
  // log P(O) summed from the backward side; equals log_likelihood up to rounding (a check).
  double backward_log_likelihood = kLogZero;

  bool aligned() const { return log_likelihood != kLogZero; }
};

ForwardBackward forward_backward(const Network& net, const NodeScores& scores);

// Per-node frame log densities gathered from the per-state columns: T x nodes.
LogMatrix node_log_densities(const Network& net, const NodeScores& scores);

// State occupation probability gamma_t(j) = alpha_t(j) beta_t(j) / P(O), T x nodes.
LogMatrix occupation(const ForwardBackward& fb);

}  // namespace likeness::hmm
