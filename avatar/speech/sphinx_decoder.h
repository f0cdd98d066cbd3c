#pragma once
// One PocketSphinx 5prealpha decoder (ps_decoder_t), owned, with the three searches the aligner
// needs: a language-model search for recognition, and linear grammars (finite-state, one word
// after another) for forced alignment. 5prealpha has no -alignctl: a grammar that accepts only
// the transcript, decoded with the Viterbi search, is the forced alignment (segments in 10 ms
// frames from ps_seg_iter).
//
// Not thread-safe: a decoder is one search state. Use one SphinxDecoder per thread.
//
// Logging: PocketSphinx writes its configuration and per-utterance statistics to stderr. A
// process-wide sphinxbase callback drops INFO and WARN and keeps the last ERROR messages of the
// calling thread, which decoder failures quote in their likeness::Error.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

struct ps_decoder_s;

namespace likeness::speech {

inline constexpr int kSphinxSampleRate = 16000;
inline constexpr double kSphinxFrameSeconds = 0.01;  // -frate 100
// The filler word PocketSphinx uses for silence (noisedict: <sil> SIL).
inline constexpr const char* kSphinxSilenceWord = "<sil>";

struct SphinxModelPaths {
  std::filesystem::path acoustic_model, dictionary, language_model;  // language_model may be empty
  // An MLLR transform of the acoustic model's means and variances (SphinxTrain's mllr_solve
  // output, PocketSphinx's -mllr): speaker adaptation made at train time. Empty: none.
  std::filesystem::path mllr;
};

struct SphinxSegment {
  std::string word;         // as in the dictionary: "bin", "read(2)", "<sil>", "+NSN+"
  int first_frame = 0;      // inclusive
  int last_frame = 0;       // inclusive
  int32_t acoustic_score = 0;  // log-domain (PocketSphinx's logmath base), <= 0
};

struct SphinxResult {
  std::vector<SphinxSegment> segments;
  std::string hypothesis;   // words without fillers, space separated
  int frames = 0;           // frames decoded
};

// A self-loop of a filler word (silence "<sil>", noise "+NSN+" ...) at a grammar state.
struct FillerLoop {
  int state = 0;
  std::string word = kSphinxSilenceWord;
  double probability = 0.005;  // PocketSphinx's -silprob
};

// A linear grammar: word k leads from state k to state k + 1; state 0 starts, the last ends.
// Fillers only where listed (none listed: PocketSphinx's own silence and noise loops at every
// state, with -silprob and -fillprob).
struct LinearGrammar {
  std::vector<std::string> words;
  std::vector<FillerLoop> fillers;
};

class SphinxDecoder {
 public:
  // Throws likeness::Error naming a missing model file, an MLLR file that does not fit the
  // acoustic model, or PocketSphinx's own error.
  explicit SphinxDecoder(const SphinxModelPaths& paths);
  ~SphinxDecoder();
  SphinxDecoder(const SphinxDecoder&) = delete;
  SphinxDecoder& operator=(const SphinxDecoder&) = delete;

  // The pronunciation (phones without stress, "B IH N") of a dictionary word, e.g. "read(2)".
  std::optional<std::vector<std::string>> pronunciation(const std::string& word) const;
  // Adds a word; throws likeness::Error when PocketSphinx refuses it (an unknown phone).
  void add_word(const std::string& word, const std::vector<std::string>& phones);

  // Recognition with the language model; nullopt when nothing was recognised.
  std::optional<SphinxResult> recognise(std::span<const int16_t> samples_16k);
  // Free phone decoding (a phone loop weighted by `phone_language_model`), the reference score
  // for judging an alignment: nullopt when nothing was decoded.
  std::optional<SphinxResult> phone_loop(const std::filesystem::path& phone_language_model,
                                         std::span<const int16_t> samples_16k);
  // Viterbi decoding through the grammar; nullopt when no path reaches its end (the audio is too
  // short for it, or the beams lost it).
  std::optional<SphinxResult> align(const LinearGrammar& grammar, std::span<const int16_t> samples_16k);

 private:
  std::optional<SphinxResult> decode(std::span<const int16_t> samples);
  ps_decoder_s* ps_ = nullptr;
  std::string language_model_search_;  // empty without a language model
  bool has_phone_loop_ = false;
};

// The last PocketSphinx ERROR message logged on this thread ("" if none), for error reports.
std::string last_sphinx_error();

}  // namespace likeness::speech
