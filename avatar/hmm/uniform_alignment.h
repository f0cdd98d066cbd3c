#pragma once
// Segmental re-estimation with a fixed, uniform state alignment (HTK's HInit without its Viterbi
// iterations): each utterance is one model's segment, and frame t of T belongs to emitting state
// floor(S (t + 0.5) / T) of its S states. The states then stand for fixed fractions of the phone,
// as a lookup of mean trajectories sampled at S points does, instead of wherever Baum-Welch lets
// them drift. After the update every emitting state of a transition matrix gets the same
// self-loop (pooled over its states), so that synthesis (equation 2, durations proportional to
// p / (1 - p)) splits a phone evenly again, as it was trained; per-state counts would not (a
// 4-frame segment splits 1 / 2 / 1). Why: docs/training.md (a triphone lookup at 8 points per
// phone beats 3 BW-aligned states).
//
// Models must be strictly left-to-right (entry -> 1, i -> i and i -> i + 1, last -> exit, all
// allowed); anything else is refused, as is an utterance of another dimension than the set's.
#include <span>

#include "avatar/hmm/baum_welch.h"

namespace likeness::hmm {

// Statistics as accumulate_utterances gives them (log_likelihood: along the fixed path, not over
// all paths). An utterance with more or fewer than one model, an unknown model, another dimension
// or a model that is not strictly left-to-right is a likeness::Error; one shorter than its model's
// states is skipped.
Accumulators accumulate_uniform(const ModelSet& set, std::span<const Utterance> utterances);

// accumulate_uniform, update_model, then the pooled self-loops.
PassReport reestimate_uniform(ModelSet& set, std::span<const Utterance> utterances, const UpdateOptions& update = {});

}  // namespace likeness::hmm
