#include "avatar/synth/state_sequence.h"

#include <cmath>
#include <stdexcept>

#include "avatar/common/error.h"
#include "avatar/hmm/durations.h"
#include "avatar/hmm/tree_lookup.h"
#include "avatar/hmm/triphones.h"
#include "avatar/speech/phone_set.h"

namespace likeness::synth {
namespace {

std::string describe(const speech::PhoneTiming& timing, size_t index) {
  return "phone " + std::to_string(index) + " '" + timing.phones[index].phone + "'";
}

}  // namespace

void validate_timing(const speech::PhoneTiming& timing) {
  if (timing.phones.empty()) throw Error("phone timing: no phones");
  for (size_t i = 0; i < timing.phones.size(); ++i) {
    const speech::TimedPhone& p = timing.phones[i];
    const std::string where = "phone timing: " + describe(timing, i);
    if (p.phone != speech::kSilence && !speech::is_cmu_phone(p.phone))
      throw Error(where + " is not a CMU phone (upper case, no stress digit) or SIL");
    if (p.stress < 0 || p.stress > 2) throw Error(where + ": stress " + std::to_string(p.stress) + " is not 0, 1 or 2");
    if (!std::isfinite(p.start) || !std::isfinite(p.end)) throw Error(where + ": times are not finite");
    if (p.start < 0.0) throw Error(where + ": starts before 0 s (" + std::to_string(p.start) + ")");
    if (!(p.end > p.start))
      throw Error(where + ": ends (" + std::to_string(p.end) + " s) not after it starts (" + std::to_string(p.start) +
                  " s)");
    if (i > 0 && std::abs(p.start - timing.phones[i - 1].end) > kContiguityTolerance)
      throw Error(where + ": starts at " + std::to_string(p.start) + " s but the previous phone ends at " +
                  std::to_string(timing.phones[i - 1].end) + " s (phones must be contiguous)");
  }
  if (!std::isfinite(timing.duration) || timing.duration < 0.0)
    throw Error("phone timing: duration " + std::to_string(timing.duration) + " is not a finite number >= 0");
  const double last = timing.phones.back().end;
  if (timing.duration > 0.0 && timing.duration < last - kContiguityTolerance)
    throw Error("phone timing: duration " + std::to_string(timing.duration) + " s ends before the last phone (" +
                std::to_string(last) + " s)");
}

std::vector<std::string> unit_names(const speech::PhoneTiming& timing) {
  std::vector<std::string> out;
  out.reserve(timing.phones.size());
  for (const speech::TimedPhone& p : timing.phones) out.push_back(speech::unit_name(p.phone, p.stress));
  return out;
}

StateSequence state_sequence(const hmm::ModelSet& set, const speech::PhoneTiming& timing) {
  validate_timing(timing);
  StateSequence out;
  out.models = hmm::triphone_transcription(unit_names(timing), hmm::default_context_free(), set.context_width());
  out.duration = std::max(timing.duration, timing.phones.back().end);
  for (size_t i = 0; i < timing.phones.size(); ++i) {
    const speech::TimedPhone& phone = timing.phones[i];
    const hmm::ResolvedModel model = hmm::resolve_model(set, out.models[i]);
    out.sources.push_back(model.source);
    if (model.transition < 0 || model.transition >= static_cast<int>(set.transitions.size()))
      throw Error("model '" + out.models[i] + "' names transition matrix " + std::to_string(model.transition) +
                  " of " + std::to_string(set.transitions.size()));
    const std::vector<double> loops = hmm::self_loops(set.transitions[static_cast<size_t>(model.transition)]);
    if (loops.size() != model.states.size())
      throw Error("model '" + out.models[i] + "' has " + std::to_string(model.states.size()) +
                  " states but a transition matrix for " + std::to_string(loops.size()));
    std::vector<double> durations;
    try {
      durations = hmm::state_durations(loops, phone.end - phone.start);
    } catch (const std::invalid_argument& e) {
      throw Error("model '" + out.models[i] + "': " + e.what());
    }
    double start = phone.start;
    for (size_t k = 0; k < model.states.size(); ++k) {
      TimedState state;
      state.pool_state = model.states[k];
      state.phone = static_cast<int>(i);
      state.position = static_cast<int>(k);
      state.start = start;
      // The last state ends exactly where the phone does (no rounding drift across the phone).
      state.end = k + 1 == model.states.size() ? phone.end : start + durations[k];
      start = state.end;
      out.states.push_back(state);
    }
  }
  return out;
}

}  // namespace likeness::synth
