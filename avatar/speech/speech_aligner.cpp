// Recorded speech to phone timing (speech_aligner.h): the audio's words are aligned with a
// grammar of the transcript, then its phones with a grammar in which each phone is a word.
//
// Why two passes: the word pass lets PocketSphinx choose among the dictionary's pronunciations
// and insert silence and noise anywhere between words; the phone pass then fixes that
// pronunciation and allows silence only between words. Letting the phone pass insert
// silence after any phone (PocketSphinx's default filler loops) produced the known defect of
// the first phone placed at t = 0, before the leading silence (~19% of GRID clips): with no
// silence allowed inside a word, the word's first phone cannot be split off from its other
// phones. On breathy leading silence the first phone still stretched back to t = 0 (the models
// fit the noise better with a closure than with SIL), so the edges are then checked against the
// audio's energy and repaired (speech_edges.h). Then a free phone loop judges the fit
// (wrong transcripts).
#include "avatar/speech/speech_aligner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "avatar/common/error.h"
#include "avatar/speech/boundary_corrections.h"
#include "avatar/speech/espeak_synthesizer.h"
#include "avatar/speech/lexicon.h"
#include "avatar/speech/phone_set.h"
#include "avatar/speech/speech_edges.h"
#include "avatar/speech/sphinx_decoder.h"
#include "avatar/speech/sphinx_stress.h"
#include "avatar/speech/sphinx_timing.h"
#include "avatar/speech/sphinx_transcript.h"

