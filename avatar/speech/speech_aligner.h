#pragma once
// Recorded speech to the phone-timing contract (phone_timing.h) through PocketSphinx 5prealpha
// (paper, section 4: recognition, then forced alignment of the best hypothesis). With a
// transcript the words are aligned first, then the phones within them; without one the
// utterance is recognised with the en-us language model and the hypothesis is aligned.
// Lexical stress comes from the project's lexicon (lexicon.h), so stressed and unstressed vowel
// models are used as trained. How it works, the edge repair and measured accuracy:
// docs/speech-alignment.md.
//
// Not thread-safe: a SpeechAligner owns one PocketSphinx decoder (a single search state), so
// align() must not run on two threads at once on one aligner; use one aligner per thread.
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
  // Free phone decoding, the reference an alignment's acoustic score is judged against.
  std::filesystem::path phone_language_model = "/usr/share/pocketsphinx/model/en-us/en-us-phone.lm.bin";
  // Speaker adaptation of the acoustic model: an MLLR transform (SphinxModelPaths::mllr), empty
  // for none. Made at train time; docs/evaluation.md has what it changes.
  std::filesystem::path acoustic_mllr;
  // An alignment whose speech frames fit their phones worse than free phone decoding by more
  // than this (SpeechAlignment::score_gap) is refused as a transcript that does not match the
  // audio. Measured (docs/speech-alignment.md): right transcripts up to 38 on GRID s1 and 46 on
  // eSpeak NG's synthetic speech; other GRID clips' transcripts 19 to 56 where they aligned at
  // all. Infinity turns the check off.
  double max_score_gap = 50.0;
  // Check + repair of the utterance's first and last phone against the audio's energy
  // (speech_edges.h). Off only to show what the decoder alone does.
  bool repair_edges = true;
  // Word-boundary corrections learned at train time (boundary_corrections.h; a model folder's
  // boundary_corrections.txt), applied last; empty for none.
  std::filesystem::path boundary_corrections;
};

struct WordTime {
  std::string word;  // lower case, as in the transcript
  double start = 0.0, end = 0.0;  // seconds
  // How much worse the word's frames fit its phones than the best free phone sequence:
  // (free - forced) acoustic log score per frame, in PocketSphinx's log units (0 = as good).
  double score_gap = 0.0;
};

struct SpeechAlignment {
  PhoneTiming timing;             // covers the audio: SIL where nobody speaks
  std::vector<WordTime> words;    // in order, silences not listed
  std::string transcript;         // the words aligned (given, or recognised)
  bool recognised = false;        // the transcript had no words, so these were recognised
  std::vector<std::string> warnings;  // e.g. words spelled out by the fallback pronunciation
  double score_gap = 0.0;  // the words' score_gap, weighted by their frames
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
