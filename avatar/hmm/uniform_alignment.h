#pragma once
// Segmental re-estimation with a fixed, uniform state alignment (HTK's HInit without its Viterbi
// iterations): each utterance is one model's segment, and frame t of T belongs to emitting state
// floor(S (t + 0.5) / T) of its S states. The states then stand for fixed fractions of the phone,
// as a lookup of mean trajectories sampled at S points does, instead of wherever Baum-Welch lets
// them drift; synthesis (equation 2) splits a phone's duration evenly again. Why:
// docs/training.md (a triphone lookup at 8 points per phone beats 3 BW-aligned states).
#include <span>

#include "avatar/hmm/baum_welch.h"

namespace likeness::hmm {

// Statistics as accumulate_utterances gives them (log_likelihood: along the fixed path). An
// utterance with more than one model is an error; one shorter than its model's states is skipped.
Accumulators accumulate_uniform(const ModelSet& set, std::span<const Utterance> utterances);

PassReport reestimate_uniform(ModelSet& set, std::span<const Utterance> utterances, const UpdateOptions& update = {});

}  // namespace likeness::hmm
