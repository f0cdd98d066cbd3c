// Every CMU phone, in any context, gets valid tied states from a model trained on GRID's phones
// only; unseen centres go through the documented backoff.
#include <gtest/gtest.h>

#include <random>

#include "avatar/common/error.h"
#include "avatar/hmm/clustering.h"
#include "avatar/hmm/phones.h"
#include "avatar/hmm/questions.h"
#include "avatar/hmm/tree_lookup.h"
#include "avatar/hmm/triphones.h"

namespace likeness::hmm {
namespace {

// The model phones GRID's 51 words use (CMU dictionary pronunciations): no ER HH NG OY SH UH ZH,
// and of the stressable vowels only some variants.
const std::vector<std::string> kGridPhones = {
    "B",   "CH",  "D",   "DH",  "F",   "G",   "JH",  "K",   "L",   "M",   "N",   "P",   "R",   "S",
    "T",   "TH",  "V",   "W",   "Y",   "Z",   "AA1", "AE1", "AH0", "AH1", "AO1", "AW",  "AY1", "EH1",
    "EY1", "IH0", "IH1", "IY1", "OW0", "OW1", "UW1", "SIL"};

// Monophones for GRID's phones, triphones from random phone strings with random statistics,
// clustered with a low threshold so the trees really split.
ModelSet make_grid_like_clustered_set() {
  ModelSet set;
  set.dim = 2;
  set.variance_floor = Eigen::VectorXd::Constant(2, 1e-3);
  for (const std::string& p : kGridPhones) add_model(set, p, left_to_right_transitions(p == "SIL" ? 3 : 2));
  std::mt19937 rng(9);
  std::uniform_int_distribution<size_t> pick(0, kGridPhones.size() - 1);
  std::vector<std::vector<std::string>> transcriptions;
  for (int u = 0; u < 30; ++u) {
    std::vector<std::string> phones;
    for (int k = 0; k < 25; ++k) phones.push_back(kGridPhones[pick(rng)]);
    transcriptions.push_back(triphone_transcription(phones));
  }
  clone_triphones(set, transcriptions);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (State& s : set.states) {
    s.mean = Eigen::Vector2d(normal(rng), normal(rng));
    s.variance = Eigen::VectorXd::Constant(2, 0.5);
    s.occupancy = 20.0;
  }
  cluster_states(set, default_english_questions(), {1.0, 20.0});
  return set;
}

// Built once: the two tests that use it only read it.
const ModelSet& grid_like_clustered_set() {
  static const ModelSet set = make_grid_like_clustered_set();
  return set;
}

// Every name a caller may pass as a centre: the model phones, bare and secondary-stress vowels,
// stress marks on the vowels that have no variants.
std::vector<std::string> every_centre() {
  std::vector<std::string> out = model_phones();
  for (const std::string_view p : cmu_phones()) {
    out.emplace_back(p);
    if (is_vowel(p)) out.push_back(std::string(p) + "2");
  }
  out.push_back("AW1");
  out.push_back("OY0");
  return out;
}

TEST(Backoff, EveryChainEndsAtSilence) {
  for (const std::string& p : every_centre()) {
    const std::vector<std::string> chain = backoff_chain(p);
    EXPECT_EQ(chain.back(), "SIL") << p;
    EXPECT_LE(chain.size(), 11u) << p;
  }
  EXPECT_THROW(backoff_centre("XX"), Error);
  EXPECT_THROW(backoff_centre("B1"), Error);
  EXPECT_THROW(backoff_centre("AA3"), Error);
}

TEST(Backoff, GridsMissingPhonesMapToVisuallyNearTrainedPhones) {
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"SH", "CH"}, {"ZH", "JH"}, {"NG", "G"},   {"HH", "AH0"}, {"OY", "AO1"},
      {"UH", "UW1"}, {"ER1", "R"}, {"ER0", "ER1"}, {"AA0", "AA1"}, {"AA2", "AA1"}, {"AW1", "AW"}};
  for (const auto& [phone, next] : expected) EXPECT_EQ(backoff_centre(phone), next) << phone;
  EXPECT_EQ(backoff_centre("SIL"), std::nullopt);
  // The first trained phone on each chain is one GRID has.
  for (const std::string& p : every_centre()) {
    const std::vector<std::string> chain = backoff_chain(p);
    bool found = false;
    for (const std::string& c : chain) found = found || std::find(kGridPhones.begin(), kGridPhones.end(), c) != kGridPhones.end();
    EXPECT_TRUE(found) << p;
  }
}

