#include "avatar/hmm/forward_backward.h"

#include <cmath>

namespace likeness::hmm {

// The recursions walk rows through raw pointers: the matrices are row-major, so a frame's nodes
// are contiguous, and Debug builds (where Eigen's checked accessors dominate) stay usable.
LogMatrix node_log_densities(const Network& net, const NodeScores& scores) {
  LogMatrix b(scores.log_density.rows(), net.node_count());
  for (int j = 0; j < net.node_count(); ++j) b.col(j) = scores.log_density.col(scores.column[j]);
  return b;
}

ForwardBackward forward_backward(const Network& net, const NodeScores& scores) {
  ForwardBackward fb;
  const int frames = static_cast<int>(scores.log_density.rows());
  const int nodes = net.node_count();
  if (frames == 0 || frames < net.min_frames) return fb;
  const LogMatrix b = node_log_densities(net, scores);
  fb.log_alpha = LogMatrix::Constant(frames, nodes, kLogZero);
  fb.log_beta = LogMatrix::Constant(frames, nodes, kLogZero);
  const NetworkArc* arcs = net.arcs.data();

  for (int j = 0; j < nodes; ++j)
    if (net.log_entry[j] != kLogZero) fb.log_alpha(0, j) = net.log_entry[j] + b(0, j);
  for (int t = 1; t < frames; ++t) {
    const double* previous = fb.log_alpha.row(t - 1).data();
    const double* density = b.row(t).data();
    double* alpha = fb.log_alpha.row(t).data();
    for (int j = 0; j < nodes; ++j) {
      double sum = kLogZero;
      for (int k = net.in_begin[j]; k < net.in_begin[j + 1]; ++k) {
        const double from = previous[arcs[k].from];
        if (from != kLogZero) sum = log_add(sum, from + arcs[k].log_prob);
      }
      if (sum != kLogZero) alpha[j] = sum + density[j];
    }
  }
  double total = kLogZero;
  for (int j = 0; j < nodes; ++j)
    if (net.log_exit[j] != kLogZero && fb.log_alpha(frames - 1, j) != kLogZero)
      total = log_add(total, fb.log_alpha(frames - 1, j) + net.log_exit[j]);
  if (total == kLogZero) return fb;

  for (int i = 0; i < nodes; ++i) fb.log_beta(frames - 1, i) = net.log_exit[i];
  for (int t = frames - 2; t >= 0; --t) {
    const double* next = fb.log_beta.row(t + 1).data();
    const double* density = b.row(t + 1).data();
    double* beta = fb.log_beta.row(t).data();
    for (int i = 0; i < nodes; ++i) {
      double sum = kLogZero;
      for (int k = net.out_begin[i]; k < net.out_begin[i + 1]; ++k) {
        const NetworkArc& arc = arcs[net.out_arcs[k]];
        if (next[arc.to] != kLogZero) sum = log_add(sum, arc.log_prob + density[arc.to] + next[arc.to]);
      }
      beta[i] = sum;
    }
  }
  double backward = kLogZero;
  for (int j = 0; j < nodes; ++j)
    if (net.log_entry[j] != kLogZero && fb.log_beta(0, j) != kLogZero)
      backward = log_add(backward, net.log_entry[j] + b(0, j) + fb.log_beta(0, j));
  fb.log_likelihood = total;
  fb.backward_log_likelihood = backward;
  return fb;
}

LogMatrix occupation(const ForwardBackward& fb) {
  LogMatrix gamma(fb.log_alpha.rows(), fb.log_alpha.cols());
  const Eigen::Index size = gamma.size();
  const double* a = fb.log_alpha.data();
  const double* b = fb.log_beta.data();
  double* g = gamma.data();
  for (Eigen::Index k = 0; k < size; ++k)
    g[k] = (a[k] == kLogZero || b[k] == kLogZero) ? 0.0 : std::exp(a[k] + b[k] - fb.log_likelihood);
  return gamma;
}

}  // namespace likeness::hmm
