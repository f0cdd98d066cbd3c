#pragma once
// Stage 4 of `likeness train`: MODELDIR/report.md with its pictures in MODELDIR/report/*.png,
// written from files alone so that it can run by itself (`--stages report`) after the others:
//   MODELDIR/landmarks.txt, motion_basis.txt     variance per mode; each mode as mesh displacement
//   MODELDIR/hmm_monophone.txt, hmm_tied.txt      tree sizes, tied-state count; forced alignment
//   WORK/alphas.txt                               one clip's alpha_t (the first dev clip)
//   WORK/track_summary.txt, motion_summary.txt,   counts, reasons, log-likelihood per pass, dev
//        hmm_log.txt                              scores (report_logs.h)
//   WORK/stage_times.txt                          optional: wall time and peak memory per stage
//   DATA/align/<clip>.align                       that clip's words
//   the prototype mesh and the lexicon            as the motion and hmm stages use them
// The report is rewritten on every run (it takes about a second). A missing or malformed input
// throws likeness::Error naming the file (and the stage that makes it).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace likeness::train {

struct ReportOptions {
  std::filesystem::path model_dir, work_dir, data_dir;
  int alpha_modes_shown = 3;  // the clip figure's lines: modes 1..3
};

struct ReportResult {
  std::filesystem::path report;               // MODELDIR/report.md
  std::vector<std::filesystem::path> figures;  // the PNG files it links
  std::string clip_id;                        // the clip of the alpha_t figure
};

ReportResult run_report_stage(const ReportOptions& options, const std::function<void(const std::string&)>& log);

}  // namespace likeness::train
