// Tree clustering from planted state statistics: a left-bilabial effect on one state makes that
// tree's first split L_Bilabial; the state with no effect stays one leaf; a minimum occupancy
// above what any child could have stops all splits.
#include <gtest/gtest.h>

#include <random>

#include "avatar/hmm/clustering.h"
#include "avatar/hmm/questions.h"
#include "avatar/hmm/tree_lookup.h"
#include "avatar/hmm/triphones.h"

namespace likeness::hmm {
namespace {

const std::vector<std::string> kLefts = {"P", "B", "M", "T", "D", "K", "S", "F", "N", "IY1"};
const std::vector<std::string> kRights = {"T", "K", "S", "IY1"};
constexpr double kOccupancy = 40.0, kVariance = 0.1, kEffect = 1.0;

bool bilabial(const std::string& phone) { return phone == "P" || phone == "B" || phone == "M"; }

// The monophones the planted triphones are cloned from (3 dimensions).
ModelSet aa1_and_sil() {
  ModelSet set;
  set.dim = 3;
  set.variance_floor = Eigen::VectorXd::Constant(3, 1e-3);
  add_model(set, "AA1", left_to_right_transitions(2));
  add_model(set, "SIL", left_to_right_transitions(3));
  return set;
}

// AA1 monophone plus 40 triphones L-AA1+R; state 0's mean moves by kEffect on dimension 0 after a
// bilabial, state 1's does not; both get a little per-triphone noise (0.02) as estimates would.
ModelSet planted_triphone_statistics() {
  ModelSet set = aa1_and_sil();
  std::vector<std::vector<std::string>> transcriptions;
  for (const std::string& l : kLefts)
    for (const std::string& r : kRights) transcriptions.push_back({triphone_name(l, "AA1", r)});
  clone_triphones(set, transcriptions);
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (const std::string& l : kLefts)
    for (const std::string& r : kRights)
      for (int p = 0; p < 2; ++p) {
        State& s = set.states[set.hmm(triphone_name(l, "AA1", r)).states[p]];
        s.mean = Eigen::Vector3d(noise(rng), 1.0 + noise(rng), -1.0 + noise(rng));
        if (p == 0 && bilabial(l)) s.mean[0] += kEffect;
        s.variance = Eigen::VectorXd::Constant(3, kVariance);
        s.occupancy = kOccupancy;
      }
  return set;
}

const TreeSummary& summary_of(const ClusterReport& report, int position) {
  for (const TreeSummary& t : report.trees)
    if (t.centre == "AA1" && t.position == position) return t;
  throw std::runtime_error("no tree");
}

// The same AA1 statistics named as quinphones S^L-AA1+T=RR, with state 0 moved when the phone two
// to the right is rounded (UW1): only a width-2 question set can see it.
ModelSet planted_far_right_statistics() {
  ModelSet set = aa1_and_sil();
  const std::vector<std::string> far = {"UW1", "IY1", "AE1", "EH1"};
  std::vector<std::vector<std::string>> transcriptions;
  for (const std::string& l : kLefts)
    for (const std::string& rr : far) transcriptions.push_back({quinphone_name("S", l, "AA1", "T", rr)});
  clone_triphones(set, transcriptions);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (const std::string& l : kLefts)
    for (const std::string& rr : far)
      for (int p = 0; p < 2; ++p) {
        State& s = set.states[set.hmm(quinphone_name("S", l, "AA1", "T", rr)).states[p]];
        s.mean = Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        if (p == 0 && rr == "UW1") s.mean[0] += kEffect;
        s.variance = Eigen::VectorXd::Constant(3, kVariance);
        s.occupancy = kOccupancy;
      }
  return set;
}

TEST(Clustering, PlantedFarRightEffectNeedsQuinphoneQuestions) {
  ModelSet wide = planted_far_right_statistics();
  const ClusterReport report = cluster_states(wide, default_english_questions(2), {50.0, 100.0});
  EXPECT_EQ(wide.context_width(), 2);
  const TreeSummary& first = summary_of(report, 0);
  EXPECT_EQ(first.root_question.substr(0, 3), "RR_") << first.root_question;
  EXPECT_EQ(first.leaves, 2);
  const int rounded = state_for(wide, "S^K-AA1+T=UW1", 0), spread = state_for(wide, "S^K-AA1+T=IY1", 0);
  EXPECT_NE(rounded, spread);
  EXPECT_NEAR(wide.states[rounded].mean[0] - wide.states[spread].mean[0], kEffect, 0.05);
  // An unseen quinphone follows the tree by its far right phone.
  EXPECT_EQ(state_for(wide, "Z^ZH-AA1+K=UW1", 0), rounded);

  // Negative control: with the triphone questions alone the effect is invisible (the near
  // contexts carry none of it), so the tree cannot split on it.
  ModelSet narrow = planted_far_right_statistics();
  const ClusterReport triphone_only = cluster_states(narrow, default_english_questions(1), {50.0, 100.0});
  EXPECT_EQ(narrow.context_width(), 1);
  EXPECT_NE(summary_of(triphone_only, 0).root_question.substr(0, 3), "RR_");
  EXPECT_EQ(summary_of(triphone_only, 0).leaves, 1) << "no near-context question explains it";
}

TEST(Clustering, PlantedLeftBilabialEffectSplitsFirstOnLBilabial) {
  ModelSet set = planted_triphone_statistics();
  const std::vector<Question> questions = default_english_questions();
  const ClusterReport report = cluster_states(set, questions, {50.0, 100.0});
  for (const TreeSummary& t : report.trees) std::cout << describe(t) << '\n';
  ASSERT_EQ(report.trees.size(), 2u);
  const TreeSummary& first = summary_of(report, 0);
  EXPECT_EQ(first.root_question, "L_Bilabial");
  EXPECT_EQ(first.leaves, 2) << "noise alone (0.02 against a variance of 0.1) is below the threshold";
  EXPECT_GT(first.gain, 500.0) << "about 0.5 * 1600 * log(0.31 / 0.1)";
  EXPECT_EQ(summary_of(report, 1).leaves, 1) << "no planted effect: no split";
  EXPECT_EQ(summary_of(report, 1).root_question, "");
  EXPECT_NO_THROW(validate(set, "clustered"));
  EXPECT_EQ(report.states_before, 2 + 3 + 80);
  EXPECT_EQ(report.states_after, 2 + 3 + 3) << "monophones kept, 2 + 1 leaves";

  // The leaves hold the pooled statistics: the bilabial leaf's mean is moved by the effect.
  const int after_b = state_for(set, "B-AA1+T", 0), after_k = state_for(set, "K-AA1+T", 0);
  EXPECT_NE(after_b, after_k);
  EXPECT_NEAR(set.states[after_b].mean[0] - set.states[after_k].mean[0], kEffect, 0.05);
  EXPECT_NEAR(set.states[after_b].occupancy, 3 * 4 * kOccupancy, 1e-9);
  EXPECT_NEAR(set.states[after_b].variance[1], kVariance, 0.01);
  EXPECT_EQ(state_for(set, "B-AA1+T", 1), state_for(set, "K-AA1+T", 1));
  // Triphones the data never had follow the tree: M (bilabial) with an unseen right context.
  EXPECT_EQ(state_for(set, "M-AA1+ZH", 0), after_b);
  EXPECT_EQ(state_for(set, "ZH-AA1+M", 0), after_k);
  EXPECT_EQ(set.hmm("B-AA1+T").states[0], after_b) << "seen triphones point at their leaf";
}

TEST(Clustering, MinimumOccupancyStopsSplits) {
  ModelSet set = planted_triphone_statistics();
  const std::vector<Question> questions = default_english_questions();
  // 1,600 frames per tree: no split can give both children 1,000.
  const ClusterReport report = cluster_states(set, questions, {50.0, 1000.0});
  EXPECT_EQ(summary_of(report, 0).leaves, 1);
  EXPECT_EQ(summary_of(report, 1).leaves, 1);
}

TEST(Clustering, QuestionsAreTheCallersData) {
  ModelSet set = planted_triphone_statistics();
  // Only right-context questions: the left effect cannot be found, and noise is below threshold.
  std::vector<Question> questions;
  for (const Question& q : default_english_questions())
    if (q.context == Context::Right) questions.push_back(q);
  const ClusterReport report = cluster_states(set, questions, {50.0, 100.0});
  EXPECT_EQ(summary_of(report, 0).leaves, 1);
  EXPECT_EQ(set.questions.size(), questions.size());
}

}  // namespace
}  // namespace likeness::hmm
