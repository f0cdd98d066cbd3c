// Equation 2: a phone's duration split over its states in proportion to p/(1-p).
#include <gtest/gtest.h>

#include <stdexcept>

#include "avatar/hmm/durations.h"
#include "avatar/hmm/model_set.h"

namespace likeness::hmm {
namespace {

TEST(Durations, TwoStatesSumToThePhoneAndFollowMeanDurations) {
  for (const auto& [p11, p22] : {std::pair{0.6, 0.6}, {0.5, 0.8}, {0.9, 0.3}, {0.01, 0.99}}) {
    const double tn = 0.24;
    const auto [t1, t2] = two_state_durations(p11, p22, tn);
    EXPECT_NEAR(t1 + t2, tn, 1e-15) << p11 << " " << p22;
    EXPECT_NEAR(t1 / t2, (p11 / (1 - p11)) / (p22 / (1 - p22)), 1e-12) << p11 << " " << p22;
    // The numerators of the paper's equation 2 (its denominator has a typo, see durations.h).
    EXPECT_NEAR(t1, (p11 - p11 * p22) / (p11 + p22 - 2 * p11 * p22) * tn, 1e-15);
  }
}

TEST(Durations, GeneralStatesAndEdgeCases) {
  const std::vector<double> loops = {0.5, 0.75, 0.8};
  const std::vector<double> d = state_durations(loops, 1.0);
  EXPECT_NEAR(d[0] + d[1] + d[2], 1.0, 1e-15);
  EXPECT_NEAR(d[1] / d[0], 3.0, 1e-12);
  EXPECT_NEAR(d[2] / d[0], 4.0, 1e-12);
  const std::vector<double> zeros = {0.0, 0.0};
  EXPECT_EQ(state_durations(zeros, 0.5), (std::vector<double>{0.25, 0.25}));
  EXPECT_THROW(two_state_durations(1.0, 0.5, 1.0), std::invalid_argument);
  EXPECT_THROW(two_state_durations(0.5, -0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(two_state_durations(0.5, 0.5, -1.0), std::invalid_argument);
  EXPECT_EQ(self_loops(left_to_right_transitions(3, 0.7)), (std::vector<double>{0.7, 0.7, 0.7}));
}

}  // namespace
}  // namespace likeness::hmm
