#include "avatar/hmm/uniform_alignment.h"

#include <cmath>

#include "avatar/common/error.h"
#include "avatar/hmm/gaussian.h"

namespace likeness::hmm {

Accumulators accumulate_uniform(const ModelSet& set, std::span<const Utterance> utterances) {
  Accumulators acc(set);
  for (const Utterance& u : utterances) {
    if (u.models.size() != 1) throw Error("uniform alignment: utterance '" + u.id + "' names " + std::to_string(u.models.size()) + " models, not one");
    const auto it = set.hmms.find(u.models.front());
    if (it == set.hmms.end()) throw Error("uniform alignment: utterance '" + u.id + "' names unknown model '" + u.models.front() + "'");
    const Hmm& h = it->second;
    const int states = static_cast<int>(h.states.size());
    const int frames = static_cast<int>(u.observations.rows());
    if (frames < states) {
      acc.skipped.push_back(u.id);
      continue;
    }
    const Eigen::MatrixXd& a = set.transitions[static_cast<size_t>(h.transition)];
    Eigen::MatrixXd& counts = acc.transition_counts[static_cast<size_t>(h.transition)];
    counts(0, 1) += 1.0;
    double log_likelihood = std::log(a(0, 1));
    int begin = 0;
    for (int s = 0; s < states; ++s) {
      // Frames t with floor(S (t + 0.5) / T) == s.
      int end = begin;
      while (end < frames && (states * (2 * end + 1)) / (2 * frames) == s) ++end;
      const int n = end - begin;
      const int pool = h.states[static_cast<size_t>(s)];
      const auto block = u.observations.middleRows(begin, n);
      acc.occupancy[pool] += n;
      acc.sum.col(pool) += block.colwise().sum().transpose();
      acc.sum_squares.col(pool) += block.array().square().colwise().sum().transpose().matrix();
      log_likelihood += log_densities(set.states[static_cast<size_t>(pool)], block).sum();
      counts(s + 1, s + 1) += n - 1;
      counts(s + 1, s + 2) += 1.0;
      log_likelihood += (n - 1) * std::log(a(s + 1, s + 1)) + std::log(a(s + 1, s + 2));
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
  PassReport report;
  report.total_log_likelihood = acc.log_likelihood;
  report.frames_used = acc.frames;
  report.utterances_used = acc.utterances;
  report.log_likelihood_per_frame = acc.frames > 0 ? acc.log_likelihood / static_cast<double>(acc.frames) : 0.0;
  report.skipped = acc.skipped;
  return report;
}

}  // namespace likeness::hmm
