#include "avatar/eval/corpus_timing.h"

#include <cctype>

#include "avatar/common/error.h"
#include "avatar/eval/timing_source.h"
#include "avatar/speech/phone_set.h"

namespace likeness::eval {
namespace {

void add_silence(speech::PhoneTiming& timing, double start, double end) {
  if (end <= start + 1e-9) return;
  if (!timing.phones.empty() && timing.phones.back().phone == speech::kSilence) {
    timing.phones.back().end = end;  // one SIL for a pause, not a run of them
    return;
  }
  timing.phones.push_back({std::string(speech::kSilence), 0, start, end});
}

}  // namespace

speech::PhoneTiming timing_from_align(const std::vector<capture::AlignedWord>& words, const speech::Lexicon& lexicon,
                                      double duration) {
  speech::PhoneTiming timing;
  double now = 0.0;
  for (const auto& w : words) {
    const double start = std::max(now, w.start_seconds()), end = w.end_seconds();
    if (end <= start) continue;
    if (w.is_silence()) {
      add_silence(timing, now, end);
      now = end;
      continue;
    }
    add_silence(timing, now, start);
    const auto& pronunciations = lexicon.lookup(w.word);
    if (pronunciations.empty()) throw Error("word '" + w.word + "' is not in the lexicon");
    const auto& units = pronunciations.front().units;
    const double step = (end - start) / double(units.size());
    for (size_t i = 0; i < units.size(); ++i) {
      const std::string& unit = units[i];
      const bool digit = !unit.empty() && std::isdigit(static_cast<unsigned char>(unit.back()));
      timing.phones.push_back({speech::base_phone(unit), digit ? unit.back() - '0' : 0, start + double(i) * step,
                               i + 1 == units.size() ? end : start + double(i + 1) * step});
    }
    now = end;
  }
  add_silence(timing, now, std::max(duration, now));
  timing.duration = std::max(duration, now);
  return timing;
}

namespace {

class CorpusTiming final : public TimingSource {
 public:
  explicit CorpusTiming(std::shared_ptr<const speech::Lexicon> lexicon) : lexicon_(std::move(lexicon)) {}
  ClipSpeech timing(const EvalClip& clip, double track_seconds) override {
    ClipSpeech out;
    try {
      out.timing = timing_from_align(clip.words, *lexicon_, track_seconds);
    } catch (const Error& e) {
      throw Error("clip '" + clip.id + "': " + e.what());
    }
    return out;
  }

 private:
  std::shared_ptr<const speech::Lexicon> lexicon_;
};

}  // namespace

TimingSourceFactory corpus_timing_factory() {
  // Loaded by the first source made (the run makes them one after another on one thread), so
  // a run that fails before any clip does not pay for the whole lexicon.
  auto lexicon = std::make_shared<std::shared_ptr<const speech::Lexicon>>();
  return [lexicon] {
    if (!*lexicon)
      *lexicon = std::make_shared<const speech::Lexicon>(speech::Lexicon::load(speech::Lexicon::default_path()));
    return std::make_unique<CorpusTiming>(*lexicon);
  };
}

}  // namespace likeness::eval
