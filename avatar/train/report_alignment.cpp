#include "avatar/train/report_alignment.h"

#include "avatar/hmm/network.h"
#include "avatar/hmm/viterbi.h"
#include "avatar/speech/phone_set.h"
#include "avatar/train/hmm_stage.h"

namespace likeness::train {
namespace {

constexpr const char* kSil = "SIL";

std::vector<FrameSpan> word_spans(const std::vector<capture::AlignedWord>& words) {
  std::vector<FrameSpan> out;
  for (const auto& w : words) out.push_back({w.word, w.start_seconds() * kClipFps, w.end_seconds() * kClipFps, w.is_silence()});
  return out;
}

}  // namespace

ClipSegmentation acoustic_segmentation(const speech::PhoneTiming& timing, const std::vector<capture::AlignedWord>& words) {
  ClipSegmentation out;
  out.words = word_spans(words);
  out.acoustic = true;
  for (const auto& p : timing.phones)
    out.phones.push_back({speech::unit_name(p.phone, p.stress), p.start * kClipFps, p.end * kClipFps, p.phone == kSil});
  if (out.phones.empty()) out.note = "the phone file holds no phone";
  return out;
}

ClipSegmentation segment_clip(const hmm::ModelSet& monophones, const Eigen::MatrixXd& alphas,
                              const std::vector<capture::AlignedWord>& words, const speech::Lexicon& lexicon) {
  ClipSegmentation out;
  out.words = word_spans(words);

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
