#include "avatar/hmm/flat_start.h"

#include "avatar/common/error.h"

namespace likeness::hmm {

GlobalStatistics global_statistics(std::span<const Utterance> utterances) {
  GlobalStatistics g;
  if (utterances.empty()) throw Error("global statistics: no utterances");
  const Eigen::Index dim = utterances.front().observations.cols();
  g.mean = Eigen::VectorXd::Zero(dim);
  for (const Utterance& u : utterances) {
    if (u.observations.cols() != dim)
      throw Error("utterance '" + u.id + "' has dimension " + std::to_string(u.observations.cols()) +
                  ", expected " + std::to_string(dim));
    g.mean += u.observations.colwise().sum().transpose();
    g.frames += u.observations.rows();
  }
  if (g.frames == 0) throw Error("global statistics: the utterances have no frames");
  g.mean /= static_cast<double>(g.frames);
  // Second pass about the mean: no cancellation from sum(x^2) - N mean^2.
  g.variance = Eigen::VectorXd::Zero(dim);
  for (const Utterance& u : utterances)
    g.variance += (u.observations.rowwise() - g.mean.transpose()).array().square().colwise().sum().matrix().transpose();
  g.variance /= static_cast<double>(g.frames);
  return g;
}

void flat_start(ModelSet& set, std::span<const Utterance> utterances, double floor_fraction) {
  const GlobalStatistics g = global_statistics(utterances);
  if (g.mean.size() != set.dim)
    throw Error("flat start: data dimension " + std::to_string(g.mean.size()) + " differs from the model's " +
                std::to_string(set.dim));
  // A constant dimension would give a zero floor; keep the floor positive so the set validates.
  set.variance_floor = (floor_fraction * g.variance).cwiseMax(1e-12);
  const Eigen::VectorXd variance = g.variance.cwiseMax(set.variance_floor);
  for (State& state : set.states) {
    state.mean = g.mean;
    state.variance = variance;
    state.occupancy = 0.0;
  }
}

}  // namespace likeness::hmm
