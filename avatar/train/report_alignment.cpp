#include "avatar/train/report_alignment.h"

#include "avatar/hmm/network.h"
#include "avatar/hmm/viterbi.h"
#include "avatar/train/hmm_stage.h"

namespace likeness::train {
namespace {

constexpr const char* kSil = "SIL";

}  // namespace

ClipSegmentation segment_clip(const hmm::ModelSet& monophones, const Eigen::MatrixXd& alphas,
                              const std::vector<capture::AlignedWord>& words, const speech::Lexicon& lexicon) {
  ClipSegmentation out;
  for (const auto& w : words)
    out.words.push_back({w.word, w.start_seconds() * kClipFps, w.end_seconds() * kClipFps, w.is_silence()});

  // The hmm stage's realignment network (hmm_stage.cpp): SIL, then per word every dictionary
  // pronunciation as is and ending in SIL, then SIL.
  std::vector<hmm::WordAlternatives> network{{kSil, {{kSil}}}};
  for (const auto& w : capture::spoken_words(words)) {
    hmm::WordAlternatives alt{w, {}};
    for (const auto& p : lexicon.lookup(w)) {
      alt.pronunciations.push_back(p.units);
      alt.pronunciations.push_back(p.units);
      alt.pronunciations.back().push_back(kSil);
    }
    if (alt.pronunciations.empty()) {
      out.note = "'" + w + "' is not in the dictionary";
      return out;
    }
    network.push_back(std::move(alt));
  }
  network.push_back({kSil, {{kSil}}});
  const auto choice = hmm::align_pronunciations(monophones, hmm_features(alphas), network);
  if (!choice) {
    out.note = "no alignment path (the clip is shorter than its transcription's minimum duration)";
    return out;
  }
  for (const auto& m : choice->alignment.models)
    out.phones.push_back({m.model, double(m.first_frame), double(m.end_frame), m.model == kSil});
  out.log_likelihood = choice->alignment.log_likelihood / double(alphas.rows());
  return out;
}

}  // namespace likeness::train