TEST(Backoff, EveryPhoneInAnyContextGetsValidStates) {
  const ModelSet& set = grid_like_clustered_set();
  ASSERT_NO_THROW(validate(set, "grid-like"));
  int split_trees = 0;
  for (const StateTree& t : set.trees) split_trees += t.nodes.size() > 1;
  ASSERT_GT(split_trees, 10) << "the trees should really split for this test to mean something";

  std::vector<std::string> contexts = every_centre();
  contexts.push_back("XX");  // an unknown context answers no to every question
  std::mt19937 rng(3);
  std::uniform_int_distribution<size_t> pick(0, contexts.size() - 1);
  size_t checked = 0;
  for (const std::string& centre : every_centre()) {
    if (centre == "SIL") continue;
    std::vector<std::pair<std::string, std::string>> pairs;
    for (const std::string& c : contexts) pairs.push_back({c, "T"}), pairs.push_back({"AA1", c});
    for (int k = 0; k < 40; ++k) pairs.push_back({contexts[pick(rng)], contexts[pick(rng)]});
    pairs.push_back({"", ""});
    for (const auto& [l, r] : pairs) {
      const std::string name = triphone_name(l, centre, r);
      const ResolvedModel m = resolve_model(set, name);
      ASSERT_EQ(m.states.size(), 2u) << name;
      for (const int s : m.states) ASSERT_TRUE(s >= 0 && s < static_cast<int>(set.states.size())) << name;
      ASSERT_TRUE(m.transition >= 0 && m.transition < static_cast<int>(set.transitions.size())) << name;
      // A trained triphone answers itself; its states must be the ones its trees give.
      if (m.source == name) {
        const TriphoneName parts = parse_triphone(name);
        for (const StateTree& t : set.trees) {
          if (t.centre != parts.centre) continue;
          ASSERT_EQ(walk_tree(set, t, parts), m.states[t.position]) << name;
        }
      } else {
        ASSERT_EQ(m.source.rfind("tree ", 0), 0u) << name << " answered by " << m.source;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 10000u);
  EXPECT_EQ(resolve_model(set, "SIL").states.size(), 3u);
  // A bare SIL (no context named) is silence between silences, answered by SIL's trees.
  EXPECT_EQ(state_for(set, "SIL", 2), state_for(set, "SIL-SIL+SIL", 2));
  EXPECT_THROW(state_for(set, "SIL", 3), Error);
  EXPECT_THROW(resolve_model(set, "T-XX+T"), Error);
}

TEST(Backoff, UnseenCentresUseTheBackedOffCentresTreeWithTheirOwnContexts) {
  const ModelSet& set = grid_like_clustered_set();
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"SH", "CH"}, {"ZH", "JH"}, {"NG", "G"}, {"HH", "AH0"}, {"OY", "AO1"}, {"UH", "UW1"},
      {"ER1", "R"}, {"ER0", "R"}, {"AA0", "AA1"}, {"EH0", "EH1"}};
  for (const auto& [unseen, trained] : pairs)
    for (const auto& [l, r] : {std::pair{"B", "IY1"}, {"S", "AA1"}, {"SIL", "M"}, {"UW1", "SIL"}}) {
      const ResolvedModel a = resolve_model(set, triphone_name(l, unseen, r));
      EXPECT_EQ(a.states, resolve_model(set, triphone_name(l, trained, r)).states) << unseen << " " << l << " " << r;
      EXPECT_EQ(a.source, "tree " + trained);
    }
}

TEST(Backoff, MonophoneSetsBackOffToMonophones) {
  ModelSet set;
  set.dim = 1;
  set.variance_floor = Eigen::VectorXd::Constant(1, 1e-3);
  add_model(set, "CH", left_to_right_transitions(2));
  add_model(set, "SIL", left_to_right_transitions(3));
  EXPECT_EQ(resolve_model(set, "T-SH+IY1").states, set.hmm("CH").states);
  EXPECT_EQ(resolve_model(set, "T-M+IY1").states, set.hmm("SIL").states) << "M -> SIL";
  EXPECT_EQ(resolve_model(set, "T-AA1+IY1").states, set.hmm("SIL").states) << "AA1 -> AH1 -> AH0 -> SIL";
}

}  // namespace
}  // namespace likeness::hmm
