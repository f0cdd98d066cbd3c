#pragma once
// What the avatar is to say, as audio and timed phones: from text through eSpeak NG, or from a
// recording through PocketSphinx alignment (with its transcript, or recognised first). The one
// front door that `likeness synth` and `likeness say` share.
#include <optional>
#include <string>
#include <vector>

#include "avatar/audio/audio_file.h"
#include "avatar/speech/espeak_synthesizer.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::app {

struct UtteranceRequest {
  std::string text;        // spoken by eSpeak NG when not empty
  std::string text_file;   // or read from this file
  std::string audio;       // or a recording (WAV, FLAC, MP4, ...)
  std::string transcript;  // what the recording says; empty: recognise it
  // The model folder's word-boundary corrections for the aligner (ModelDir::
  // boundary_corrections_if_any); empty: none.
  std::string boundary_corrections;
  std::string voice = "en-us";
  int words_per_minute = 175;
};

struct Utterance {
  audio::Audio audio;          // what is heard: eSpeak's 22050 Hz, or the recording at 16 kHz
  speech::PhoneTiming timing;  // covers the audio
  std::vector<std::string> warnings;
};

// For a text request, the eSpeak NG synthesizer it will use, started now: call it before loading
// anything large. Starting it forks this process, and every page that existed at the fork costs
// a copy-on-write fault the first time it is written afterwards (docs/performance.md), so the
// smaller the process then, the less the motion synthesis and the rendering pay later. Empty for
// a recording. Throws likeness::Error for a voice or rate eSpeak refuses.
std::optional<speech::EspeakSynthesizer> start_text_speech(const UtteranceRequest& request);

// Throws likeness::Error naming the cause: nothing given, text with nothing to say, too long,
// an unreadable or silent recording, a transcript that does not fit it. `text` is
// start_text_speech's synthesizer (one with the request's voice and rate is made when null).
Utterance make_utterance(const UtteranceRequest& request, const speech::EspeakSynthesizer* text = nullptr);

}  // namespace likeness::app
