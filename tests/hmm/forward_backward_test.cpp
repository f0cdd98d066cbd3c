// Forward-backward against brute-force enumeration of every state path, on a network small
// enough to enumerate; plus the decomposition checks (forward = backward, occupations sum to 1).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "avatar/hmm/forward_backward.h"
#include "avatar/hmm/log_math.h"
#include "avatar/hmm/viterbi.h"
#include "tests/hmm/planted_hmm.h"

namespace likeness::hmm {
namespace {

struct BruteForce {
  double log_total = kLogZero;
  double log_best = kLogZero;
  std::vector<int> best_path;
  size_t paths = 0;
  Eigen::MatrixXd occupation;  // T x nodes
};

// Sums over every node sequence of length T: entry, arcs, exit and the frame densities.
BruteForce enumerate(const Network& net, const NodeScores& scores) {
  const int frames = static_cast<int>(scores.log_density.rows()), nodes = net.node_count();
  BruteForce out;
  std::vector<double> path_logs;
  std::vector<std::vector<int>> paths;
  std::vector<int> path(frames);
  const auto arc_log = [&](int from, int to) {
    for (const NetworkArc& arc : net.arcs)
      if (arc.from == from && arc.to == to) return arc.log_prob;
    return kLogZero;
  };
  std::function<void(int, double)> walk = [&](int t, double log_p) {
    if (log_p == kLogZero) return;
    if (t == frames) {
      const double total = log_p + net.log_exit[path[frames - 1]];
      if (total == kLogZero) return;
      path_logs.push_back(total);
      paths.push_back(path);
      return;
    }
    for (int j = 0; j < nodes; ++j) {
      path[t] = j;
      const double step = t == 0 ? net.log_entry[j] : arc_log(path[t - 1], j);
      walk(t + 1, step == kLogZero ? kLogZero : log_p + step + scores.at(t, j));
    }
  };
  walk(0, 0.0);
  for (size_t k = 0; k < path_logs.size(); ++k) {
    out.log_total = log_add(out.log_total, path_logs[k]);
    if (path_logs[k] > out.log_best) out.log_best = path_logs[k], out.best_path = paths[k];
  }
  out.paths = paths.size();
  out.occupation = Eigen::MatrixXd::Zero(frames, nodes);
  for (size_t k = 0; k < path_logs.size(); ++k)
    for (int t = 0; t < frames; ++t) out.occupation(t, paths[k][t]) += std::exp(path_logs[k] - out.log_total);
  return out;
}

TEST(ForwardBackward, MatchesEnumerationOfAllPaths) {
  const ModelSet set = testing::planted_three_models();
  std::mt19937 rng(1);
  const std::vector<std::string> models = {"A", "B", "A"};
  const testing::SampledUtterance sample = testing::sample_utterance(set, models, rng, "tiny");
  // Extend or cut to 10 frames: 126 paths through the 6 states, few enough to enumerate.
  Eigen::MatrixXd frames = Eigen::MatrixXd::Zero(10, 3);
  for (int t = 0; t < 10; ++t) frames.row(t) = sample.utterance.observations.row(std::min<Eigen::Index>(t, sample.utterance.observations.rows() - 1));
  const Network net = chain_network(set, models);
  const NodeScores scores = score_nodes(set, net, frames);
  const ForwardBackward fb = forward_backward(net, scores);
  const BruteForce truth = enumerate(net, scores);
  ASSERT_TRUE(fb.aligned());
  EXPECT_EQ(truth.paths, 126u) << "C(9, 5): where the 5 state changes fall among 9 frame gaps";
  EXPECT_NEAR(fb.log_likelihood, truth.log_total, 1e-9 * std::abs(truth.log_total));
  EXPECT_NEAR(fb.backward_log_likelihood, fb.log_likelihood, 1e-9 * std::abs(truth.log_total));
  const LogMatrix gamma = occupation(fb);
  EXPECT_LT((gamma - truth.occupation).cwiseAbs().maxCoeff(), 1e-9);
  for (Eigen::Index t = 0; t < gamma.rows(); ++t) EXPECT_NEAR(gamma.row(t).sum(), 1.0, 1e-9) << "frame " << t;

  // Viterbi's best path and score are the enumeration's.
  const std::optional<Alignment> best = viterbi_align(set, net, frames);
  ASSERT_TRUE(best);
  EXPECT_NEAR(best->log_likelihood, truth.log_best, 1e-9 * std::abs(truth.log_best));
  std::vector<int> path;
  for (const ModelSegment& m : best->models)
    for (const StateSegment& s : m.states)
      for (int t = s.first_frame; t < s.end_frame; ++t) path.push_back(net.instances[&m - best->models.data()].first_node + s.position);
  EXPECT_EQ(path, truth.best_path);
}

TEST(ForwardBackward, StableOnLongUtterancesOfManyModels) {
  // 30 models, 100 frames, a 27-dimensional feature: per-frame densities near e^-40 would
  // underflow a linear-domain recursion within a few frames.
  ModelSet set;
  set.dim = 27;
  set.variance_floor = Eigen::VectorXd::Constant(27, 1e-4);
  for (int m = 0; m < 30; ++m) add_model(set, "M" + std::to_string(m), left_to_right_transitions(2, 0.6));
  std::mt19937 rng(4);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (State& s : set.states) {
    for (int d = 0; d < 27; ++d) s.mean[d] = 3.0 * normal(rng);
    s.variance = Eigen::VectorXd::Constant(27, 0.05);
  }
  std::vector<std::string> models;
  for (int m = 0; m < 30; ++m) models.push_back("M" + std::to_string(m));
  Eigen::MatrixXd frames(100, 27);
  for (Eigen::Index t = 0; t < 100; ++t)
    for (int d = 0; d < 27; ++d) frames(t, d) = 3.0 * normal(rng);  // unrelated to the models
  const Network net = chain_network(set, models);
  const ForwardBackward fb = forward_backward(net, score_nodes(set, net, frames));
  ASSERT_TRUE(fb.aligned());
  EXPECT_TRUE(std::isfinite(fb.log_likelihood));
  EXPECT_LT(fb.log_likelihood, -1e4) << "the data fits badly, as planted";
  EXPECT_NEAR(fb.backward_log_likelihood, fb.log_likelihood, 1e-9 * std::abs(fb.log_likelihood));
  const LogMatrix gamma = occupation(fb);
  for (Eigen::Index t = 0; t < gamma.rows(); ++t) ASSERT_NEAR(gamma.row(t).sum(), 1.0, 1e-8) << "frame " << t;
  EXPECT_FALSE(forward_backward(net, score_nodes(set, net, frames.topRows(59))).aligned())
      << "30 two-state models need 60 frames";
}

}  // namespace
}  // namespace likeness::hmm
