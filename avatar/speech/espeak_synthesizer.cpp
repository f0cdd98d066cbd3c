#include "avatar/speech/espeak_synthesizer.h"

#include <algorithm>

#include "avatar/common/error.h"
#include "avatar/speech/espeak_child_process.h"
#include "avatar/speech/espeak_engine.h"
#include "avatar/speech/espeak_phones.h"
#include "avatar/speech/espeak_text.h"

namespace likeness::speech {
namespace {

constexpr int kMinRate = 80, kMaxRate = 450;  // espeakRATE_MINIMUM, espeakRATE_MAXIMUM

// "eSpeak NG on "Hello wor…"": errors say which text failed.
std::string describe(const EspeakRequest& request) {
  std::string text;
  for (const std::string& p : request.pieces) text += p;
  constexpr size_t kShown = 40;
  std::string shown;
  size_t chars = 0;
  for (char c : text) {
    const bool starts_code_point = (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    if (starts_code_point && ++chars > kShown) break;
    shown += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  }
  if (chars > kShown) shown += "\xE2\x80\xA6";
  std::string out = "eSpeak NG (voice " + request.voice + ")";
  if (!request.pieces.empty()) out += " on \"" + shown + "\"";
  return out;
}

std::vector<EspeakPiece> run_isolated(const EspeakRequest& request, std::chrono::milliseconds timeout) {
  const std::string answer = run_in_child(
      [&](int fd) {
        std::string bytes;
        try {
          bytes = encode_espeak_answer(run_espeak(request));
        } catch (const std::exception& e) {
          bytes = encode_espeak_error(e.what());
        }
        if (!write_all(fd, bytes)) throw Error("cannot write the answer");
      },
      ChildLimits{timeout}, describe(request));
  return decode_espeak_answer(answer);
}

std::string plural(size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

EspeakSynthesizer::EspeakSynthesizer(EspeakOptions options) : options_(std::move(options)) {
  if (options_.words_per_minute < kMinRate || options_.words_per_minute > kMaxRate)
    throw Error("eSpeak NG rate " + std::to_string(options_.words_per_minute) + " words per minute is outside " +
                std::to_string(kMinRate) + " to " + std::to_string(kMaxRate));
  const bool bad_voice = options_.voice.empty() || options_.voice.size() > 64 ||
                         std::any_of(options_.voice.begin(), options_.voice.end(), [](char c) {
                           return static_cast<unsigned char>(c) <= ' ' || c == 0x7F;
                         });
  if (bad_voice) throw Error("eSpeak NG voice name '" + options_.voice + "' is not a voice name");
  if (options_.timeout.count() <= 0) throw Error("eSpeak NG timeout must be positive");
  run_isolated({options_.voice, options_.words_per_minute, {}}, options_.timeout);
}

SynthesizedSpeech EspeakSynthesizer::synthesize(std::string_view text) const {
  const CleanText clean = clean_text(text);
  if (clean.characters > kMaxCharacters)
    throw Error("text to speak has " + std::to_string(clean.characters) + " characters; EspeakSynthesizer takes at most " +
                std::to_string(kMaxCharacters) + " per call (split it)");
  SynthesizedSpeech speech;
  if (clean.invalid_sequences > 0)
    speech.warnings.push_back(plural(clean.invalid_sequences, "invalid UTF-8 sequence", "invalid UTF-8 sequences") +
                              " replaced by spaces");
  if (clean.control_characters > 0)
    speech.warnings.push_back(plural(clean.control_characters, "control character", "control characters") +
                              " replaced by spaces");
  if (is_blank(clean.text)) return speech;

  const EspeakRequest request{options_.voice, options_.words_per_minute, split_sentences(clean.text, kPieceCharacters)};
  TimedAudio timed = build_timed_audio(run_isolated(request, options_.timeout), options_.timing);
  speech.audio = std::move(timed.audio);
  speech.timing = std::move(timed.timing);
  if (!timed.unknown_phonemes.empty()) {
    std::string names;
    size_t total = 0;
    for (const auto& [name, count] : timed.unknown_phonemes) {
      names += (names.empty() ? "'" : ", '") + name + "' (" + std::to_string(count) + ")";
      total += count;
    }
    speech.warnings.push_back(plural(total, "eSpeak phoneme", "eSpeak phonemes") + " not in the CMU table, shown as " +
                              std::string(kUnknownEspeakPhoneFallback) + " or SIL: " + names);
  }
  if (timed.unstressed_fallbacks > 0)
    speech.warnings.push_back(plural(timed.unstressed_fallbacks, "vowel", "vowels") +
                              " without a stress mark from espeak_TextToPhonemes, marked unstressed");
  return speech;
}

}  // namespace likeness::speech
