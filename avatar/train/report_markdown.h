#pragma once
// The text of MODELDIR/report.md, from what report_stage.cpp gathered. Pure formatting: no file
// is read here, so a test can check the text against planted numbers.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "avatar/hmm/clustering.h"
#include "avatar/hmm/model_set.h"
#include "avatar/train/report_alignment.h"
#include "avatar/train/report_logs.h"

namespace likeness::train {

// One centre phone's trees (one per emitting-state position), from the tied set's file, with
// the split gain from the hmm log when it has the tree.
struct TreeRow {
  std::string centre;
  int triphones = 0;                        // trained triphone HMMs with this centre
  std::vector<int> leaves;                  // per position: tied states
  std::vector<std::string> root_questions;  // per position; "-" for a single-leaf tree
  double gain = 0.0;                        // total over the centre's trees
  bool has_gain = false;
};

std::vector<TreeRow> summarise_trees(const hmm::ModelSet& tied, const std::vector<hmm::TreeSummary>& logged);

struct ReportFigure {
  std::string file;     // relative to report.md, e.g. "report/variance.png"
  std::string caption;  // the alt text and the paragraph under the picture
};

struct ReportContent {
  std::string model_name, model_dir, work_dir;
  TrackLog track;
  MotionLog motion;
  HmmLog hmm;
  std::vector<StageTime> times;  // empty: no WORK/stage_times.txt
  Eigen::VectorXd variances;
  double total_variance = 0.0;
  size_t alpha_clips = 0, alpha_rows = 0;
  int monophones = 0, monophone_states = 0;
  int tied_triphones = 0, tied_pool_states = 0;
  std::vector<TreeRow> trees;
  std::string clip_id, clip_words, clip_role;
  ClipSegmentation clip;
  ReportFigure variance, modes, likelihood, alpha;
};

std::string format_report(const ReportContent& content);

}  // namespace likeness::train
