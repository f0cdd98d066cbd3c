#include "avatar/train/report_logs.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <sys/resource.h>
#include <type_traits>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"

namespace likeness::train {
namespace {

// A parsed keyed file: each record's key, the rest of its line and its line number.
struct Record {
  std::string key, rest;
  int line = 0;
};

class KeyedFile {
 public:
  KeyedFile(const std::filesystem::path& path, const std::string& magic) : source_(path.string()) {
    std::istringstream in(read_file(path));
    std::string l;
    int number = 0;
    bool header = false;
    while (std::getline(in, l)) {
      ++number;
      if (l.empty() || l[0] == '#') continue;
      std::istringstream words(l);
      Record r;
      r.line = number;
      words >> r.key;
      std::getline(words >> std::ws, r.rest);
      if (!header) {
        if (r.key != magic) fail(r, "not a " + magic + " file (bad magic)");
        if (r.rest != "1") fail(r, "unsupported version (this build reads version 1)");
        header = true;
        continue;
      }
      records_.push_back(std::move(r));
    }
    if (!header) throw Error(source_ + ": empty file (expected '" + magic + " 1')");
  }

  const std::vector<Record>& records() const { return records_; }

  [[noreturn]] void fail(const Record& r, const std::string& why) const {
    throw Error(source_ + ":" + std::to_string(r.line) + ": " + why);
  }

  // The one record with this key, parsed as a number; a missing key names the file.
  template <typename T>
  T number(const std::string& key) const {
    const Record* found = nullptr;
    for (const auto& r : records_)
      if (r.key == key) {
        if (found) fail(r, "'" + key + "' given twice");
        found = &r;
      }
    if (!found) throw Error(source_ + ": missing '" + key + "'");
    std::istringstream in(found->rest);
    T v{};
    std::string extra;
    if (!(in >> v) || (in >> extra)) fail(*found, "expected '" + key + " <number>'");
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) fail(*found, "'" + key + "' is not finite");
    } else if (v < 0) {
      fail(*found, "'" + key + "' is negative");
    }
    return v;
  }

 private:
  std::string source_;
  std::vector<Record> records_;
};

void save_text(const std::filesystem::path& path, const std::string& text) {
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

// Free text goes on one line: a reason with a newline would otherwise start a bogus record.
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

}  // namespace

TrackLog make_track_log(size_t clips_listed, const std::vector<capture::CorpusFileError>& corpus_errors,
                        const capture::DatasetSummary& summary) {
  TrackLog log;
  log.clips_listed = clips_listed;
  for (const auto& e : corpus_errors) log.corpus_errors.push_back(e.path.string() + ": " + e.reason);
  log.tracked = summary.tracked;
  log.dropped = summary.dropped;
  log.failed = summary.failed;
  log.from_cache = summary.from_cache;
  log.frames_interpolated = summary.frames_interpolated;
  log.frames_lost = summary.frames_lost;
  log.dropped_clips = summary.dropped_clips;
  log.failed_clips = summary.failed_clips;
  return log;
}

void save_track_log(const TrackLog& log, const std::filesystem::path& path) {
  std::ostringstream out;
  out << "likeness-track-summary 1\nclips_listed " << log.clips_listed << "\ncorpus_errors "
      << log.corpus_errors.size() << "\ntracked " << log.tracked << "\ndropped " << log.dropped << "\nfailed "
      << log.failed << "\nfrom_cache " << log.from_cache << "\nframes_interpolated " << log.frames_interpolated
      << "\nframes_lost " << log.frames_lost << '\n';
  for (const auto& e : log.corpus_errors) out << "corpus_error " << one_line(e) << '\n';
  for (const auto& p : log.dropped_clips) out << "dropped_clip " << p.id << ' ' << one_line(p.reason) << '\n';
  for (const auto& p : log.failed_clips) out << "failed_clip " << p.id << ' ' << one_line(p.reason) << '\n';
  save_text(path, out.str());
}

