#pragma once
// Part of the hmm stage of `likeness train`: the speech aligner's word-boundary corrections
// (speech/boundary_corrections.h) learned from the training clips' aligned words against their
// align files, written to the model folder, and applied to every clip's phones so that the HMMs
// learn the mouth at the boundaries synthesis will later use. The dev clips (is_dev_clip) are
// not used for the fit; their boundary errors before and after are logged. The pipeline writes
// the table after the HMMs.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "avatar/speech/boundary_corrections.h"
#include "avatar/train/hmm_stage.h"
#include "avatar/train/phone_stage.h"

namespace likeness::train {

struct BoundaryErrors {
  double median_ms = 0.0, p90_ms = 0.0;
  size_t boundaries = 0;  // each word's start and end
};

// Word starts and ends of `words` against the align file's spoken words (as `likeness eval`
// counts them); clips whose word counts differ are not counted.
BoundaryErrors boundary_errors(const std::vector<std::vector<speech::TimeSpan>>& aligned,
                               const std::vector<std::vector<speech::TimeSpan>>& truth);

// The spoken words' spans of an align file.
std::vector<speech::TimeSpan> spoken_spans(const std::vector<capture::AlignedWord>& words);

// Fits on the training split of `clips` (those with phones and words) and replaces each clip's
// phones by the corrected ones; returns the table for the caller to save with the HMMs. Clips
// whose cache has no words (version 1) keep their phones, and are counted in the log.
speech::BoundaryCorrections correct_boundaries(std::vector<HmmClip>& clips,
                                               const std::map<std::string, AlignedPhones>& phones,
                                               const HmmStageOptions& split,
                                               const std::function<void(const std::string&)>& log);

}  // namespace likeness::train
