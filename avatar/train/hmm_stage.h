#pragma once
// Stage hmm of `likeness train`: the paper's section 3.2, step by step, on alpha_t + deltas.
// With phone times from the audio (every clip's `phones`, phone_stage.h) the models are trained
// inside the acoustic phone segments at 100 fps (hmm_segments.h):
//   monophones: 3-state phones, 5-state SIL, flat start, Baum-Welch passes on the segments;
//   triphones (cross-word, SIL context-free), tied states by decision trees, as below.
// Without phone times (no audio), embedded re-estimation on the 25 fps video alone:
//   monophones: 2-state phones (3-state SIL), flat start, 6 Baum-Welch passes on transcriptions
//     with SIL only at the ends; forced alignment over each word's two dictionary variants (as
//     is, and ending in SIL) picks every utterance's pronunciation; 2 passes;
//   triphones: cloned from the monophones for every context seen (cross-word), 2 passes;
//   tied states: decision-tree clustering with phonetic questions, 2 passes.
// The log-likelihood per frame of every pass is logged; a dev split scores both final sets.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "avatar/capture/grid_corpus.h"
#include "avatar/hmm/clustering.h"
#include "avatar/hmm/model_set.h"
#include "avatar/speech/lexicon.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::train {

struct HmmClip {
  std::string id;
  Eigen::MatrixXd alphas;                    // frames x N
  std::vector<capture::AlignedWord> words;   // the transcription (silences ignored)
  // Phone times from the clip's audio; when any clip has them, clips without are left out.
  std::optional<speech::PhoneTiming> phones;
};

struct HmmStageOptions {
  int monophone_passes = 6, realigned_passes = 2, triphone_passes = 2, tied_passes = 2;
  // Per video frame (scaled by `upsample` for segmented training); chosen with uniform states on
  // the dev clips' aperture r (0.886 at 50 / 20, 0.889 here, 0.890 at 12 / 5; docs/training.md).
  double tree_min_gain = 25.0;        // log-likelihood units
  double tree_min_occupancy = 10.0;   // soft frames per leaf
  int dev_every = 10;                 // every 10th clip (by id) is held out
  // Segmented training (clips with phones): video frames upsampled by this factor (25 -> 100
  // fps) and this many emitting states per phone and SIL. The tree thresholds above are per
  // video frame and are scaled by the factor (4 interpolated frames carry one frame's evidence).
  int upsample = 4;
  int segment_states = 3;
  int silence_states = 5;  // GRID's leading silence is 0.5-0.9 s, and the lips move in its last part
  // Neighbours per side in the context-dependent names and questions: 1 triphones, 2 quinphones.
  int context_width = 1;
  // Segmented training: states fixed at equal fractions of each phone segment (true;
  // hmm/uniform_alignment.h) or aligned by Baum-Welch (false). Uniform: full r 0.875 -> 0.889 on
  // the dev clips (docs/training.md). The embedded fallback (no phones) is always Baum-Welch.
  bool uniform_states = true;
  int threads = 2;
};

// The held-out split: clip `index` of run_hmm_stage's clips is a dev clip (every dev_every-th).
bool is_dev_clip(const HmmStageOptions& options, size_t index);

struct PassLog {
  std::string step;  // "monophone 3/6", ...
  double log_likelihood_per_frame = 0.0;
  int utterances = 0, skipped = 0;
};

struct HmmStageResult {
  hmm::ModelSet monophones, tied;
  std::vector<PassLog> passes;
  int train_clips = 0, dev_clips = 0, unknown_word_clips = 0, realigned_with_sil = 0;
  int clips_without_phones = 0;  // segmented training: clips the phones stage could not align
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
