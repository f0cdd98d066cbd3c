// The viseme baseline on a planted monophone set: targets are the occupancy-weighted state
// means, placed at phone centres and interpolated linearly; unseen phones back off.
#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "avatar/eval/viseme_baseline.h"
#include "avatar/hmm/model_file.h"

namespace likeness::eval {
namespace {

// N = 2 (D = 6). B: states (1, 0) and (3, 0), occupancies 1 and 3 -> target (2.5, 0).
// AA1: one state (0, 2) -> target (0, 2); AA0: (0, -2) with occupancy 1 and AA1 occupancy 3
// -> pooled AA target (0, 1). SIL: (0, 0).
hmm::ModelSet planted() {
  hmm::ModelSet set;
  set.dim = 6;
  set.variance_floor = Eigen::VectorXd::Constant(6, 1e-6);
  hmm::add_model(set, "B", hmm::left_to_right_transitions(2));
  hmm::add_model(set, "AA1", hmm::left_to_right_transitions(1));
  hmm::add_model(set, "AA0", hmm::left_to_right_transitions(1));
  hmm::add_model(set, "SIL", hmm::left_to_right_transitions(3));
  const auto plant = [&](const std::string& name, int position, double a, double b, double occupancy) {
    hmm::State& s = set.states[size_t(set.hmm(name).states[size_t(position)])];
    s.mean = Eigen::VectorXd::Zero(6);
    s.mean[0] = a, s.mean[1] = b;
    s.variance = Eigen::VectorXd::Ones(6);
    s.occupancy = occupancy;
  };
  plant("B", 0, 1.0, 0.0, 1.0);
  plant("B", 1, 3.0, 0.0, 3.0);
  plant("AA1", 0, 0.0, 2.0, 3.0);
  plant("AA0", 0, 0.0, -2.0, 1.0);
  for (int p = 0; p < 3; ++p) plant("SIL", p, 0.0, 0.0, 5.0);
  return set;
}

TEST(VisemeBaseline, TargetsAreOccupancyWeightedStateMeansPooledOverStress) {
  const VisemeTargets t(planted(), 2);
  EXPECT_NEAR(t.target("B")[0], 2.5, 1e-12);
  EXPECT_NEAR(t.target("B")[1], 0.0, 1e-12);
  EXPECT_NEAR(t.target("AA")[1], 1.0, 1e-12);
  EXPECT_NEAR(t.target("AA1")[1], 1.0, 1e-12);  // one shape per phone, whatever the stress
  EXPECT_NEAR(t.target("SIL").norm(), 0.0, 1e-12);
  EXPECT_EQ(t.trained().size(), 3u);
}

TEST(VisemeBaseline, UnseenPhonesBackOffToATrainedOne) {
  const VisemeTargets t(planted(), 2);
  EXPECT_EQ(t.source("B"), "B");
  EXPECT_EQ(t.source("P"), "B");  // not trained here: the phonetic backoff's P -> B
  EXPECT_EQ(t.source("M"), "SIL");  // M -> SIL
  EXPECT_TRUE(t.trained().contains(t.source("ZH")));
  EXPECT_THROW(t.target("XX"), Error);
}

TEST(VisemeBaseline, TrajectoryHitsTargetsAtCentresAndIsLinearBetween) {
  const VisemeTargets t(planted(), 2);
  speech::PhoneTiming timing;
  // Centres: SIL 0.2, B 0.6, AA 1.0, SIL 1.4 s = frames 5, 15, 25, 35 at 25 fps.
  timing.phones = {{"SIL", 0, 0.0, 0.4}, {"B", 0, 0.4, 0.8}, {"AA", 1, 0.8, 1.2}, {"SIL", 0, 1.2, 1.6}};
  timing.duration = 1.6;
  const Eigen::MatrixXd a = viseme_trajectory(t, timing, 25.0, 40);
  ASSERT_EQ(a.rows(), 40);
  EXPECT_NEAR(a(0, 0), 0.0, 1e-12);              // held before the first centre
  EXPECT_NEAR(a(15, 0), 2.5, 1e-12);             // B's centre
  EXPECT_NEAR(a(25, 1), 1.0, 1e-12);             // AA's centre
  EXPECT_NEAR(a(10, 0), 1.25, 1e-12);            // half way from SIL to B
  EXPECT_NEAR(a(20, 0), 1.25, 1e-12);            // half way from B to AA
  EXPECT_NEAR(a(20, 1), 0.5, 1e-12);
  EXPECT_NEAR(a(39, 0), 0.0, 1e-12);             // held after the last
  // Negative control: shifting the timing by 40 ms moves B's peak by one frame.
  for (auto& p : timing.phones) p.start += 0.04, p.end += 0.04;
  const Eigen::MatrixXd b = viseme_trajectory(t, timing, 25.0, 40);
  EXPECT_NEAR(b(16, 0), 2.5, 1e-12);
  EXPECT_LT(b(15, 0), 2.5 - 0.1);
}

TEST(VisemeBaseline, CommittedMonophonesGiveATargetForEveryPhone) {
  const hmm::ModelSet set =
      hmm::load_model_set(std::string(LIKENESS_SOURCE_DIR) + "/avatar/models/grid-s1/hmm_monophone.txt", 27);
  const VisemeTargets t(set, 9);
  // Bilabials close the lips: their targets open the mouth less than an open vowel's (mode 1
  // is the jaw, the largest variance; compare the full targets through their distance to AA's).
  for (const char* phone : {"AA", "B", "P", "M", "SH", "ER", "HH", "NG", "SIL"}) EXPECT_EQ(t.target(phone).size(), 9);
  EXPECT_NE(t.source("SH"), "SIL");  // a consonant backs off to a consonant, not to silence
  EXPECT_GT((t.target("AA") - t.target("B")).norm(), 0.05);
}

TEST(VisemeBaseline, RejectsASetWithoutSilOrTooFewDimensions) {
  hmm::ModelSet set = planted();
  EXPECT_THROW(VisemeTargets(set, 7), Error);
  set.hmms.erase("SIL");
  EXPECT_THROW(VisemeTargets(set, 2), Error);
}

}  // namespace
}  // namespace likeness::eval
