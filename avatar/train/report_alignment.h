#pragma once
// The phone segmentation of one clip for the report's alpha_t figure: a forced alignment of the
// clip's alpha + deltas with the monophone set, through the same word network the hmm stage
// realigns with (each word as the lexicon has it, or followed by SIL; SIL at both ends), so the
// picture shows what the trained models make of the clip. The words' own spans come from the
// corpus's align file (GRID's audio alignment), drawn alongside for comparison.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "avatar/capture/grid_corpus.h"
#include "avatar/hmm/model_set.h"
#include "avatar/speech/lexicon.h"
#include "avatar/speech/phone_timing.h"
#include "avatar/train/report_figures.h"

namespace likeness::train {

// GRID video runs at 25 frames per second and alphas.txt has one row per video frame.
inline constexpr double kClipFps = 25.0;

struct ClipSegmentation {
  std::vector<FrameSpan> words;   // from the align file, in frames
  std::vector<FrameSpan> phones;  // from the forced alignment; empty when it failed
  double log_likelihood = 0.0;    // of the best path, per frame (forced alignment only)
  bool acoustic = false;          // phones from the speech aligner, not a forced alignment
  std::string note;               // why there are no phones, when there are none
};

ClipSegmentation segment_clip(const hmm::ModelSet& monophones, const Eigen::MatrixXd& alphas,
                              const std::vector<capture::AlignedWord>& words, const speech::Lexicon& lexicon);

// The clip's phones as the phones stage aligned them on its audio (WORK/phones/<id>.phones): the
// segments the segmented hmm stage trained on, so the figure shows what the models learned from.
ClipSegmentation acoustic_segmentation(const speech::PhoneTiming& timing, const std::vector<capture::AlignedWord>& words);

}  // namespace likeness::train
