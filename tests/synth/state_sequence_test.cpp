// Phone timing -> tied states with durations (paper, section 4 and equation 2).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "avatar/common/error.h"
#include "avatar/synth/state_sequence.h"
#include "tests/synth/planted_synth.h"
#include "tests/support/expect_error.h"

namespace likeness::synth {
namespace {

TEST(StateSequence, UnitsAndTriphonesAcrossTheUtterance) {
  const speech::PhoneTiming timing = testing::planted_timing();
  EXPECT_EQ(unit_names(timing), (std::vector<std::string>{"SIL", "B", "AA1", "SIL"}));
  const StateSequence seq = state_sequence(testing::planted_set(), timing);
  // Cross-word triphones, SIL in context as well (as in training).
  EXPECT_EQ(seq.models, (std::vector<std::string>{"SIL-SIL+B", "SIL-B+AA1", "B-AA1+SIL", "AA1-SIL+SIL"}));
  // A monophone set answers for the triphones with the centre's model.
  EXPECT_EQ(seq.sources, (std::vector<std::string>{"SIL", "B", "AA1", "SIL"}));
  EXPECT_DOUBLE_EQ(seq.duration, 7.2);
}

TEST(StateSequence, StateDurationsSumToThePhoneAndFollowTheSelfLoops) {
  const hmm::ModelSet set = testing::planted_set();
  const speech::PhoneTiming timing = testing::planted_timing();
  const StateSequence seq = state_sequence(set, timing);
  ASSERT_EQ(seq.states.size(), 3u + 2u + 2u + 3u);
  std::vector<double> total(timing.phones.size(), 0.0);
  std::vector<int> count(timing.phones.size(), 0);
  for (size_t k = 0; k < seq.states.size(); ++k) {
    const TimedState& s = seq.states[k];
    EXPECT_GT(s.end, s.start);
    EXPECT_EQ(s.position, count[static_cast<size_t>(s.phone)]);
    if (k > 0) {
      EXPECT_EQ(s.start, seq.states[k - 1].end) << "states are contiguous";
    }
    total[static_cast<size_t>(s.phone)] += s.end - s.start;
    ++count[static_cast<size_t>(s.phone)];
  }
  EXPECT_EQ(count, (std::vector<int>{3, 2, 2, 3}));
  for (size_t p = 0; p < timing.phones.size(); ++p)
    EXPECT_NEAR(total[p], timing.phones[p].end - timing.phones[p].start, 1e-12) << p;
  // B: equal self-loops, equal halves. AA1: p/(1-p) = 7/3 and 17/3, so 2.4 s * 7/24 and 17/24.
  EXPECT_NEAR(seq.states[3].end - seq.states[3].start, 1.2, 1e-12);
  EXPECT_NEAR(seq.states[5].end - seq.states[5].start, 2.4 * 7.0 / 24.0, 1e-12);
  EXPECT_NEAR(seq.states[6].end - seq.states[6].start, 2.4 * 17.0 / 24.0, 1e-12);
  EXPECT_EQ(seq.states[3].pool_state, set.hmm("B").states[0]);
  EXPECT_EQ(seq.states[6].pool_state, set.hmm("AA1").states[1]);
}

TEST(StateSequence, StressPicksTheVariant) {
  EXPECT_EQ(unit_names({{{"AA", 0, 0.0, 0.1}, {"AA", 2, 0.1, 0.2}, {"AW", 1, 0.2, 0.3}}, 0.3}),
            (std::vector<std::string>{"AA0", "AA1", "AW"}));
}

TEST(StateSequence, TimingContractViolationsAreClearErrors) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_ERROR_CONTAINS(validate_timing({{}, 1.0}), "no phones");
  EXPECT_ERROR_CONTAINS(validate_timing({{{"XX", 0, 0.0, 0.1}}, 0.1}), "phone 0 'XX' is not a CMU phone");
  EXPECT_ERROR_CONTAINS(validate_timing({{{"aa", 0, 0.0, 0.1}}, 0.1}), "not a CMU phone");
  EXPECT_ERROR_CONTAINS(validate_timing({{{"AA1", 0, 0.0, 0.1}}, 0.1}), "not a CMU phone");
  EXPECT_ERROR_CONTAINS(validate_timing({{{"AA", 3, 0.0, 0.1}}, 0.1}), "stress 3");
  EXPECT_ERROR_CONTAINS(validate_timing({{{"B", 0, 0.2, 0.2}}, 0.2}), "not after it starts");
  EXPECT_ERROR_CONTAINS(validate_timing({{{"B", 0, -0.1, 0.2}}, 0.2}), "before 0 s");
  EXPECT_ERROR_CONTAINS(validate_timing({{{"B", 0, 0.0, nan}}, 0.2}), "not finite");
  EXPECT_ERROR_CONTAINS(validate_timing({{{"B", 0, 0.0, 0.1}, {"AA", 1, 0.15, 0.3}}, 0.3}),
                        "phone 1 'AA': starts at 0.150000 s");
  EXPECT_ERROR_CONTAINS(validate_timing({{{"B", 0, 0.0, 0.1}}, 0.05}), "ends before the last phone");
  // Rounded timings (a millisecond apart) and an unknown duration (0) are accepted.
  EXPECT_NO_THROW(validate_timing({{{"B", 0, 0.0, 0.1}, {"AA", 1, 0.1005, 0.3}}, 0.0}));
  EXPECT_THROW(state_sequence(testing::planted_set(), {{}, 0.0}), Error);
}

TEST(StateSequence, ASetThatCannotAnswerIsAnError) {
  hmm::ModelSet empty;
  empty.dim = 6;
  EXPECT_THROW(state_sequence(empty, testing::planted_timing()), Error);
}

}  // namespace
}  // namespace likeness::synth
