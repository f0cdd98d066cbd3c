#pragma once
// Stage 3 of `likeness train`: the paper's section 3.2, step by step, on alpha_t + deltas.
//   monophones: 2-state phones (3-state SIL), flat start, 6 Baum-Welch passes on transcriptions
//     with SIL only at the ends; forced alignment over each word's two dictionary variants (as
//     is, and ending in SIL) picks every utterance's pronunciation; 2 passes;
//   triphones: cloned from the monophones for every context seen (cross-word), 2 passes;
//   tied states: decision-tree clustering with phonetic questions, 2 passes.
// The log-likelihood per frame of every pass is logged; a dev split scores both final sets.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "avatar/capture/grid_corpus.h"
#include "avatar/hmm/clustering.h"
#include "avatar/hmm/model_set.h"
#include "avatar/speech/lexicon.h"

namespace likeness::train {

struct HmmClip {
  std::string id;
  Eigen::MatrixXd alphas;                    // frames x N
  std::vector<capture::AlignedWord> words;   // the transcription (silences ignored)
};

struct HmmStageOptions {
  int monophone_passes = 6, realigned_passes = 2, triphone_passes = 2, tied_passes = 2;
  double tree_min_gain = 200.0;       // log-likelihood units; see docs/training.md
  double tree_min_occupancy = 40.0;   // soft frames per leaf
  int dev_every = 10;                 // every 10th clip (by id) is held out
  int threads = 2;
};

struct PassLog {
  std::string step;  // "monophone 3/6", ...
  double log_likelihood_per_frame = 0.0;
  int utterances = 0, skipped = 0;
};

struct HmmStageResult {
  hmm::ModelSet monophones, tied;
  std::vector<PassLog> passes;
  int train_clips = 0, dev_clips = 0, unknown_word_clips = 0, realigned_with_sil = 0;
  int triphones_seen = 0, tied_states = 0, states_before_tying = 0, trees = 0;
  double dev_monophone_ll = 0.0, dev_tied_ll = 0.0;  // per frame
  std::vector<std::string> tree_lines;  // one per tree
  std::vector<hmm::TreeSummary> tree_summaries;  // the same, as numbers (for the report)
  std::vector<std::string> dev_ids;              // the held-out clips, in order
};

// The 27-dimensional observations: alpha, first and second derivatives.
Eigen::MatrixXd hmm_features(const Eigen::MatrixXd& alphas);

// Throws likeness::Error when no clip can be used.
HmmStageResult run_hmm_stage(const std::vector<HmmClip>& clips, const speech::Lexicon& lexicon,
                             const HmmStageOptions& options, const std::function<void(const std::string&)>& log);

}  // namespace likeness::train
