// The training sequence of the paper's section 3.2 on planted data with a coarticulation
// effect: monophones from a flat start, triphones cloned and re-estimated, states clustered, tied
// triphones re-estimated. The planted effect (the onset of AA1 after a bilabial) must come out
// as the first split of AA1's first-state tree, and nowhere in the second state's tree.
#include <gtest/gtest.h>

#include "avatar/hmm/baum_welch.h"
#include "avatar/hmm/clustering.h"
#include "avatar/hmm/flat_start.h"
#include "avatar/hmm/questions.h"
#include "avatar/hmm/tree_lookup.h"
#include "avatar/hmm/triphones.h"
#include "tests/hmm/planted_hmm.h"

namespace likeness::hmm {
namespace {

// P B M are bilabial; F (labial, not bilabial) and N (voiced like B M) keep other questions
// (L_Labial, L_Voiced) from describing the same split.
const std::vector<std::string> kConsonants = {"P", "B", "M", "F", "T", "K", "N"};
constexpr double kOnsetShift = 1.5;  // on dimension 2, after a bilabial

bool bilabial(const std::string& p) { return p == "P" || p == "B" || p == "M"; }

struct Corpus {
  ModelSet truth;
  std::vector<Utterance> monophone_utterances;
};

Corpus planted_corpus(int count) {
  Corpus c;
  ModelSet& truth = c.truth;
  truth.dim = 3;
  truth.variance_floor = Eigen::VectorXd::Constant(3, 1e-3);
  add_model(truth, "SIL", left_to_right_transitions(3, 0.7));
  add_model(truth, "AA1", left_to_right_transitions(2, 0.65));
  for (const std::string& p : kConsonants) add_model(truth, p, left_to_right_transitions(2, 0.5));
  const auto v = [](double x, double y, double z) { return Eigen::Vector3d(x, y, z).eval(); };
  const Eigen::VectorXd var = Eigen::VectorXd::Constant(3, 0.2);
  testing::set_state(truth, "SIL", 0, v(0, 0, -2), var);
  testing::set_state(truth, "SIL", 1, v(0, 0.5, -3), var);
  testing::set_state(truth, "SIL", 2, v(0, 0, -2), var);
  testing::set_state(truth, "AA1", 0, v(0, 2, 1), var);
  testing::set_state(truth, "AA1", 1, v(0, 3.5, 2), var);
  for (size_t k = 0; k < kConsonants.size(); ++k) {
    const double x = k % 2 ? 2.5 : -2.5, y = -1.0 - 0.7 * static_cast<double>(k);
    testing::set_state(truth, kConsonants[k], 0, v(x, y, 0), var);
    testing::set_state(truth, kConsonants[k], 1, v(x, y - 0.5, 0.5), var);
  }
  // Sample with triphone names: the truth's AA1 triphones carry the effect, the others are
  // clones of their monophones.
  std::mt19937 rng(21);
  std::uniform_int_distribution<int> syllables(3, 5);
  std::uniform_int_distribution<size_t> consonant(0, kConsonants.size() - 1);
  std::vector<std::vector<std::string>> monophones, triphones;
  for (int u = 0; u < count; ++u) {
    std::vector<std::string> phones = {"SIL"};
    for (int s = syllables(rng); s > 0; --s) phones.push_back(kConsonants[consonant(rng)]), phones.push_back("AA1");
    phones.push_back("SIL");
    monophones.push_back(phones);
    triphones.push_back(triphone_transcription(phones));
  }
  clone_triphones(truth, triphones);
  for (const auto& [name, model] : truth.hmms) {
    const TriphoneName parts = parse_triphone(name);
    if (parts.centre == "AA1" && bilabial(parts.left)) truth.states[model.states[0]].mean[2] += kOnsetShift;
  }
  for (int u = 0; u < count; ++u) {
    Utterance utt = testing::sample_utterance(truth, triphones[u], rng, "u" + std::to_string(u)).utterance;
    utt.models = monophones[u];
    c.monophone_utterances.push_back(std::move(utt));
  }
  return c;
}

TEST(Pipeline, PlantedCoarticulationBecomesTheFirstTreeSplit) {
  const Corpus corpus = planted_corpus(150);
  std::vector<Utterance> data = corpus.monophone_utterances;
  const auto log = [](const std::string& line) { std::cout << line << std::endl; };

  ModelSet set;
  set.dim = 3;
  add_model(set, "SIL", left_to_right_transitions(3));
  add_model(set, "AA1", left_to_right_transitions(2));
  for (const std::string& p : kConsonants) add_model(set, p, left_to_right_transitions(2));
  flat_start(set, data);
  const std::vector<PassReport> mono = train(set, data, 6, {}, log);

  std::vector<std::vector<std::string>> triphone_transcriptions;
  for (Utterance& u : data) u.models = triphone_transcription(u.models), triphone_transcriptions.push_back(u.models);
  const int cloned = clone_triphones(set, triphone_transcriptions);
  EXPECT_GT(cloned, 50);
  const std::vector<PassReport> tri = train(set, data, 2, {}, log);

  const ClusterReport clusters = cluster_states(set, default_english_questions(), {40.0, 30.0});
  for (const TreeSummary& t : clusters.trees) std::cout << describe(t) << '\n';
  const std::vector<PassReport> tied = train(set, data, 2, {}, log);

  // Triphones fit better than monophones; tying loses a little of that on the training data
  // (fewer parameters) but stays above the monophones.
  EXPECT_GT(tri.back().log_likelihood_per_frame, mono.back().log_likelihood_per_frame);
  EXPECT_GT(tied.back().log_likelihood_per_frame, mono.back().log_likelihood_per_frame);
  EXPECT_TRUE(tied.back().skipped.empty());

  const TreeSummary* onset = nullptr;
  const TreeSummary* offset = nullptr;
  for (const TreeSummary& t : clusters.trees) {
    if (t.centre == "AA1" && t.position == 0) onset = &t;
    if (t.centre == "AA1" && t.position == 1) offset = &t;
  }
  ASSERT_TRUE(onset && offset);
  EXPECT_EQ(onset->root_question, "L_Bilabial");
  EXPECT_EQ(onset->leaves, 2);
  EXPECT_EQ(offset->leaves, 1) << "no planted effect on AA1's second state";

  // The two onset leaves hold the planted means; an unseen triphone finds the right one.
  const State& after_p = set.states[state_for(set, "P-AA1+SIL", 0)];
  const State& after_t = set.states[state_for(set, "T-AA1+SIL", 0)];
  EXPECT_NEAR(after_p.mean[2], 1.0 + kOnsetShift, 0.15);
  EXPECT_NEAR(after_t.mean[2], 1.0, 0.15);
  EXPECT_EQ(state_for(set, "M-AA1+ZH", 0), state_for(set, "P-AA1+SIL", 0));
  EXPECT_NO_THROW(validate(set, "trained"));
}

}  // namespace
}  // namespace likeness::hmm
