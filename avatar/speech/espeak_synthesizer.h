#pragma once
// Text to audio and time-labelled phones through eSpeak NG 1.51's C library: the paper's TTS
// front end (section 4), producing the phone-timing contract (phone_timing.h).
//
// Every synthesize() call runs eSpeak in a fresh forked child process (espeak_child_process.h):
// eSpeak NG has reported crashes on some inputs, a hang on long text, global state and a leak
// per voice change, and none of that can reach the caller. A crash is a likeness::Error that
// names the signal, a hang one that names the timeout. The cost is a process start and an eSpeak
// initialisation per call (20-80 ms measured). synthesize() may run on several threads at once:
// each call has its own child and eSpeak state.
//
// Text: UTF-8; invalid bytes and control characters become spaces (counted in warnings). At
// most kMaxCharacters code points per call, more is a likeness::Error (split the text; a kiosk
// answer is a few sentences). Inside, the text goes to eSpeak in pieces of at most
// kPieceCharacters cut at sentence ends (espeak_text.h), far below the ~4,000 characters where
// eSpeak was reported to hang. eSpeak speaks numbers, abbreviations and symbols its own way.
//
// Phones: eSpeak's PHONEME events at their exact sample positions, mapped to CMU phones
// (espeak_phones.h), stressed from espeak_TextToPhonemes (espeak_stress.h), stops starting at
// their closure and SIL at both ends (espeak_timing.h).
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "avatar/speech/espeak_timing.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::speech {

struct EspeakOptions {
  std::string voice = "en-us";  // an eSpeak voice name (espeak-ng --voices), e.g. "en", "en-us+f3"
  int words_per_minute = 175;   // eSpeak's rate, 80 to 450
  std::chrono::milliseconds timeout{30000};  // per call; the child is killed after it
  EspeakTimingOptions timing;
};

struct SynthesizedSpeech {
  std::vector<int16_t> audio;  // mono, sample_rate
  int sample_rate = kEspeakSampleRate;
  PhoneTiming timing;  // covers the audio exactly; empty for text with nothing to say
  std::vector<std::string> warnings;  // replaced bytes, unknown phonemes, vowels left unstressed
};

class EspeakSynthesizer {
 public:
  static constexpr size_t kMaxCharacters = 2000;
  static constexpr size_t kPieceCharacters = 500;

  // Checks the options and that eSpeak starts with the voice (one child process). Throws
  // likeness::Error naming the problem: a rate out of range, an unknown voice, eSpeak missing.
  explicit EspeakSynthesizer(EspeakOptions options = {});

  // Blank text gives empty speech without starting eSpeak. Throws likeness::Error for text over
  // kMaxCharacters, or when eSpeak crashes, hangs or fails.
  SynthesizedSpeech synthesize(std::string_view text) const;

  const EspeakOptions& options() const { return options_; }

 private:
  EspeakOptions options_;
};

}  // namespace likeness::speech
