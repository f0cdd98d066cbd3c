#pragma once
// The only code that calls libespeak-ng, and what it hands back: per piece of text, the audio,
// the PHONEME events and the espeak_TextToPhonemes string. EspeakSynthesizer runs this in a
// forked child (espeak_child_process.h), so requests and answers also have a byte encoding.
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

// Initialises eSpeak NG in this process (synchronous output, phoneme events) and selects the voice
// and rate. Throws likeness::Error when eSpeak cannot start or the voice does not exist. Call it
// once per process: eSpeak keeps global state (and its TextToPhonemes crashes when no voice is
// set, so the voice is checked first).
void start_espeak(const std::string& voice, int words_per_minute);

// Synthesises every piece (valid UTF-8 each) with the eSpeak that start_espeak set up. Throws
// likeness::Error when a call fails.
std::vector<EspeakPiece> speak_pieces(const std::vector<std::string>& pieces);

// The request to the child: the pieces of text. Throws likeness::Error on a malformed request.
std::string encode_espeak_request(const std::vector<std::string>& pieces);
std::vector<std::string> decode_espeak_request(std::string_view bytes);

// The child's answer: either pieces or an error message.
std::string encode_espeak_answer(const std::vector<EspeakPiece>& pieces);
std::string encode_espeak_error(std::string_view message);
// Throws likeness::Error with the child's message, or naming a malformed answer.
std::vector<EspeakPiece> decode_espeak_answer(std::string_view bytes);

}  // namespace likeness::speech
