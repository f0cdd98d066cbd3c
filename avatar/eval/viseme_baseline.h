#pragma once
// The rule-based baseline of the kind Rhubarb Lip Sync and TalkingHead use: one target mouth
// shape per phone, placed at the phone's centre, interpolated linearly between centres.
//
// Targets "from the training data": the target of a phone is the mean static alpha of its
// monophone HMM's states (the committed hmm_monophone.txt), weighted by each state's occupancy
// (its soft frame count in the last training pass), pooled over the phone's stress variants
// (AH0 and AH1 both go to AH: the baseline has one shape per phone, as those tools do). That is
// the mean alpha of every training frame aligned to the phone, without running the aligner over
// the training set again. SIL gets the SIL model's mean in the same way.
//
// A phone without a trained model (GRID never says ER HH NG OY SH UH ZH) takes the target of
// the first phone on its phonetic backoff chain that has one (hmm::backoff_chain, the chain
// synthesis uses too, ending at SIL).
#include <map>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "avatar/hmm/model_set.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::eval {

class VisemeTargets {
 public:
  // The first `modes` static dimensions of the states of every monophone HMM in the set (names
  // without a context). Throws likeness::Error when the set has no SIL or a state is shorter
  // than `modes`.
  VisemeTargets(const hmm::ModelSet& monophones, int modes);

  // The target of a CMU phone (any stress digit) or SIL, through the backoff chain; throws
  // likeness::Error for a name that is not a phone.
  const Eigen::VectorXd& target(std::string_view phone) const;
  // The phone whose trained target answers for `phone` ("SH" -> "CH" on GRID).
  std::string source(std::string_view phone) const;

  const std::map<std::string, Eigen::VectorXd, std::less<>>& trained() const { return targets_; }
  int modes() const { return modes_; }

 private:
  std::map<std::string, Eigen::VectorXd, std::less<>> targets_;  // base phone or SIL -> alpha
  int modes_ = 0;
};

// frames x modes: each phone's target at its centre, linear between consecutive centres, held
// before the first and after the last; frame f shows time f / fps.
Eigen::MatrixXd viseme_trajectory(const VisemeTargets& targets, const speech::PhoneTiming& timing, double fps,
                                  int frames);

}  // namespace likeness::eval