namespace likeness::speech {
namespace {

// Audio whose loudest 25 ms stays below this RMS (about -50 dBFS) holds no speech to align.
constexpr double kSilenceRms = 100.0;
constexpr double kMinimumSeconds = 0.1;
// Each phone is a 3-state left-to-right HMM: at least 3 frames (30 ms) a phone.
constexpr int kFramesPerPhone = 3;

// PocketSphinx's -silprob. Tried and measured on 40 GRID clips: silence and noise loops with
// probability 1 at the utterance's ends changed no boundary (the long first phones below are
// acoustic, not a grammar cost).
constexpr double kSilenceProbability = 0.005;

double loudest_window_rms(const audio::Audio& a) {
  const size_t window = static_cast<size_t>(a.sample_rate) / 40;  // 25 ms
  double best = 0;
  for (size_t at = 0; at + window <= a.samples.size(); at += window / 2) {
    double sum = 0;
    for (size_t k = at; k < at + window; ++k) sum += double(a.samples[k]) * a.samples[k];
    best = std::max(best, std::sqrt(sum / double(window)));
  }
  return best;
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace

struct SpeechAligner::Impl {
  AlignerOptions options;
  SphinxDecoder aligner;                       // dictionary + one word per phone
  Lexicon lexicon;
  std::unique_ptr<EspeakSynthesizer> espeak;   // for words the dictionaries lack, when first needed
  std::map<std::string, SynthesizedSpeech> espeak_cache;
  BoundaryCorrections corrections;

  explicit Impl(AlignerOptions o)
      : options(std::move(o)),
        aligner(SphinxModelPaths{options.acoustic_model, options.dictionary, {}, options.acoustic_mllr}),
        lexicon(Lexicon::load(Lexicon::default_path())) {
    if (!options.boundary_corrections.empty()) corrections = BoundaryCorrections::load(options.boundary_corrections);
    std::error_code ec;
    if (!std::filesystem::exists(options.language_model, ec))
      throw Error("PocketSphinx language model '" + options.language_model.string() +
                  "' not found (Debian package pocketsphinx-en-us)");
    for (const auto& phone : cmu_phones()) aligner.add_word(kPhoneWordPrefix + phone, {phone});
  }

  // eSpeak's phones for one word (SIL removed), cached.
  const SynthesizedSpeech& espeak_word(const std::string& word) {
    auto it = espeak_cache.find(word);
    if (it != espeak_cache.end()) return it->second;
    if (!espeak) espeak = std::make_unique<EspeakSynthesizer>();
    SynthesizedSpeech s = espeak->synthesize(word);
    std::erase_if(s.timing.phones, [](const TimedPhone& p) { return p.phone == kSilence; });
    return espeak_cache.emplace(word, std::move(s)).first->second;
  }

  // Makes sure every word has a pronunciation in the aligner's dictionary.
  void ensure_pronunciations(const std::vector<std::string>& words, std::vector<std::string>& warnings) {
    for (const auto& w : words) {
      if (aligner.pronunciation(w)) continue;
      const SynthesizedSpeech& s = espeak_word(w);
      std::vector<std::string> phones;
      for (const auto& p : s.timing.phones) phones.push_back(p.phone);
      if (phones.empty())
        throw Error("cannot pronounce the word '" + w + "': it is in neither dictionary and eSpeak NG gives it no phones");
      aligner.add_word(w, phones);
      warnings.push_back("word '" + w + "' is not in the PocketSphinx dictionary: pronounced as eSpeak NG says it (" +
                         joined(phones) + ")");
    }
  }

  StressedPhones stressed(const std::string& word, const std::vector<std::string>& phones,
                          std::vector<std::string>& warnings) {
    StressedPhones s = stress_pronunciation(phones, lexicon.lookup(word));
    if (!s.guessed) return s;
    std::vector<int> fallback;
    for (const auto& p : espeak_word(word).timing.phones)
      if (is_vowel(p.phone)) fallback.push_back(p.stress);
    s = stress_pronunciation(phones, lexicon.lookup(word), fallback);
    if (s.guessed) warnings.push_back("stress of '" + word + "' guessed (first vowel stressed)");
    return s;
  }

  // Per word: the forced phones' acoustic score against the free phone loop's over the same
  // frames (the loop's segments counted by their overlap).
  void judge_fit(const SphinxResult& forced, const std::vector<ExpectedPhone>& expected, const audio::Audio& a,
                 SpeechAlignment& out) {
    const auto free = aligner.phone_loop(options.phone_language_model, a.samples);
    std::vector<double> forced_score(out.words.size(), 0.0), free_score(out.words.size(), 0.0);
    std::vector<int> first(out.words.size(), -1), last(out.words.size(), -1);
    size_t next = 0;
    for (const auto& s : forced.segments) {
      if (s.word.rfind(kPhoneWordPrefix, 0) != 0) continue;
      const auto w = static_cast<size_t>(expected[next++].word);
      forced_score[w] += s.acoustic_score;
      if (first[w] < 0) first[w] = s.first_frame;
      last[w] = s.last_frame;
    }
    if (!free) return;
    double gap = 0, frames = 0;
    for (size_t w = 0; w < out.words.size(); ++w) {
      for (const auto& s : free->segments) {
        const int overlap = std::min(s.last_frame, last[w]) - std::max(s.first_frame, first[w]) + 1;
        if (overlap > 0) free_score[w] += s.acoustic_score * double(overlap) / double(s.last_frame - s.first_frame + 1);
      }
      out.words[w].score_gap = (free_score[w] - forced_score[w]) / double(last[w] - first[w] + 1);
      gap += free_score[w] - forced_score[w];
      frames += last[w] - first[w] + 1;
    }
    out.score_gap = frames > 0 ? gap / frames : 0.0;
  }

  SpeechAlignment run(const audio::Audio& input, std::string_view transcript) {
    if (input.sample_rate <= 0) throw Error("speech alignment: audio without a sample rate");
    const audio::Audio a = audio::resample(input, kSphinxSampleRate);
    if (a.duration() < kMinimumSeconds)
      throw Error("speech alignment: audio of " + seconds_text(a.duration()) + " is too short to align");
    if (const double rms = loudest_window_rms(a); rms < kSilenceRms)
      throw Error("speech alignment: the audio is silent (its loudest 25 ms reach " +
                  std::to_string(static_cast<int>(std::lround(20 * std::log10(std::max(rms, 1.0) / 32768.0)))) +
                  " dBFS): nothing to align");

    SpeechAlignment out;
    std::vector<std::string> words = transcript_words(transcript);
    if (words.empty()) {
      // A decoder of its own for every recognition: one kept across recordings heard the same
      // recording differently after others (10 of GRID's 89 dev clips, docs/speech-alignment.md),
      // and a kiosk must animate a recording the same whatever it heard before. The forced
      // alignment's decoder has the same memory, far more rarely (1 dev clip in 89 differed
      // across six runs), and is kept: a new one would cost its model load (about 1 s) per alignment.
      SphinxDecoder recogniser(SphinxModelPaths{options.acoustic_model, options.dictionary, options.language_model,
                                                options.acoustic_mllr});
      const auto heard = recogniser.recognise(a.samples);
      if (heard) words = transcript_words(heard->hypothesis);
      if (words.empty()) throw Error("speech recognition found no words in " + seconds_text(a.duration()) + " of audio");
      out.recognised = true;
    }
    out.transcript = joined(words);
    ensure_pronunciations(words, out.warnings);

    // The decoder needs 3 frames a phone; a transcript longer than that cannot fit at all.
    const int frames = static_cast<int>(a.duration() / kSphinxFrameSeconds);
    size_t min_phones = 0;
    for (const auto& w : words) min_phones += aligner.pronunciation(w)->size();
    if (static_cast<int>(min_phones) * kFramesPerPhone > frames)
      throw Error("speech alignment: " + seconds_text(a.duration()) + " of audio is too short for the transcript (" +
                  std::to_string(words.size()) + " words, " + std::to_string(min_phones) + " phones need at least " +
                  seconds_text(double(min_phones) * kFramesPerPhone * kSphinxFrameSeconds) + ")");

    // Pass 1: words, with PocketSphinx's own silence and noise between any two.
    LinearGrammar word_grammar;
    word_grammar.words = words;
    for (int k = 0; k <= static_cast<int>(words.size()); ++k) word_grammar.fillers.push_back({k, kSphinxSilenceWord, kSilenceProbability});
    const auto word_pass = aligner.align(word_grammar, a.samples);
    if (!word_pass)
      throw Error("speech alignment: the transcript '" + out.transcript + "' does not fit these " +
                  seconds_text(a.duration()) + " of audio: no alignment of its words was found (is it the right transcript?)");

    // The pronunciation each word was aligned with ("read(2)"), then pass 2 with its phones.
    std::vector<ExpectedPhone> expected;
    LinearGrammar phone_grammar;
    phone_grammar.fillers.push_back({0, kSphinxSilenceWord, kSilenceProbability});
    size_t next = 0;
    for (const auto& s : word_pass->segments) {
      if (next >= words.size() || base_word(s.word) != words[next]) continue;  // silence, noise
      const StressedPhones p = stressed(words[next], *aligner.pronunciation(s.word), out.warnings);
      for (size_t k = 0; k < p.phones.size(); ++k) {
        expected.push_back({p.phones[k], p.stress[k], static_cast<int>(next)});
        phone_grammar.words.push_back(kPhoneWordPrefix + p.phones[k]);
      }
      phone_grammar.fillers.push_back({static_cast<int>(phone_grammar.words.size()), kSphinxSilenceWord, kSilenceProbability});
      ++next;
    }
    if (next != words.size())
      throw Error("speech alignment: the word pass aligned " + std::to_string(next) + " of " +
                  std::to_string(words.size()) + " words");
    const auto phone_pass = aligner.align(phone_grammar, a.samples);
    if (!phone_pass)
      throw Error("speech alignment: the transcript '" + out.transcript + "' does not fit these " +
                  seconds_text(a.duration()) + " of audio: no alignment of its phones was found (is it the right transcript?)");

    TimedWords timed = timing_from_phone_segments(phone_pass->segments, expected, static_cast<int>(words.size()),
                                                  input.duration());
    out.timing = std::move(timed.timing);
    for (size_t k = 0; k < words.size(); ++k)
      out.words.push_back({words[k], timed.word_spans[k].first, timed.word_spans[k].second, 0.0});
    judge_fit(*phone_pass, expected, a, out);
    if (out.score_gap > options.max_score_gap) {
      const auto worst = std::max_element(out.words.begin(), out.words.end(),
                                          [](const WordTime& x, const WordTime& y) { return x.score_gap < y.score_gap; });
      throw Error("speech alignment: the transcript '" + out.transcript + "' does not fit the audio (its phones fit " +
                  std::to_string(static_cast<int>(out.score_gap)) + " log units a frame worse than free phone decoding, limit " +
                  std::to_string(static_cast<int>(options.max_score_gap)) + "; worst word '" + worst->word + "')");
    }

    // Check + repair of the utterance's edges against the energy (speech_edges.h).
    const auto repairs = options.repair_edges ? repair_edge_phones(out.timing, speech_extent(a)) : std::vector<std::string>{};
    if (!repairs.empty()) {
      out.warnings.insert(out.warnings.end(), repairs.begin(), repairs.end());
      const auto speech = [](const TimedPhone& p) { return p.phone != kSilence; };
      out.words.front().start = std::find_if(out.timing.phones.begin(), out.timing.phones.end(), speech)->start;
      out.words.back().end = std::find_if(out.timing.phones.rbegin(), out.timing.phones.rend(), speech)->end;
    }
    // Last, on the repaired edges: the corrections were learned from alignments made this way.
    if (!corrections.empty()) {
      std::vector<TimeSpan> spans;
      for (const auto& w : out.words) spans.push_back({w.start, w.end});
      corrections.apply(out.timing, spans);
      for (size_t k = 0; k < spans.size(); ++k) out.words[k].start = spans[k].start, out.words[k].end = spans[k].end;
    }
    return out;
  }
};

SpeechAligner::SpeechAligner(AlignerOptions options) : impl_(new Impl(std::move(options))) {}

SpeechAligner::~SpeechAligner() { delete impl_; }

SpeechAlignment SpeechAligner::align(const audio::Audio& audio, std::string_view transcript) const {
  return impl_->run(audio, transcript);
}

}  // namespace likeness::speech
