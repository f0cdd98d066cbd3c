#include "avatar/hmm/gaussian.h"

#include <cmath>
#include <numbers>
#include <unordered_map>

#include "avatar/hmm/network.h"

namespace likeness::hmm {

Eigen::VectorXd log_densities(const State& state, const Eigen::MatrixXd& frames) {
  const double dim = static_cast<double>(state.mean.size());
  const double log_normaliser = -0.5 * (dim * std::log(2.0 * std::numbers::pi) + state.variance.array().log().sum());
  // Direct differences rather than the expanded quadratic form: no cancellation, and at
  // T = 75, D = 27 the cost is small next to forward-backward's.
  const Eigen::ArrayXXd centred = frames.rowwise() - state.mean.transpose();
  return (log_normaliser - 0.5 * (centred.square().matrix() * state.variance.cwiseInverse()).array()).matrix();
}

NodeScores score_nodes(const ModelSet& set, const Network& net, const Eigen::MatrixXd& frames) {
  NodeScores scores;
  std::unordered_map<int, int> column_of;
  scores.column.reserve(net.node_state.size());
  for (const int s : net.node_state) {
    const auto [it, inserted] = column_of.emplace(s, static_cast<int>(scores.states.size()));
    if (inserted) scores.states.push_back(s);
    scores.column.push_back(it->second);
  }
  scores.log_density.resize(frames.rows(), static_cast<Eigen::Index>(scores.states.size()));
  for (size_t k = 0; k < scores.states.size(); ++k)
    scores.log_density.col(static_cast<Eigen::Index>(k)) = log_densities(set.states[scores.states[k]], frames);
  return scores;
}

}  // namespace likeness::hmm