TrackLog load_track_log(const std::filesystem::path& path) {
  const KeyedFile file(path, "likeness-track-summary");
  TrackLog log;
  log.clips_listed = file.number<size_t>("clips_listed");
  const auto corpus_errors = file.number<size_t>("corpus_errors");
  log.tracked = file.number<size_t>("tracked");
  log.dropped = file.number<size_t>("dropped");
  log.failed = file.number<size_t>("failed");
  log.from_cache = file.number<size_t>("from_cache");
  log.frames_interpolated = file.number<size_t>("frames_interpolated");
  log.frames_lost = file.number<size_t>("frames_lost");
  for (const auto& r : file.records()) {
    if (r.key == "corpus_error") {
      log.corpus_errors.push_back(r.rest);
    } else if (r.key == "dropped_clip" || r.key == "failed_clip") {
      std::istringstream in(r.rest);
      capture::ClipProblem p;
      if (!(in >> p.id)) file.fail(r, "expected '" + r.key + " ID REASON'");
      std::getline(in >> std::ws, p.reason);
      (r.key == "dropped_clip" ? log.dropped_clips : log.failed_clips).push_back(std::move(p));
    }
  }
  if (log.corpus_errors.size() != corpus_errors)
    throw Error(path.string() + ": corpus_errors says " + std::to_string(corpus_errors) + " but " +
                std::to_string(log.corpus_errors.size()) + " corpus_error lines follow (truncated?)");
  return log;
}

MotionLog make_motion_log(const MotionStageResult& result) {
  MotionLog log;
  log.clips = result.clips.size();
  log.frames_used = result.frames_used;
  for (const auto& c : result.clips) log.frames_held += size_t(c.filled_frames);
  return log;
}

void save_motion_log(const MotionLog& log, const std::filesystem::path& path) {
  std::ostringstream out;
  out << "likeness-motion-summary 1\nclips " << log.clips << "\nframes_used " << log.frames_used << "\nframes_held "
      << log.frames_held << '\n';
  save_text(path, out.str());
}

MotionLog load_motion_log(const std::filesystem::path& path) {
  const KeyedFile file(path, "likeness-motion-summary");
  return {file.number<size_t>("clips"), file.number<size_t>("frames_used"), file.number<size_t>("frames_held")};
}

HmmLog make_hmm_log(const HmmStageResult& r) {
  HmmLog log;
  log.train_clips = r.train_clips;
  log.dev_clips = r.dev_clips;
  log.unknown_word_clips = r.unknown_word_clips;
  log.realigned_with_sil = r.realigned_with_sil;
  log.triphones_seen = r.triphones_seen;
  log.states_before_tying = r.states_before_tying;
  log.tied_states = r.tied_states;
  log.dev_monophone_ll = r.dev_monophone_ll;
  log.dev_tied_ll = r.dev_tied_ll;
  log.dev_ids = r.dev_ids;
  log.passes = r.passes;
  log.trees = r.tree_summaries;
  return log;
}

void save_hmm_log(const HmmLog& log, const std::filesystem::path& path) {
  std::ostringstream out;
  out.precision(10);
  out << "likeness-hmm-log 1\ntrain_clips " << log.train_clips << "\ndev_clips " << log.dev_clips
      << "\nunknown_word_clips " << log.unknown_word_clips << "\nrealigned_with_sil " << log.realigned_with_sil
      << "\ntriphones_seen " << log.triphones_seen << "\nstates_before_tying " << log.states_before_tying
      << "\ntied_states " << log.tied_states << "\ndev_monophone_ll " << log.dev_monophone_ll << "\ndev_tied_ll "
      << log.dev_tied_ll << '\n';
  for (const auto& id : log.dev_ids) out << "dev_clip " << id << '\n';
  for (const auto& p : log.passes)
    out << "pass " << p.log_likelihood_per_frame << ' ' << p.utterances << ' ' << p.skipped << ' ' << one_line(p.step)
        << '\n';
  for (const auto& t : log.trees)
    out << "tree " << t.centre << ' ' << t.position << ' ' << t.triphones << ' ' << t.leaves << ' ' << t.gain << ' '
        << (t.root_question.empty() ? "-" : t.root_question) << '\n';
  save_text(path, out.str());
}

