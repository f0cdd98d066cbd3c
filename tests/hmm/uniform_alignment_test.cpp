// Uniform state alignment (avatar/hmm/uniform_alignment.h): which frames each state gets, the exact
// moments and transition counts that follow, and the refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "avatar/common/error.h"
#include "avatar/hmm/durations.h"
#include "avatar/hmm/uniform_alignment.h"

namespace likeness::hmm {
namespace {

// One 3-state model "AA" in 1 dimension, flat (mean 0, variance 1).
ModelSet three_state_set() {
  ModelSet set;
  set.dim = 1;
  set.variance_floor = Eigen::VectorXd::Constant(1, 1e-6);
  add_model(set, "AA", left_to_right_transitions(3));
  for (auto& s : set.states) s.mean = Eigen::VectorXd::Zero(1), s.variance = Eigen::VectorXd::Ones(1);
  return set;
}

Utterance segment(const std::string& id, std::vector<double> values, const std::string& model = "AA") {
  Utterance u{id, Eigen::MatrixXd(static_cast<Eigen::Index>(values.size()), 1), {model}};
  for (size_t t = 0; t < values.size(); ++t) u.observations(static_cast<Eigen::Index>(t), 0) = values[t];
  return u;
}

TEST(UniformAlignment, FramesAreSplitAtEqualFractionsOfTheSegment) {
  ModelSet set = three_state_set();
  // 7 frames: floor(3 (t + 0.5) / 7) puts them in states 0 0 1 1 1 2 2 (t = 2: 7.5 / 7 = 1.07);
  // the values are about 10 times the state they must land in.
  const std::vector<Utterance> data = {segment("a", {0, 2, 9, 10, 11, 20, 22})};
  const Accumulators acc = accumulate_uniform(set, data);
  const Hmm& h = set.hmm("AA");
  EXPECT_DOUBLE_EQ(acc.occupancy[h.states[0]], 2.0);
  EXPECT_DOUBLE_EQ(acc.occupancy[h.states[1]], 3.0);
  EXPECT_DOUBLE_EQ(acc.occupancy[h.states[2]], 2.0);
  EXPECT_DOUBLE_EQ(acc.sum(0, h.states[1]), 30.0);
  EXPECT_DOUBLE_EQ(acc.sum_squares(0, h.states[2]), 400.0 + 484.0);
  const Eigen::MatrixXd& counts = acc.transition_counts[static_cast<size_t>(h.transition)];
  EXPECT_DOUBLE_EQ(counts(0, 1), 1.0);
  EXPECT_DOUBLE_EQ(counts(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(counts(2, 2), 2.0);
  EXPECT_DOUBLE_EQ(counts(3, 4), 1.0);  // the exit
  EXPECT_EQ(acc.frames, 7);
  EXPECT_EQ(acc.utterances, 1);

  // One update gives the planted means exactly; a second pass changes nothing (the alignment does
  // not depend on the model).
  reestimate_uniform(set, data);
  EXPECT_DOUBLE_EQ(set.states[h.states[0]].mean[0], 1.0);
  EXPECT_DOUBLE_EQ(set.states[h.states[1]].mean[0], 10.0);
  EXPECT_DOUBLE_EQ(set.states[h.states[2]].mean[0], 21.0);
  // One self-loop for the three states, from the pooled counts: 7 frames, 3 exits -> 4 / 7, so
  // that equation 2 splits a phone evenly, as it was trained (per-state counts would give
  // 1/2, 2/3, 1/2 here).
  for (int i = 1; i <= 3; ++i) {
    EXPECT_NEAR(set.transitions[h.transition](i, i), 4.0 / 7.0, 1e-12) << i;
    EXPECT_NEAR(set.transitions[h.transition](i, i + 1), 3.0 / 7.0, 1e-12) << i;
  }
  const ModelSet once = set;
  reestimate_uniform(set, data);
  EXPECT_DOUBLE_EQ(set.states[h.states[1]].mean[0], once.states[h.states[1]].mean[0]);
}

TEST(UniformAlignment, ShortSegmentsAreSkippedAndOtherShapesRefused) {
  const ModelSet set = three_state_set();
  const Accumulators acc = accumulate_uniform(set, std::vector<Utterance>{segment("short", {1, 2}), segment("ok", {1, 2, 3})});
  ASSERT_EQ(acc.skipped.size(), 1u);
  EXPECT_EQ(acc.skipped[0], "short");
  EXPECT_EQ(acc.utterances, 1);
  EXPECT_EQ(acc.occupancy.sum(), 3.0);  // one frame per state

  Utterance wide = segment("wide", {1, 2, 3});
  wide.observations = Eigen::MatrixXd::Zero(3, 2);  // 2 dimensions for a 1-dimensional set
  EXPECT_THROW(accumulate_uniform(set, std::vector<Utterance>{wide}), Error);
  ModelSet skipping = three_state_set();
  skipping.transitions[skipping.hmm("AA").transition](1, 3) = 0.1;  // a skip arc
  EXPECT_THROW(accumulate_uniform(skipping, std::vector<Utterance>{segment("ok", {1, 2, 3})}), Error);

  Utterance two_models = segment("two", {1, 2, 3, 4, 5, 6});
  two_models.models = {"AA", "AA"};
  EXPECT_THROW(accumulate_uniform(set, std::vector<Utterance>{two_models}), Error);
  EXPECT_THROW(accumulate_uniform(set, std::vector<Utterance>{segment("unknown", {1, 2, 3}, "ZZ")}), Error);
}

// What synthesis does with the result: equation 2 gives each state the same share of a phone.
TEST(UniformAlignment, SynthesisSplitsAPhoneEvenlyAfterUniformTraining) {
  ModelSet set = three_state_set();
  reestimate_uniform(set, std::vector<Utterance>{segment("a", {0, 9, 10, 20}), segment("b", {0, 2, 9, 10, 11, 20, 22})});
  const Hmm& h = set.hmm("AA");
  const std::vector<double> split = state_durations(self_loops(set.transitions[h.transition]), 0.3);
  ASSERT_EQ(split.size(), 3u);
  for (double d : split) EXPECT_NEAR(d, 0.1, 1e-12);
}

}  // namespace
}  // namespace likeness::hmm
