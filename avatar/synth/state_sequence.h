#pragma once
// From the phone-timing contract to a time-labelled sequence of tied HMM states (paper, section
// 4): each phone becomes its model unit with lexical stress (speech::unit_name: "AA" + 1 ->
// "AA1"), the units become triphones across the whole utterance exactly as in training
// (hmm::triphone_transcription: SIL context-free and the missing neighbours at the ends read as
// SIL), each triphone is resolved to its tied states and transition matrix (hmm::resolve_model,
// which answers for unseen triphones and unseen centre phones through the trees and the
// phonetic backoff), and the phone's duration is shared among its states in proportion to their
// mean durations p/(1-p) (hmm::state_durations, equation 2 as the text states it).
#include <string>
#include <vector>

#include "avatar/hmm/model_set.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::synth {

// Neighbouring phones may be apart (gap or overlap) by at most this much: timings from a
// recogniser or a TTS engine are rounded to milliseconds, and a millisecond is far below any
// output frame period.
inline constexpr double kContiguityTolerance = 1e-3;

struct TimedState {
  int pool_state = -1;  // index into ModelSet::states
  int phone = -1;       // index into PhoneTiming::phones
  int position = 0;     // emitting-state position within the phone's HMM (0-based)
  double start = 0.0;   // seconds
  double end = 0.0;     // seconds; states of a phone are contiguous and end where the phone ends
};

struct StateSequence {
  std::vector<std::string> models;   // per phone: the name looked up ("SIL-B+AA1", "SIL")
  std::vector<std::string> sources;  // per phone: what answered (resolve_model's source)
  std::vector<TimedState> states;    // in time order
  double duration = 0.0;             // seconds covered: max(timing.duration, last phone end)
};

// Checks the contract: at least one phone, each a CMU phone or SIL, stress 0..2, finite times,
// start >= 0, end > start, ordered and contiguous within kContiguityTolerance, duration finite
// and not before the last end (0 means "unknown", taken as the last end). Throws likeness::Error
// naming the phone ("phone 3 'B' ...").
void validate_timing(const speech::PhoneTiming& timing);

// The model units of the phones, in order ("AA1", "B", "SIL").
std::vector<std::string> unit_names(const speech::PhoneTiming& timing);

// Validates the timing, then resolves every phone. Throws likeness::Error when the set cannot
// answer for a phone or a resolved model's transition matrix does not match its state count.
StateSequence state_sequence(const hmm::ModelSet& set, const speech::PhoneTiming& timing);

}  // namespace likeness::synth
