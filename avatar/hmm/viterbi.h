#pragma once
// Forced alignment (paper, sections 3.2 and 4; HTK's HVite -a): the single best state path of an
// utterance through a model chain, or through a word network of alternative pronunciations.
// Frame ranges are half-open, [first_frame, end_frame), in frames of the observation matrix.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "avatar/hmm/network.h"

namespace likeness::hmm {

struct StateSegment {
  int position = 0;  // emitting state index within its model (0-based)
  int state = 0;     // pool index
  int first_frame = 0, end_frame = 0;
};

struct ModelSegment {
  std::string model;
  int word = 0, alternative = 0;  // which word and which of its pronunciations (0, 0 for a chain)
  int first_frame = 0, end_frame = 0;
  std::vector<StateSegment> states;  // in time order; a state the path skips is absent
};

struct Alignment {
  double log_likelihood = 0.0;  // of the best path (not the total over paths)
  std::vector<ModelSegment> models;
};

// Best path through any network; std::nullopt when the utterance is too short or has no path
// of non-zero likelihood. Throws likeness::Error when the frames' dimension differs from the set's.
std::optional<Alignment> viterbi_align(const ModelSet& set, const Network& net, const Eigen::MatrixXd& frames);

// Against a model sequence; the result has exactly one segment per model, in order.
std::optional<Alignment> force_align(const ModelSet& set, const Eigen::MatrixXd& frames,
                                     std::span<const std::string> models);

struct PronunciationChoice {
  Alignment alignment;
  std::vector<int> chosen;          // per word, the index of the pronunciation on the best path
  std::vector<std::string> models;  // the chosen pronunciations concatenated: the new transcription
};

// One best path through the word network: the best combination of pronunciations, found by
// Viterbi over the network rather than by trying the combinations.
std::optional<PronunciationChoice> align_pronunciations(const ModelSet& set, const Eigen::MatrixXd& frames,
                                                        std::span<const WordAlternatives> words);

}  // namespace likeness::hmm
