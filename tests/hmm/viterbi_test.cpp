// Forced alignment recovers a planted segmentation; the word network picks the pronunciation
// with SIL exactly when the data has the pause.
#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "avatar/hmm/topology.h"
#include "avatar/hmm/viterbi.h"
#include "tests/hmm/planted_hmm.h"

namespace likeness::hmm {
namespace {

// Frames placed on the state means with little noise (0.05 against means 2+ apart): the best
// path is the planted one.
Eigen::MatrixXd frames_for(const ModelSet& set, const std::vector<int>& states_per_frame, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.05);
  Eigen::MatrixXd frames(static_cast<Eigen::Index>(states_per_frame.size()), set.dim);
  for (size_t t = 0; t < states_per_frame.size(); ++t)
    for (int d = 0; d < set.dim; ++d)
      frames(static_cast<Eigen::Index>(t), d) = set.states[states_per_frame[t]].mean[d] + noise(rng);
  return frames;
}

// Per model, per state: how many frames; returns the per-frame pool states.
std::vector<int> plant(const ModelSet& set, const std::vector<std::string>& models,
                       const std::vector<std::vector<int>>& durations) {
  std::vector<int> out;
  for (size_t m = 0; m < models.size(); ++m)
    for (size_t p = 0; p < durations[m].size(); ++p)
      out.insert(out.end(), durations[m][p], set.hmm(models[m]).states[p]);
  return out;
}

TEST(ForceAlign, RecoversPlantedSegmentationExactly) {
  const ModelSet set = testing::planted_three_models();
  const std::vector<std::string> models = {"SIL", "A", "B", "A", "SIL"};
  const std::vector<std::vector<int>> durations = {{2, 4, 1}, {3, 1}, {1, 5}, {2, 2}, {1, 1, 6}};
  const Eigen::MatrixXd frames = frames_for(set, plant(set, models, durations), 3);
  const std::optional<Alignment> alignment = force_align(set, frames, models);
  ASSERT_TRUE(alignment);
  ASSERT_EQ(alignment->models.size(), models.size());
  int t = 0;
  for (size_t m = 0; m < models.size(); ++m) {
    const ModelSegment& seg = alignment->models[m];
    EXPECT_EQ(seg.model, models[m]);
    EXPECT_EQ(seg.first_frame, t) << "model " << m;
    ASSERT_EQ(seg.states.size(), durations[m].size()) << "model " << m;
    for (size_t p = 0; p < durations[m].size(); ++p) {
      EXPECT_EQ(seg.states[p].position, static_cast<int>(p));
      EXPECT_EQ(seg.states[p].state, set.hmm(models[m]).states[p]);
      EXPECT_EQ(seg.states[p].first_frame, t) << "model " << m << " state " << p;
      t += durations[m][p];
      EXPECT_EQ(seg.states[p].end_frame, t) << "model " << m << " state " << p;
    }
    EXPECT_EQ(seg.end_frame, t);
  }
  EXPECT_EQ(t, frames.rows());
  EXPECT_TRUE(std::isfinite(alignment->log_likelihood));
}

TEST(ForceAlign, TooShortGivesNoAlignmentAndWrongDimensionThrows) {
  const ModelSet set = testing::planted_three_models();
  const std::vector<std::string> models = {"SIL", "A", "SIL"};
  EXPECT_FALSE(force_align(set, Eigen::MatrixXd::Zero(7, 3), models));
  EXPECT_TRUE(force_align(set, Eigen::MatrixXd::Zero(8, 3), models));
  EXPECT_THROW(force_align(set, Eigen::MatrixXd::Zero(8, 2), models), Error);
  const std::vector<std::string> unknown = {"SIL", "Q"};
  EXPECT_THROW(force_align(set, Eigen::MatrixXd::Zero(8, 3), unknown), Error);
}

TEST(ForceAlign, TopologyIsPerModel) {
  // A 3-state model that may skip its middle state aligns 2 frames; the paper's 2-state phones
  // need 2 and SIL 3 (make_monophone_set).
  ModelSet set = testing::planted_three_models();
  Eigen::MatrixXd skip = left_to_right_transitions(3, 0.5);
  skip(1, 2) = 0.3, skip(1, 3) = 0.2;
  add_model(set, "S", skip);
  const std::vector<int> planted = {set.hmm("S").states[0], set.hmm("S").states[2]};
  for (const int s : planted) set.states[s].mean = Eigen::Vector3d(5.0 * s, 0, 0);
  const std::vector<std::string> models = {"S"};
  const std::optional<Alignment> a = force_align(set, frames_for(set, planted, 1), models);
  ASSERT_TRUE(a);
  ASSERT_EQ(a->models[0].states.size(), 2u);
  EXPECT_EQ(a->models[0].states[0].position, 0);
  EXPECT_EQ(a->models[0].states[1].position, 2) << "the middle state is skipped";
  EXPECT_EQ(min_frames(skip), 2);

  const std::vector<std::string> names = {"SIL", "AA1", "B"};
  const ModelSet paper = make_monophone_set(27, names);
  EXPECT_EQ(paper.hmm("SIL").states.size(), 3u);
  EXPECT_EQ(paper.hmm("AA1").states.size(), 2u);
  EXPECT_EQ(min_frames(paper.transitions[paper.hmm("B").transition]), 2);
  EXPECT_EQ(paper.transitions[paper.hmm("B").transition](1, 1), 0.6);
}

// Leading SIL, words A and B each "as is" or "followed by SIL", trailing SIL: the paper's
// dictionary for a two-word utterance.
std::vector<WordAlternatives> two_word_network() {
  return {{"<s>", {{"SIL"}}}, {"a", {{"A"}, {"A", "SIL"}}}, {"b", {{"B"}, {"B", "SIL"}}}, {"</s>", {{"SIL"}}}};
}

TEST(AlignPronunciations, PicksTheSilVariantWhenThePauseIsThere) {
  const ModelSet set = testing::planted_three_models();
  const std::vector<std::string> planted = {"SIL", "A", "SIL", "B", "SIL"};
  const Eigen::MatrixXd frames =
      frames_for(set, plant(set, planted, {{2, 2, 2}, {3, 3}, {2, 3, 2}, {3, 3}, {2, 2, 2}}), 5);
  const std::optional<PronunciationChoice> choice = align_pronunciations(set, frames, two_word_network());
  ASSERT_TRUE(choice);
  EXPECT_EQ(choice->chosen, (std::vector<int>{0, 1, 0, 0}));
  EXPECT_EQ(choice->models, planted);
  ASSERT_EQ(choice->alignment.models.size(), planted.size());
  EXPECT_EQ(choice->alignment.models[2].first_frame, 12);
  EXPECT_EQ(choice->alignment.models[2].end_frame, 19);
}

TEST(AlignPronunciations, PicksThePlainVariantWithoutThePause) {
  const ModelSet set = testing::planted_three_models();
  const std::vector<std::string> planted = {"SIL", "A", "B", "SIL"};
  const Eigen::MatrixXd frames = frames_for(set, plant(set, planted, {{2, 2, 2}, {3, 3}, {3, 3}, {2, 2, 2}}), 6);
  const std::optional<PronunciationChoice> choice = align_pronunciations(set, frames, two_word_network());
  ASSERT_TRUE(choice);
  EXPECT_EQ(choice->chosen, (std::vector<int>{0, 0, 0, 0}));
  EXPECT_EQ(choice->models, planted);
}

TEST(AlignPronunciations, ManyWordsDoNotEnumerateCombinations) {
  // 40 words of two pronunciations each: 2^40 combinations, one Viterbi pass. The pauses are
  // planted after every third word.
  const ModelSet set = testing::planted_three_models();
  std::vector<WordAlternatives> words = {{"<s>", {{"SIL"}}}};
  std::vector<std::string> planted = {"SIL"};
  std::vector<std::vector<int>> durations = {{1, 1, 1}};
  std::vector<int> expected = {0};
  for (int w = 0; w < 40; ++w) {
    const std::string m = w % 2 ? "B" : "A";
    words.push_back({"w" + std::to_string(w), {{m}, {m, "SIL"}}});
    planted.push_back(m);
    durations.push_back({2, 2});
    const bool pause = w % 3 == 2;
    if (pause) planted.push_back("SIL"), durations.push_back({1, 2, 1});
    expected.push_back(pause ? 1 : 0);
  }
  const Eigen::MatrixXd frames = frames_for(set, plant(set, planted, durations), 8);
  const std::optional<PronunciationChoice> choice = align_pronunciations(set, frames, words);
  ASSERT_TRUE(choice);
  EXPECT_EQ(choice->chosen, expected);
  EXPECT_EQ(choice->models, planted);
}

TEST(AlignPronunciations, RejectsEmptyPronunciations) {
  const ModelSet set = testing::planted_three_models();
  const std::vector<WordAlternatives> words = {{"a", {{"A"}, {}}}};
  EXPECT_THROW(align_pronunciations(set, Eigen::MatrixXd::Zero(5, 3), words), Error);
}

}  // namespace
}  // namespace likeness::hmm
