#pragma once
// The only code that calls libespeak-ng, and what it hands back: per piece of text, the audio,
// the PHONEME events and the espeak_TextToPhonemes string. EspeakSynthesizer runs this in a
// forked child (espeak_child_process.h), so the answer also has a byte encoding for the pipe.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace likeness::speech {

inline constexpr int kEspeakSampleRate = 22050;  // eSpeak NG's own rate, mono int16

struct EspeakEvent {
  std::string name;    // eSpeak phoneme mnemonic, e.g. "aI", "_:"
  int64_t sample = 0;  // sample index within its piece's audio (eSpeak restarts at 0 per call)
};

struct EspeakPiece {
  std::vector<int16_t> audio;
  std::vector<EspeakEvent> events;  // in the order eSpeak reported them
  std::string phonemes;  // espeak_TextToPhonemes over the piece, clauses joined by "  ", names
                         // separated by spaces, stress marks ' and , before their vowel
};

struct EspeakRequest {
  std::string voice;
  int words_per_minute = 175;
  std::vector<std::string> pieces;  // valid UTF-8 each; may be empty (just checks the voice)
};

// Initialises eSpeak NG in this process (synchronous output, phoneme events), selects the voice
// and rate and synthesises every piece. Throws likeness::Error when eSpeak cannot start, the
// voice does not exist or a call fails. Call it once per process: eSpeak keeps global state
// (and its TextToPhonemes crashes when no voice is set, so the voice is checked first).
std::vector<EspeakPiece> run_espeak(const EspeakRequest& request);

// The child's answer on the pipe: either pieces or an error message.
std::string encode_espeak_answer(const std::vector<EspeakPiece>& pieces);
std::string encode_espeak_error(std::string_view message);
// Throws likeness::Error with the child's message, or naming a malformed answer.
std::vector<EspeakPiece> decode_espeak_answer(std::string_view bytes);

}  // namespace likeness::speech
