#include "avatar/hmm/accumulators.h"

#include <cassert>
#include <cmath>

namespace likeness::hmm {

Accumulators::Accumulators(const ModelSet& set)
    : occupancy(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(set.states.size()))),
      sum(Eigen::MatrixXd::Zero(set.dim, occupancy.size())),
      sum_squares(Eigen::MatrixXd::Zero(set.dim, occupancy.size())) {
  transition_counts.reserve(set.transitions.size());
  for (const Eigen::MatrixXd& a : set.transitions) transition_counts.push_back(Eigen::MatrixXd::Zero(a.rows(), a.cols()));
}

void Accumulators::add(const Accumulators& other) {
  assert(other.occupancy.size() == occupancy.size() && other.transition_counts.size() == transition_counts.size());
  occupancy += other.occupancy;
  sum += other.sum;
  sum_squares += other.sum_squares;
  for (size_t k = 0; k < transition_counts.size(); ++k) transition_counts[k] += other.transition_counts[k];
  log_likelihood += other.log_likelihood;
  frames += other.frames;
  utterances += other.utterances;
  skipped.insert(skipped.end(), other.skipped.begin(), other.skipped.end());
}

void accumulate(const Network& net, const NodeScores& scores, const ForwardBackward& fb,
                const Eigen::MatrixXd& frames, Accumulators& acc) {
  assert(fb.aligned());
  const int count = static_cast<int>(frames.rows());
  const int nodes = net.node_count();
  const LogMatrix gamma = occupation(fb);

  // Occupation per distinct state, then the moments as two small matrix products.
  Eigen::MatrixXd per_state = Eigen::MatrixXd::Zero(count, static_cast<Eigen::Index>(scores.states.size()));
  for (int j = 0; j < nodes; ++j) per_state.col(scores.column[j]) += gamma.col(j);
  const Eigen::MatrixXd first = frames.transpose() * per_state;
  const Eigen::MatrixXd second = frames.array().square().matrix().transpose() * per_state;
  for (size_t k = 0; k < scores.states.size(); ++k) {
    const int s = scores.states[k];
    const Eigen::Index c = static_cast<Eigen::Index>(k);
    acc.occupancy[s] += per_state.col(c).sum();
    acc.sum.col(s) += first.col(c);
    acc.sum_squares.col(s) += second.col(c);
  }

  const auto add = [&](const TransitionCell& cell, double value) {
    if (cell.transition >= 0) acc.transition_counts[cell.transition](cell.row, cell.col) += value;
  };
  for (int j = 0; j < nodes; ++j) {
    if (net.log_entry[j] != kLogZero) add(net.entry_cell[j], gamma(0, j));
    if (net.log_exit[j] != kLogZero && fb.log_alpha(count - 1, j) != kLogZero)
      add(net.exit_cell[j], std::exp(fb.log_alpha(count - 1, j) + net.log_exit[j] - fb.log_likelihood));
  }
  // Expected traversals of each arc: sum_t alpha_t(i) a_ij b_j(o_t+1) beta_t+1(j) / P(O).
  const LogMatrix b = node_log_densities(net, scores);
  const double* alpha = fb.log_alpha.data();
  const double* beta = fb.log_beta.data();
  const double* density = b.data();
  for (const NetworkArc& arc : net.arcs) {
    double total = 0.0;
    for (int t = 0; t + 1 < count; ++t) {
      const double a = alpha[t * nodes + arc.from], after = beta[(t + 1) * nodes + arc.to];
      if (a == kLogZero || after == kLogZero) continue;
      total += std::exp(a + arc.log_prob + density[(t + 1) * nodes + arc.to] + after - fb.log_likelihood);
    }
    add(arc.cell, total);
    add(arc.entry_cell, total);
  }
  acc.log_likelihood += fb.log_likelihood;
  acc.frames += count;
  acc.utterances += 1;
}

namespace {

// Transitions the topology allows never reach exactly 0: a state whose exit probability
// underflowed would make its model unable to finish, and no later pass could bring it back.
// Entries below the floor are raised to it and the others scaled down, repeated until stable
// (the constrained maximum-likelihood multinomial).
constexpr double kMinTransition = 1e-5;

Eigen::RowVectorXd floor_probabilities(Eigen::RowVectorXd p, const Eigen::RowVectorXd& allowed) {
  Eigen::RowVectorXd pinned = Eigen::RowVectorXd::Zero(p.size());
  for (Eigen::Index round = 0; round < p.size(); ++round) {
    bool changed = false;
    for (Eigen::Index j = 0; j < p.size(); ++j)
      if (allowed[j] > 0.0 && pinned[j] == 0.0 && p[j] < kMinTransition) pinned[j] = 1.0, changed = true;
    if (!changed) break;
    const double pinned_mass = kMinTransition * pinned.sum();
    double free_mass = 0.0;
    for (Eigen::Index j = 0; j < p.size(); ++j)
      if (pinned[j] == 0.0) free_mass += p[j];
    for (Eigen::Index j = 0; j < p.size(); ++j)
      p[j] = pinned[j] > 0.0 ? kMinTransition : (free_mass > 0.0 ? p[j] * (1.0 - pinned_mass) / free_mass : 0.0);
  }
  return p;
}

}  // namespace

void update_model(ModelSet& set, const Accumulators& acc, const UpdateOptions& options) {
  for (size_t s = 0; s < set.states.size(); ++s) {
    State& state = set.states[s];
    const Eigen::Index c = static_cast<Eigen::Index>(s);
    const double occ = acc.occupancy[c];
    state.occupancy = occ;
    if (occ < options.min_occupancy) continue;
    const Eigen::VectorXd mean = acc.sum.col(c) / occ;
    if (options.update_variances) {
      // About the new mean (when means are held, the ML variance is about the held mean).
      const Eigen::VectorXd centre = options.update_means ? mean : state.mean;
      const Eigen::VectorXd variance =
          acc.sum_squares.col(c) / occ - 2.0 * centre.cwiseProduct(mean) + centre.cwiseProduct(centre);
      state.variance = variance.cwiseMax(set.variance_floor);
    }
    if (options.update_means) state.mean = mean;
  }
  if (!options.update_transitions) return;
  for (size_t k = 0; k < set.transitions.size(); ++k) {
    Eigen::MatrixXd& a = set.transitions[k];
    const Eigen::MatrixXd& counts = acc.transition_counts[k];
    // The entry row is re-estimated from how often each state starts the model; for a
    // left-to-right model it stays 1 on the first state.
    for (Eigen::Index i = 0; i + 1 < a.rows(); ++i) {
      const double total = counts.row(i).sum();
      if (total < options.min_occupancy) continue;
      const Eigen::RowVectorXd allowed = (a.row(i).array() > 0.0).cast<double>();
      a.row(i) = floor_probabilities(counts.row(i) / total, allowed);
    }
  }
}

}  // namespace likeness::hmm
