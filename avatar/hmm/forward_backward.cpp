#include "avatar/hmm/forward_backward.h"

#include <cmath>


namespace likeness::hmm {

ForwardBackward forward_backward(const Network& net, const NodeScores& scores) {
  ForwardBackward fb;
  const int frames = static_cast<int>(scores.log_density.rows());
  const int nodes = net.node_count();
  if (frames == 0 || frames < net.min_frames) return fb;
  fb.log_alpha = LogMatrix::Constant(frames, nodes, kLogZero);
  fb.log_beta = LogMatrix::Constant(frames, nodes, kLogZero);

  for (int j = 0; j < nodes; ++j)
    if (net.log_entry[j] != kLogZero) fb.log_alpha(0, j) = net.log_entry[j] + scores.at(0, j);
  for (int t = 1; t < frames; ++t) {
    for (int j = 0; j < nodes; ++j) {
      double sum = kLogZero;
      for (int k = net.in_begin[j]; k < net.in_begin[j + 1]; ++k) {
        const NetworkArc& arc = net.arcs[k];
        const double from = fb.log_alpha(t - 1, arc.from);
        if (from != kLogZero) sum = log_add(sum, from + arc.log_prob);
      }
      if (sum != kLogZero) fb.log_alpha(t, j) = sum + scores.at(t, j);
    }
  }
  double total = kLogZero;
  for (int j = 0; j < nodes; ++j)
    if (net.log_exit[j] != kLogZero && fb.log_alpha(frames - 1, j) != kLogZero)
      total = log_add(total, fb.log_alpha(frames - 1, j) + net.log_exit[j]);
  if (total == kLogZero) return fb;

  for (int i = 0; i < nodes; ++i) fb.log_beta(frames - 1, i) = net.log_exit[i];
  for (int t = frames - 2; t >= 0; --t) {
    for (int i = 0; i < nodes; ++i) {
      double sum = kLogZero;
      for (int k = net.out_begin[i]; k < net.out_begin[i + 1]; ++k) {
        const NetworkArc& arc = net.arcs[net.out_arcs[k]];
        const double to = fb.log_beta(t + 1, arc.to);
        if (to != kLogZero) sum = log_add(sum, arc.log_prob + scores.at(t + 1, arc.to) + to);
      }
      fb.log_beta(t, i) = sum;
    }
  }
  double backward = kLogZero;
  for (int j = 0; j < nodes; ++j)
    if (net.log_entry[j] != kLogZero && fb.log_beta(0, j) != kLogZero)
      backward = log_add(backward, net.log_entry[j] + scores.at(0, j) + fb.log_beta(0, j));
  fb.log_likelihood = total;
  fb.backward_log_likelihood = backward;
  return fb;
}

LogMatrix occupation(const ForwardBackward& fb) {
  LogMatrix gamma(fb.log_alpha.rows(), fb.log_alpha.cols());
  for (Eigen::Index t = 0; t < gamma.rows(); ++t)
    for (Eigen::Index j = 0; j < gamma.cols(); ++j) {
      const double a = fb.log_alpha(t, j), b = fb.log_beta(t, j);
      gamma(t, j) = (a == kLogZero || b == kLogZero) ? 0.0 : std::exp(a + b - fb.log_likelihood);
    }
  return gamma;
}

}  // namespace likeness::hmm
