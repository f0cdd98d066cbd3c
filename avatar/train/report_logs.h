#pragma once
// What the earlier stages of `likeness train` leave in WORK for the report stage, so that the
// report can be written by a later run (`--stages report`) from files alone. Versioned text,
// one record per line, "key value ..."; blank lines and lines starting with '#' are ignored.
// Loads throw likeness::Error "<file>:<line>: <cause>" (or "<file>: missing '<key>'"); saves are
// atomic.
//
//   WORK/track_summary.txt             written by the track stage
//     likeness-track-summary 1
//     clips_listed N | corpus_errors N | tracked N | dropped N | failed N | from_cache N
//     frames_interpolated N | frames_lost N           (one line each)
//     corpus_error TEXT                 one per bad corpus file: "<path>: <reason>"
//     dropped_clip ID REASON            one per dropped clip (reason: the rest of the line)
//     failed_clip ID REASON
//
//   WORK/motion_summary.txt             written by the motion stage
//     likeness-motion-summary 1
//     clips N | frames_used N | frames_held N
//   frames_used: the tracked frames the PCA saw; frames_held: frames still lost after gap
//   filling, which alphas.txt holds at a neighbour's value (so it has used + held rows).
//
//   WORK/hmm_log.txt                    written by the hmm stage
//     likeness-hmm-log 1
//     train_clips N | dev_clips N | unknown_word_clips N | realigned_with_sil N
//     triphones_seen N | states_before_tying N | tied_states N
//     dev_monophone_ll X | dev_tied_ll X                 per frame
//     dev_clip ID                       the held-out clips, in order
//     pass LL UTTERANCES SKIPPED STEP   one per Baum-Welch pass; STEP e.g. "monophone+align 1/2"
//     tree CENTRE POSITION TRIPHONES LEAVES GAIN ROOT   one per tree; ROOT "-" for a leaf root
//
//   WORK/stage_times.txt                rewritten after every stage of every run
//     likeness-stage-times 1
//     stage NAME SECONDS PEAK_MB STATUS
//   SECONDS is the stage's wall time (std::chrono::steady_clock); PEAK_MB the process's peak
//   resident memory when the stage ended (getrusage ru_maxrss: a running maximum over the run,
//   so it includes the stages before). STATUS: "ran" (this run did the work), "up-to-date"
//   (this run found the outputs fresh and skipped), "earlier" (the figures of the earlier run
//   that made the outputs this run found fresh).
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "avatar/capture/dataset_tracker.h"
#include "avatar/capture/grid_corpus.h"
#include "avatar/hmm/clustering.h"
#include "avatar/train/hmm_stage.h"
#include "avatar/train/motion_stage.h"

namespace likeness::train {

struct TrackLog {
  size_t clips_listed = 0, tracked = 0, dropped = 0, failed = 0, from_cache = 0;
  size_t frames_interpolated = 0, frames_lost = 0;
  std::vector<std::string> corpus_errors;  // "<path>: <reason>"
  std::vector<capture::ClipProblem> dropped_clips, failed_clips;
};

TrackLog make_track_log(size_t clips_listed, const std::vector<capture::CorpusFileError>& corpus_errors,
                        const capture::DatasetSummary& summary);
void save_track_log(const TrackLog& log, const std::filesystem::path& path);
TrackLog load_track_log(const std::filesystem::path& path);

struct MotionLog {
  size_t clips = 0, frames_used = 0, frames_held = 0;
};

MotionLog make_motion_log(const MotionStageResult& result);
void save_motion_log(const MotionLog& log, const std::filesystem::path& path);
MotionLog load_motion_log(const std::filesystem::path& path);

struct HmmLog {
  int train_clips = 0, dev_clips = 0, unknown_word_clips = 0, realigned_with_sil = 0;
  int triphones_seen = 0, states_before_tying = 0, tied_states = 0;
  double dev_monophone_ll = 0.0, dev_tied_ll = 0.0;
  std::vector<std::string> dev_ids;
  std::vector<PassLog> passes;
  std::vector<hmm::TreeSummary> trees;
};

HmmLog make_hmm_log(const HmmStageResult& result);
void save_hmm_log(const HmmLog& log, const std::filesystem::path& path);
HmmLog load_hmm_log(const std::filesystem::path& path);

// "monophone+align 1/2" -> "monophone+align": the stage a pass belongs to.
std::string pass_stage(const std::string& step);

struct StageTime {
  std::string stage;
  double seconds = 0.0;
  double peak_mb = 0.0;
  std::string status;  // "ran", "up-to-date" or "earlier"
};

void save_stage_times(const std::vector<StageTime>& times, const std::filesystem::path& path);
std::vector<StageTime> load_stage_times(const std::filesystem::path& path);

// Peak resident memory of this process so far, in MB (getrusage; Linux reports kilobytes).
double peak_resident_mb();

// Times the stages of one run and keeps `path` current: begin() before a stage, end() after it.
// A stage that was up to date keeps the earlier run's figures (status "earlier") when the file
// has them, so the report describes the work that made the outputs. An unreadable old file is
// started afresh (it is a cache of measurements, not an input anyone wrote by hand).
class StageTimer {
 public:
  explicit StageTimer(std::filesystem::path path);
  void begin();
  void end(const std::string& stage, bool up_to_date);
  const std::vector<StageTime>& times() const { return times_; }

 private:
  std::filesystem::path path_;
  std::vector<StageTime> times_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace likeness::train
