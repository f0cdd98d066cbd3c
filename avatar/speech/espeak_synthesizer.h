#pragma once
// Text to audio and time-labelled phones through eSpeak NG 1.51's C library: the paper's TTS
// front end (section 4), producing the phone-timing contract (phone_timing.h).
//
// eSpeak runs in forked child processes, never in this one: eSpeak NG has reported crashes on
// some inputs, a hang on long text, global state and a leak per voice change, and none of that
// can reach the caller. A worker process (ChildWorker, espeak_child_process.h) starts eSpeak once
// with the voice and rate; each call is then made in a grandchild forked from that clean state,
// so a crash (a likeness::Error naming the signal) or a hang (one naming the timeout) ends only
// the grandchild, and every call says the same as a fresh eSpeak would. This process forks once
// per worker instead of once per call: a fork makes every page this process writes afterwards
// fault and copy once, which a fork per call paid again after each call (measured in eval:
// motion synthesis just after a per-call fork took 1.2-3.7 ms, again 0.34-0.43 ms). The constructor starts
// the first worker (20-80 ms: a fork and eSpeak's start); synthesize() borrows an idle one and
// may run on several threads at once: a call that finds none idle starts another, up to
// max_workers, and beyond that waits for one to come back (so a call may take longer than the
// timeout: the calls ahead of it in the queue, each within its own timeout, then its own). A
// worker that ends without answering (killed from outside) is replaced and the call tried once
// more. Copies of a synthesizer share its workers; a moved-from one throws.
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
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "avatar/speech/espeak_timing.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::speech {

struct EspeakOptions {
  std::string voice = "en-us";  // an eSpeak voice name (espeak-ng --voices), e.g. "en", "en-us+f3"
  int words_per_minute = 175;   // eSpeak's rate, 80 to 450
  std::chrono::milliseconds timeout{30000};  // per call, once a worker serves it; the child is killed after it
  // A fresh worker process after this many calls: bounds whatever a worker might accumulate in
  // a kiosk that runs for weeks (a precaution: eSpeak's own state does not change there, the
  // calls run in grandchildren). The restart costs a fork and eSpeak's start, 20-80 ms.
  int calls_per_worker = 500;
  // At most this many worker processes at once (each a process with eSpeak and its voice loaded): a kiosk whose
  // callers burst on many threads keeps this many and queues the rest instead of forking one per
  // thread. 1 serialises every call on one worker, which also means no fork after the first
  // while other threads run (what AddressSanitizer's allocator needs, see the tests).
  int max_workers = 4;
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

  // Checks the options and that eSpeak starts with the voice (the first worker). Throws
  // likeness::Error naming the problem: a rate out of range, an unknown voice, eSpeak missing.
  explicit EspeakSynthesizer(EspeakOptions options = {});

  // Blank text gives empty speech without starting eSpeak. Throws likeness::Error for text over
  // kMaxCharacters, or when eSpeak crashes, hangs or fails.
  SynthesizedSpeech synthesize(std::string_view text) const;

  const EspeakOptions& options() const { return options_; }

  // The most worker processes that were alive at once so far (shared by copies): what a burst
  // of calls cost, and the tests' check of max_workers.
  int peak_workers() const;

 private:
  struct Worker;   // one worker process and its call count (espeak_synthesizer.cpp)
  struct Workers;  // the idle ones and the count of live ones
  class Lease;     // a worker borrowed for one call: back to the idle ones, or ended, never lost
  std::vector<EspeakPiece> speak(const std::vector<std::string>& pieces) const;

  EspeakOptions options_;
  std::shared_ptr<Workers> workers_;
};

}  // namespace likeness::speech
