#pragma once
// `likeness train`: the stages in order, each resumable (a stage whose outputs are complete and
// newer than its inputs is skipped), each logging a line per step, all outputs atomic.
//   track   dlib landmarks for every clip, cached in WORK/tracks/<id>.track
//   motion  MODEL/motion_basis.txt (modes + blink on the prototype), MODEL/landmarks.txt,
//           WORK/alphas.txt (alpha_t of every clip)
//   phones  every clip's audio aligned to its words (phone_stage.h), WORK/phones/<id>.phones
//   hmm     MODEL/hmm_monophone.txt, MODEL/hmm_tied.txt (hmm_stage.h), trained inside the
//           acoustic phone segments (without the phones stage: on the video alone)
//   rest    MODEL/rest_offset.txt (rest_stage.h): the photograph's passing expression, learned
//           from the training clips' first frames against the tied HMMs' synthesis (always
//           rerun: about a second)
//   report  MODEL/report.md with MODEL/report/*.png (report_stage.h), from the files the others
//           leave in WORK: track_summary.txt, motion_summary.txt, hmm_log.txt, stage_times.txt
// The hmm and report stages follow the same pattern (see docs/training.md for their state).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "avatar/train/hmm_stage.h"

namespace likeness::train {

struct TrainOptions {
  std::filesystem::path data_dir;   // GRID speaker folder: video/, align/
  std::filesystem::path model_dir;  // committed models are written here
  std::filesystem::path work_dir;   // caches (tracks, alphas); default: MODEL/../build/train-work
  int limit = 0;                    // first N clips (sorted by id); 0 = all
  int modes = 9;                    // N, the paper's choice
  unsigned threads = 0;             // 0 = all cores
  std::vector<std::string> stages{"track", "motion", "phones", "hmm", "rest", "report"};
  HmmStageOptions hmm;              // its threads are set from `threads`
  // Learn word-boundary corrections for the aligner from the training clips' align files
  // (speech/boundary_corrections.h) and train the HMMs on the corrected phones.
  bool boundary_corrections = true;
  std::function<void(const std::string&)> log = [](const std::string&) {};
  std::function<void(const std::string& stage, size_t done, size_t total)> progress;
};

struct TrainReport {
  size_t clips_listed = 0, corpus_errors = 0;
  size_t tracked = 0, dropped = 0, failed = 0, from_cache = 0;
  size_t frames_used = 0;
  size_t phones_aligned = 0, phones_failed = 0;  // clips, when the phones stage ran
  std::vector<double> explained;  // cumulative variance explained by 1..N modes
  std::vector<std::string> skipped_stages;
  double dev_monophone_ll = 0.0, dev_tied_ll = 0.0;  // per frame, when the hmm stage ran
  std::filesystem::path report_path;                 // MODEL/report.md, when the report stage ran
};

// Throws likeness::Error for problems that stop the run (no data folder, no usable clip);
// per-clip problems are logged and counted.
TrainReport run_training(const TrainOptions& options);

}  // namespace likeness::train
