#pragma once
// Flat start (paper, section 3.2): every emitting state starts as the global mean and variance
// of the training data, so the first Baum-Welch pass spreads frames evenly along each utterance
// HMM and the models differentiate from there.
#include <span>

#include "avatar/hmm/model_set.h"

namespace likeness::hmm {

struct GlobalStatistics {
  Eigen::VectorXd mean, variance;  // D each; variance is the biased (1/N) estimate
  long long frames = 0;
};

// Over every frame of every utterance. Throws likeness::Error when there are no frames or an
// utterance's dimension differs from the first one's.
GlobalStatistics global_statistics(std::span<const Utterance> utterances);

// The floor is `floor_fraction` of the global variance, per dimension (0.01, as HTK's
// HCompV -f 0.01 does); it applies from now on to every update.
inline constexpr double kDefaultVarianceFloorFraction = 0.01;

// Sets every state of `set` to the global statistics and the set's variance floor; transitions
// are left as built (left_to_right_transitions' 0.6 self-loop). Throws likeness::Error when the
// data's dimension differs from set.dim.
void flat_start(ModelSet& set, std::span<const Utterance> utterances,
                double floor_fraction = kDefaultVarianceFloorFraction);

}  // namespace likeness::hmm