HmmLog load_hmm_log(const std::filesystem::path& path) {
  const KeyedFile file(path, "likeness-hmm-log");
  HmmLog log;
  log.train_clips = file.number<int>("train_clips");
  log.dev_clips = file.number<int>("dev_clips");
  log.unknown_word_clips = file.number<int>("unknown_word_clips");
  log.realigned_with_sil = file.number<int>("realigned_with_sil");
  log.triphones_seen = file.number<int>("triphones_seen");
  log.states_before_tying = file.number<int>("states_before_tying");
  log.tied_states = file.number<int>("tied_states");
  log.dev_monophone_ll = file.number<double>("dev_monophone_ll");
  log.dev_tied_ll = file.number<double>("dev_tied_ll");
  for (const auto& r : file.records()) {
    std::istringstream in(r.rest);
    if (r.key == "dev_clip") {
      std::string id;
      if (!(in >> id)) file.fail(r, "expected 'dev_clip ID'");
      log.dev_ids.push_back(id);
    } else if (r.key == "pass") {
      PassLog p;
      if (!(in >> p.log_likelihood_per_frame >> p.utterances >> p.skipped) || !std::isfinite(p.log_likelihood_per_frame))
        file.fail(r, "expected 'pass LL UTTERANCES SKIPPED STEP'");
      std::getline(in >> std::ws, p.step);
      if (p.step.empty()) file.fail(r, "a pass without its step name");
      log.passes.push_back(std::move(p));
    } else if (r.key == "tree") {
      hmm::TreeSummary t;
      if (!(in >> t.centre >> t.position >> t.triphones >> t.leaves >> t.gain >> t.root_question))
        file.fail(r, "expected 'tree CENTRE POSITION TRIPHONES LEAVES GAIN ROOT'");
      if (t.root_question == "-") t.root_question.clear();
      log.trees.push_back(std::move(t));
    }
  }
  if (int(log.dev_ids.size()) != log.dev_clips)
    throw Error(path.string() + ": dev_clips says " + std::to_string(log.dev_clips) + " but " +
                std::to_string(log.dev_ids.size()) + " dev_clip lines follow (truncated?)");
  return log;
}

std::string pass_stage(const std::string& step) {
  const size_t space = step.find_last_of(' ');
  if (space == std::string::npos || step.find('/', space) == std::string::npos) return step;
  return step.substr(0, space);
}

void save_stage_times(const std::vector<StageTime>& times, const std::filesystem::path& path) {
  std::ostringstream out;
  out.precision(6);
  out << "likeness-stage-times 1\n";
  for (const auto& t : times) out << "stage " << t.stage << ' ' << t.seconds << ' ' << t.peak_mb << ' ' << t.status << '\n';
  save_text(path, out.str());
}

std::vector<StageTime> load_stage_times(const std::filesystem::path& path) {
  const KeyedFile file(path, "likeness-stage-times");
  std::vector<StageTime> times;
  for (const auto& r : file.records()) {
    if (r.key != "stage") file.fail(r, "expected 'stage NAME SECONDS PEAK_MB STATUS'");
    std::istringstream in(r.rest);
    StageTime t;
    if (!(in >> t.stage >> t.seconds >> t.peak_mb >> t.status) || !(t.seconds >= 0) || !(t.peak_mb >= 0))
      file.fail(r, "expected 'stage NAME SECONDS PEAK_MB STATUS' with non-negative numbers");
    if (t.status != "ran" && t.status != "up-to-date" && t.status != "earlier")
      file.fail(r, "status '" + t.status + "' is not ran, up-to-date or earlier");
    times.push_back(std::move(t));
  }
  return times;
}

double peak_resident_mb() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return double(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

StageTimer::StageTimer(std::filesystem::path path) : path_(std::move(path)), start_(std::chrono::steady_clock::now()) {
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec)) return;
  try {
    times_ = load_stage_times(path_);
  } catch (const Error&) {
    times_.clear();
  }
  // From now on the old figures are an earlier run's; saved at once so that a report written
  // later in this run (which reads the file) does not call them this run's.
  for (auto& t : times_)
    if (t.status == "ran") t.status = "earlier";
  save_stage_times(times_, path_);
}

void StageTimer::begin() { start_ = std::chrono::steady_clock::now(); }

void StageTimer::end(const std::string& stage, bool up_to_date) {
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
  const StageTime now{stage, elapsed.count(), peak_resident_mb(), up_to_date ? "up-to-date" : "ran"};
  const auto it = std::find_if(times_.begin(), times_.end(), [&](const StageTime& t) { return t.stage == stage; });
  if (it == times_.end())
    times_.push_back(now);
  else if (!(up_to_date && it->status == "earlier"))  // fresh outputs keep the figures of the run that made them
    *it = now;
  save_stage_times(times_, path_);
}

}  // namespace likeness::train
