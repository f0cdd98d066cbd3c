#pragma once
// Diagonal-Gaussian log densities with the per-state constants computed once per pass:
//   log N(x; mu, diag(v)) = -0.5 (D log 2 pi + sum_d log v_d) - 0.5 sum_d (x_d - mu_d)^2 / v_d
#include <span>
#include <vector>

#include "avatar/hmm/model_set.h"

namespace likeness::hmm {

class GaussianTable {
 public:
  explicit GaussianTable(const ModelSet& set);

  double log_density(int state, const Eigen::Ref<const Eigen::VectorXd>& x) const;

  // T x states.size(): column k holds log densities of every frame under states[k].
  Eigen::MatrixXd log_densities(const Eigen::MatrixXd& frames, std::span<const int> states) const;

 private:
  Eigen::MatrixXd mean_, inverse_variance_;  // D x S
  Eigen::VectorXd log_normaliser_;           // S
};

// Frame scores of a network's nodes, computed once per distinct pool state: a tied state (SIL at
// both ends of an utterance) is scored once.
struct NodeScores {
  std::vector<int> states;   // distinct pool states, in order of first use
  std::vector<int> column;   // per network node, its column in log_density
  Eigen::MatrixXd log_density;  // T x states.size()

  double at(int frame, int node) const { return log_density(frame, column[node]); }
};

struct Network;
NodeScores score_nodes(const GaussianTable& table, const Network& net, const Eigen::MatrixXd& frames);

}  // namespace likeness::hmm
