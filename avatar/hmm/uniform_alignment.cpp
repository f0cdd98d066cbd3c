#include "avatar/hmm/uniform_alignment.h"

#include <algorithm>
#include <cmath>

#include "avatar/common/error.h"
#include "avatar/hmm/gaussian.h"

namespace likeness::hmm {
namespace {

// Entry -> 1 and i -> i + 1 (the last to the exit) present, self-loops allowed (a segment of
// exactly S frames never loops), nothing else.
bool strictly_left_to_right(const Eigen::MatrixXd& a, int states) {
  if (a.rows() != states + 2 || a.cols() != states + 2) return false;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      const bool forward = (i == 0 && j == 1) || (i >= 1 && i <= states && j == i + 1);
      const bool self = i >= 1 && i <= states && j == i;
      if (forward ? !(a(i, j) > 0.0) : (!self && a(i, j) != 0.0)) return false;
    }
  return true;
}

// One self-loop for all emitting states, from their pooled counts: the mean state duration
// becomes T / S of the segments, the same for each state.
void pool_self_loops(Eigen::MatrixXd& a, const Eigen::MatrixXd& counts, double min_occupancy) {
  const Eigen::Index last = a.rows() - 2;
  double self = 0.0, total = 0.0;
  for (Eigen::Index i = 1; i <= last; ++i) self += counts(i, i), total += counts(i, i) + counts(i, i + 1);
  if (!(total > 0.0) || total < min_occupancy) return;  // as update_model: too few to re-estimate
  const double p = std::min(self / total, 0.999);  // the forward arc stays open
  for (Eigen::Index i = 1; i <= last; ++i) a(i, i) = p, a(i, i + 1) = 1.0 - p;
}

}  // namespace

Accumulators accumulate_uniform(const ModelSet& set, std::span<const Utterance> utterances) {
  Accumulators acc(set);
  for (const Utterance& u : utterances) {
    if (u.models.size() != 1) throw Error("uniform alignment: utterance '" + u.id + "' names " + std::to_string(u.models.size()) + " models, not one");
    const auto it = set.hmms.find(u.models.front());
    if (it == set.hmms.end()) throw Error("uniform alignment: utterance '" + u.id + "' names unknown model '" + u.models.front() + "'");
    if (u.observations.cols() != set.dim)
      throw Error("uniform alignment: utterance '" + u.id + "' has " + std::to_string(u.observations.cols()) +
                  " dimensions, the models " + std::to_string(set.dim));
    const Hmm& h = it->second;
    const int states = static_cast<int>(h.states.size());
    const long long frames = u.observations.rows();
    const Eigen::MatrixXd& a = set.transitions[static_cast<size_t>(h.transition)];
    if (!strictly_left_to_right(a, states))
      throw Error("uniform alignment: model '" + u.models.front() + "' is not strictly left-to-right");
    if (frames < states) {
      acc.skipped.push_back(u.id);
      continue;
    }
    Eigen::MatrixXd& counts = acc.transition_counts[static_cast<size_t>(h.transition)];
    counts(0, 1) += 1.0;
    double log_likelihood = std::log(a(0, 1));
    long long begin = 0;
    for (int s = 0; s < states; ++s) {
      // Frames t with floor(S (t + 0.5) / T) == s.
      long long end = begin;
      while (end < frames && (states * (2 * end + 1)) / (2 * frames) == s) ++end;
      const Eigen::Index n = static_cast<Eigen::Index>(end - begin);
      const int pool = h.states[static_cast<size_t>(s)];
      const auto block = u.observations.middleRows(static_cast<Eigen::Index>(begin), n);
      acc.occupancy[pool] += double(n);
      acc.sum.col(pool) += block.colwise().sum().transpose();
      acc.sum_squares.col(pool) += block.array().square().colwise().sum().transpose().matrix();
      log_likelihood += log_densities(set.states[static_cast<size_t>(pool)], block).sum();
      counts(s + 1, s + 1) += double(n - 1);
      counts(s + 1, s + 2) += 1.0;
      if (n > 1) log_likelihood += double(n - 1) * std::log(a(s + 1, s + 1));
      log_likelihood += std::log(a(s + 1, s + 2));
      begin = end;
    }
    acc.log_likelihood += log_likelihood;
    acc.frames += frames;
    ++acc.utterances;
  }
  return acc;
}

PassReport reestimate_uniform(ModelSet& set, std::span<const Utterance> utterances, const UpdateOptions& update) {
  const Accumulators acc = accumulate_uniform(set, utterances);
  update_model(set, acc, update);
  if (update.update_transitions)
    for (size_t k = 0; k < set.transitions.size(); ++k)
      pool_self_loops(set.transitions[k], acc.transition_counts[k], update.min_occupancy);
  return pass_report(acc);
}

}  // namespace likeness::hmm
