// Embedded re-estimation from a flat start recovers a planted HMM set; wrong transcriptions do
// not; the likelihood never decreases; threads do not change the result.
#include <gtest/gtest.h>

#include <sstream>

#include "avatar/common/error.h"
#include "avatar/hmm/baum_welch.h"
#include "avatar/hmm/flat_start.h"
#include "tests/hmm/planted_hmm.h"
#include "tests/support/expect_error.h"

namespace likeness::hmm {
namespace {

using testing::planted_three_models;
using testing::sample_corpus;
using testing::untrained_copy;
using testing::utterances_of;

// Largest mean error over every state and dimension, model by model against the truth.
double worst_mean_error(const ModelSet& truth, const ModelSet& trained) {
  double worst = 0.0;
  for (const auto& [name, model] : truth.hmms)
    for (size_t p = 0; p < model.states.size(); ++p)
      worst = std::max(worst, (truth.states[model.states[p]].mean - trained.states[trained.hmm(name).states[p]].mean)
                                  .cwiseAbs()
                                  .maxCoeff());
  return worst;
}

struct Trained {
  ModelSet set;
  std::vector<PassReport> reports;
  std::vector<std::string> log;
};

Trained train_from_flat_start(const ModelSet& truth, const std::vector<Utterance>& data, int passes) {
  Trained out{untrained_copy(truth), {}, {}};
  flat_start(out.set, data);
  out.reports = train(out.set, data, passes, {}, [&](const std::string& line) { out.log.push_back(line); });
  return out;
}

// 120 utterances of 5 to 8 models, about 6,800 frames: each state sees about 700 frames, so
// the standard error of a mean is about 0.55 / sqrt(700) = 0.02 and of a variance about
// sqrt(2 / 700) = 5% relative; the tolerances are 5 and 4 of those (seen: 0.04 and 9%).
constexpr int kUtterances = 120, kPasses = 10;
constexpr double kMeanTolerance = 0.1, kVarianceRelTolerance = 0.2, kTransitionTolerance = 0.06;

TEST(BaumWelch, RecoversPlantedModelsFromFlatStart) {
  const ModelSet truth = planted_three_models();
  const std::vector<Utterance> data = utterances_of(sample_corpus(truth, kUtterances, 7));
  const Trained trained = train_from_flat_start(truth, data, kPasses);
  for (const std::string& line : trained.log) std::cout << line << '\n';

  const double worst = worst_mean_error(truth, trained.set);
  std::cout << "worst mean error " << worst << '\n';
  EXPECT_LT(worst, kMeanTolerance);
  for (const auto& [name, model] : truth.hmms) {
    const Hmm& learned = trained.set.hmm(name);
    for (size_t p = 0; p < model.states.size(); ++p) {
      const Eigen::ArrayXd v0 = truth.states[model.states[p]].variance.array();
      const Eigen::ArrayXd v1 = trained.set.states[learned.states[p]].variance.array();
      EXPECT_LT(((v1 - v0).abs() / v0).maxCoeff(), kVarianceRelTolerance) << name << " state " << p;
      EXPECT_GT(trained.set.states[learned.states[p]].occupancy, 500.0) << "occupancies are kept per state";
    }
    const Eigen::MatrixXd diff = truth.transitions[model.transition] - trained.set.transitions[learned.transition];
    EXPECT_LT(diff.cwiseAbs().maxCoeff(), kTransitionTolerance) << name << " transitions";
  }
  EXPECT_EQ(trained.reports.back().utterances_used, kUtterances);
  EXPECT_TRUE(trained.reports.back().skipped.empty());
}

TEST(BaumWelch, LogLikelihoodNeverDecreasesInTheLog) {
  const ModelSet truth = planted_three_models();
  const std::vector<Utterance> data = utterances_of(sample_corpus(truth, 60, 11));
  const Trained trained = train_from_flat_start(truth, data, 10);
  ASSERT_EQ(trained.log.size(), 10u);
  // Read the objective back from the log lines, as a person checking a training run would.
  std::vector<double> per_frame;
  for (const std::string& line : trained.log) {
    const std::string key = "log-likelihood per frame ";
    const size_t at = line.find(key);
    ASSERT_NE(at, std::string::npos) << line;
    per_frame.push_back(std::stod(line.substr(at + key.size())));
  }
  for (size_t k = 1; k < per_frame.size(); ++k) {
    EXPECT_GE(per_frame[k], per_frame[k - 1] - 1e-5) << "pass " << k + 1;
    EXPECT_GE(trained.reports[k].total_log_likelihood,
              trained.reports[k - 1].total_log_likelihood - 1e-9 * std::abs(trained.reports[k - 1].total_log_likelihood))
        << "pass " << k + 1;
  }
  EXPECT_GT(per_frame.back(), per_frame.front() + 1.0) << "training should gain a lot over the flat start";
}

TEST(BaumWelch, WrongTranscriptionsDoNotRecoverTheTruth) {
  const ModelSet truth = planted_three_models();
  std::vector<Utterance> data = utterances_of(sample_corpus(truth, kUtterances, 7));
  // Negative control: each utterance gets another utterance's transcription.
  std::vector<std::vector<std::string>> transcriptions;
  for (const Utterance& u : data) transcriptions.push_back(u.models);
  for (size_t k = 0; k < data.size(); ++k) data[k].models = transcriptions[(k + 1) % data.size()];
  const Trained trained = train_from_flat_start(truth, data, kPasses);
  const double worst = worst_mean_error(truth, trained.set);
  std::cout << "worst mean error with wrong transcriptions " << worst << '\n';
  EXPECT_GT(worst, 3 * kMeanTolerance);
}

TEST(BaumWelch, ThreadCountDoesNotChangeTheResult) {
  const ModelSet truth = planted_three_models();
  const std::vector<Utterance> data = utterances_of(sample_corpus(truth, 40, 3));
  ModelSet one = untrained_copy(truth), two = untrained_copy(truth);
  flat_start(one, data);
  flat_start(two, data);
  BaumWelchOptions single, dual;
  single.threads = 1;
  dual.threads = 2;
  for (int pass = 0; pass < 3; ++pass) {
    const PassReport a = reestimate(one, data, single), b = reestimate(two, data, dual);
    EXPECT_EQ(a.total_log_likelihood, b.total_log_likelihood);
  }
  for (size_t s = 0; s < one.states.size(); ++s) {
    EXPECT_EQ(one.states[s].mean, two.states[s].mean);
    EXPECT_EQ(one.states[s].variance, two.states[s].variance);
  }
  for (size_t t = 0; t < one.transitions.size(); ++t) EXPECT_EQ(one.transitions[t], two.transitions[t]);
}

TEST(BaumWelch, TooShortUtterancesAreSkippedAndCounted) {
  const ModelSet truth = planted_three_models();
  std::vector<Utterance> data = utterances_of(sample_corpus(truth, 20, 5));
  // SIL A B SIL needs 3 + 2 + 2 + 3 = 10 frames; give it 9.
  data.push_back({"short", data[0].observations.topRows(9), {"SIL", "A", "B", "SIL"}});
  data.push_back({"empty", Eigen::MatrixXd(0, 3), {"SIL"}});
  ModelSet set = untrained_copy(truth);
  flat_start(set, data);
  const PassReport report = reestimate(set, data);
  EXPECT_EQ(report.utterances_used, 20);
  EXPECT_EQ(report.skipped, (std::vector<std::string>{"short", "empty"}));
  EXPECT_NE(describe(report).find("2 skipped"), std::string::npos) << describe(report);
  // Exactly the minimum length is alignable.
  data.push_back({"exact", data[0].observations.topRows(10), {"SIL", "A", "B", "SIL"}});
  EXPECT_EQ(reestimate(set, data).utterances_used, 21);
}

TEST(BaumWelch, BadInputNamesTheUtterance) {
  const ModelSet truth = planted_three_models();
  std::vector<Utterance> data = utterances_of(sample_corpus(truth, 4, 5));
  ModelSet set = untrained_copy(truth);
  flat_start(set, data);
  data[2].models.push_back("ZZ");
  ASSERT_ERROR_CONTAINS(reestimate(set, data), "utt2", "'ZZ'");
  data[2].models.pop_back();
  data[1].observations = Eigen::MatrixXd::Zero(30, 4);
  EXPECT_THROW(reestimate(set, data), Error);
}

}  // namespace
}  // namespace likeness::hmm
