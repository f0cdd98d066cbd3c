#pragma once
// Diagonal-Gaussian log densities:
//   log N(x; mu, diag(v)) = -0.5 (D log 2 pi + sum_d log v_d) - 0.5 sum_d (x_d - mu_d)^2 / v_d
// computed per utterance for the states its network uses only: a tied-triphone set has
// thousands of states and an utterance touches about fifty, so constants for the whole pool
// would cost more than the densities.
#include <vector>

#include "avatar/hmm/model_set.h"

namespace likeness::hmm {

// Log densities of every frame (row) of `frames` under `state`.
Eigen::VectorXd log_densities(const State& state, const Eigen::MatrixXd& frames);

// Frame scores of a network's nodes, computed once per distinct pool state: a tied state (SIL at
// both ends of an utterance) is scored once.
struct NodeScores {
  std::vector<int> states;      // distinct pool states, in order of first use
  std::vector<int> column;      // per network node, its column in log_density
  Eigen::MatrixXd log_density;  // T x states.size()

  double at(int frame, int node) const { return log_density(frame, column[node]); }
};

struct Network;
NodeScores score_nodes(const ModelSet& set, const Network& net, const Eigen::MatrixXd& frames);

}  // namespace likeness::hmm
