#include "avatar/hmm/gaussian.h"

#include <cmath>
#include <numbers>
#include <unordered_map>

#include "avatar/hmm/network.h"

namespace likeness::hmm {

GaussianTable::GaussianTable(const ModelSet& set) {
  const Eigen::Index count = static_cast<Eigen::Index>(set.states.size());
  mean_.resize(set.dim, count);
  inverse_variance_.resize(set.dim, count);
  log_normaliser_.resize(count);
  const double log_two_pi = std::log(2.0 * std::numbers::pi);
  for (Eigen::Index s = 0; s < count; ++s) {
    const State& state = set.states[s];
    mean_.col(s) = state.mean;
    inverse_variance_.col(s) = state.variance.cwiseInverse();
    log_normaliser_[s] = -0.5 * (set.dim * log_two_pi + state.variance.array().log().sum());
  }
}

double GaussianTable::log_density(int state, const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const double mahalanobis =
      ((x - mean_.col(state)).array().square() * inverse_variance_.col(state).array()).sum();
  return log_normaliser_[state] - 0.5 * mahalanobis;
}

Eigen::MatrixXd GaussianTable::log_densities(const Eigen::MatrixXd& frames, std::span<const int> states) const {
  Eigen::MatrixXd out(frames.rows(), static_cast<Eigen::Index>(states.size()));
  for (Eigen::Index k = 0; k < out.cols(); ++k) {
    const int s = states[k];
    // Direct differences rather than the expanded quadratic form: no cancellation, and at
    // T = 75, D = 27 the cost is small next to forward-backward's.
    const Eigen::ArrayXXd centred = frames.rowwise() - mean_.col(s).transpose();
    out.col(k) = (log_normaliser_[s] -
                  0.5 * (centred.square().matrix() * inverse_variance_.col(s)).array())
                     .matrix();
  }
  return out;
}

NodeScores score_nodes(const GaussianTable& table, const Network& net, const Eigen::MatrixXd& frames) {
  NodeScores scores;
  std::unordered_map<int, int> column_of;
  scores.column.reserve(net.node_state.size());
  for (const int s : net.node_state) {
    const auto [it, inserted] = column_of.emplace(s, static_cast<int>(scores.states.size()));
    if (inserted) scores.states.push_back(s);
    scores.column.push_back(it->second);
  }
  scores.log_density = table.log_densities(frames, scores.states);
  return scores;
}

}  // namespace likeness::hmm
