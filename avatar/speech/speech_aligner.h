#pragma once
// Recorded speech to the phone-timing contract (phone_timing.h) through PocketSphinx 5prealpha
// (paper, section 4: recognition, then forced alignment of the best hypothesis). With a
// transcript the words are aligned first, then the phones within them; without one the
// utterance is recognised with the en-us language model and the hypothesis is aligned.
// Lexical stress comes from the project's lexicon (lexicon.h), so stressed and unstressed vowel
// models are used as trained.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "avatar/audio/audio_file.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::speech {

struct AlignerOptions {
  std::filesystem::path acoustic_model = "/usr/share/pocketsphinx/model/en-us/en-us";
  std::filesystem::path dictionary = "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict";
  std::filesystem::path language_model = "/usr/share/pocketsphinx/model/en-us/en-us.lm.bin";
};

struct WordTime {
  std::string word;  // lower case, as in the transcript
  double start = 0.0, end = 0.0;  // seconds
};

struct SpeechAlignment {
  PhoneTiming timing;             // covers the audio: SIL where nobody speaks
  std::vector<WordTime> words;    // in order, silences not listed
  std::string transcript;         // the words aligned (given, or recognised)
  std::vector<std::string> warnings;  // e.g. words spelled out by the fallback pronunciation
};

class SpeechAligner {
 public:
  // Loads the models; throws likeness::Error naming a missing model file (install
  // pocketsphinx-en-us).
  explicit SpeechAligner(AlignerOptions options = {});
  ~SpeechAligner();
  SpeechAligner(const SpeechAligner&) = delete;
  SpeechAligner& operator=(const SpeechAligner&) = delete;

  // `audio` at any rate (resampled to 16 kHz inside). An empty transcript means: recognise
  // first. Throws likeness::Error for silence-only audio, audio too short for its transcript,
  // or a transcript that does not fit the audio.
  SpeechAlignment align(const audio::Audio& audio, std::string_view transcript = {}) const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace likeness::speech
