#include "avatar/train/pipeline.h"
#include "avatar/train/model_dir.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include "avatar/capture/dataset_tracker.h"
#include "avatar/capture/grid_corpus.h"
#include "avatar/capture/track_file.h"
#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/train/model_files.h"
#include "avatar/train/motion_stage.h"
#include "avatar/train/boundary_stage.h"
#include "avatar/train/hmm_stage.h"
#include "avatar/train/phone_stage.h"
#include "avatar/train/report_logs.h"
#include "avatar/train/report_stage.h"
#include "avatar/train/rest_stage.h"
#include "avatar/hmm/model_file.h"
#include "avatar/speech/lexicon.h"

namespace likeness::train {
namespace {

namespace fs = std::filesystem;

bool wants(const TrainOptions& o, const std::string& stage) {
  return std::find(o.stages.begin(), o.stages.end(), stage) != o.stages.end();
}

// True when every output exists and is newer than every input.
bool fresh(const std::vector<fs::path>& outputs, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  fs::file_time_type oldest_output = fs::file_time_type::max();
  for (const auto& o : outputs) {
    if (!fs::exists(o, ec)) return false;
    oldest_output = std::min(oldest_output, fs::last_write_time(o, ec));
  }
  for (const auto& i : inputs)
    if (fs::exists(i, ec) && fs::last_write_time(i, ec) > oldest_output) return false;
  return true;
}

// The options the HMMs depend on, as one line kept beside hmm_log.txt: a rerun with other options
// retrains, one with the same options and inputs skips.
std::string hmm_settings(const TrainOptions& o) {
  const HmmStageOptions& h = o.hmm;
  char line[400];
  std::snprintf(line, sizeof line,
                "likeness-hmm-settings 1 states %d silence %d upsample %d context %d uniform %d gain %.17g occupancy %.17g "
                "dev_every %d passes %d %d %d %d corrections %d\n",
                h.segment_states, h.silence_states, h.upsample, h.context_width, int(h.uniform_states), h.tree_min_gain,
                h.tree_min_occupancy, h.dev_every, h.monophone_passes, h.realigned_passes, h.triphone_passes,
                h.tied_passes, int(o.boundary_corrections));
  return line;
}

bool same_settings(const fs::path& path, const std::string& settings) {
  try {
    return fs::exists(path) && read_file(path) == settings;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace

TrainReport run_training(const TrainOptions& options) {
  TrainReport report;
  const fs::path work = options.work_dir.empty() ? options.model_dir / "work" : options.work_dir;
  const fs::path tracks_dir = work / "tracks";
  // Wall time and peak memory per stage, for the report (kept current after every stage).
  StageTimer timer(work / "stage_times.txt");

  // The corpus: good clips sorted by id, bad files listed with their reasons.
  capture::Corpus corpus = capture::read_corpus(options.data_dir);
  report.corpus_errors = corpus.errors.size();
  for (const auto& e : corpus.errors) options.log("warning: " + e.path.string() + ": " + e.reason);
  if (options.limit > 0 && corpus.clips.size() > size_t(options.limit)) corpus.clips.resize(size_t(options.limit));
  report.clips_listed = corpus.clips.size();
  if (corpus.clips.empty()) throw Error("no usable clips in '" + options.data_dir.string() + "'");
  options.log("corpus: " + std::to_string(corpus.clips.size()) + " clips, " + std::to_string(corpus.errors.size()) +
              " bad files");

  // Stage track (the tracker reuses fresh cache files, so a rerun only tracks what is missing).
  std::vector<ClipInput> inputs;
  if (wants(options, "track") || wants(options, "motion")) {
    timer.begin();
    std::vector<capture::ClipJob> jobs;
    for (const auto& c : corpus.clips) jobs.push_back({c.id, c.video});
    capture::DatasetOptions track_options;
    track_options.cache_dir = tracks_dir;
    track_options.threads = options.threads;
    if (options.progress)
      track_options.progress = [&](size_t done, size_t total) { options.progress("track", done, total); };
    const capture::DatasetResult tracked = capture::track_clips(jobs, track_options);
    options.log(capture::format_summary(tracked.summary));
    report.tracked = tracked.summary.tracked;
    report.dropped = tracked.summary.dropped;
    report.failed = tracked.summary.failed;
    report.from_cache = tracked.summary.from_cache;
    for (size_t i = 0; i < tracked.clips.size(); ++i)
      if (tracked.clips[i].outcome == capture::ClipOutcome::kTracked)
        inputs.push_back({corpus.clips[i].id, tracked.clips[i].track, corpus.clips[i].words});
    save_track_log(make_track_log(corpus.clips.size(), corpus.errors, tracked.summary), work / "track_summary.txt");
    timer.end("track", false);
  }

  // Stage motion.
  if (wants(options, "motion")) {
    const fs::path basis_path = ModelDir{options.model_dir}.basis();
    const fs::path landmarks_path = ModelDir{options.model_dir}.landmarks();
    const fs::path alphas_path = work / "alphas.txt";
    timer.begin();
    std::vector<fs::path> track_files;
    for (const auto& c : inputs) track_files.push_back(capture::cache_path(tracks_dir, c.id));
    bool up_to_date = fresh({basis_path, landmarks_path, alphas_path, work / "motion_summary.txt"}, track_files);
    if (up_to_date) {
      // The same clips as now? (A different --limit changes the set.)
      std::set<std::string> have;
      for (const auto& a : load_alphas(alphas_path)) have.insert(a.id);
      std::set<std::string> want;
      for (const auto& c : inputs) want.insert(c.id);
      up_to_date = have == want;
    }
    if (up_to_date) {
      options.log("motion: outputs are up to date, skipped");
      report.skipped_stages.push_back("motion");
      const LandmarkModel model = load_landmark_model(landmarks_path);
      for (int k = 1; k <= model.modes.cols(); ++k) report.explained.push_back(model.explained(k));
    } else {
      if (inputs.empty()) throw Error("motion stage: no clip was tracked");
      const mesh::Mesh prototype = mesh::load_mesh(mesh::prototype_mesh_path());
      const MotionStageResult motion = run_motion_stage(inputs, prototype, options.modes);
      report.frames_used = motion.frames_used;
      for (int k = 1; k <= options.modes; ++k) report.explained.push_back(motion.landmarks.explained(k));
      motion::save_basis(motion.basis, basis_path);
      save_landmark_model(motion.landmarks, landmarks_path);
      // A rest offset is fitted to these modes (which may flip sign on retraining): the rest
      // stage writes a new one; until then there is none.
      if (fs::remove(ModelDir{options.model_dir}.rest_offset()))
        options.log("motion: removed rest_offset.txt (fitted to the previous modes)");
      std::vector<ClipAlphas> alphas;
      for (const auto& c : motion.clips) alphas.push_back({c.id, c.alphas});
      save_alphas(alphas, options.modes, alphas_path);
      save_motion_log(make_motion_log(motion), work / "motion_summary.txt");
      char line[160];
      std::snprintf(line, sizeof line, "motion: %zu clips, %zu frames; variance explained by 3 / 9 modes: %.1f%% / %.1f%%",
                    motion.clips.size(), motion.frames_used, 100.0 * motion.landmarks.explained(3),
                    100.0 * motion.landmarks.explained(options.modes));
      options.log(line);
    }
    timer.end("motion", up_to_date);
  }
  // Stage phones (the aligner reuses fresh cache files, so a rerun only aligns what is missing).
  const fs::path phones_dir = work / "phones";
  std::map<std::string, AlignedPhones> phones;
  if (wants(options, "phones")) {
    timer.begin();
    std::vector<PhoneJob> jobs;
    for (const auto& c : corpus.clips) {
      std::string transcript;
      for (const auto& w : capture::spoken_words(c.words)) transcript += (transcript.empty() ? "" : " ") + w;
      jobs.push_back({c.id, c.video, transcript});
    }
    PhoneStageOptions phone_options;
    phone_options.cache_dir = phones_dir;
    phone_options.threads = options.threads ? options.threads : 2;
    phone_options.log = options.log;
    if (options.progress)
      phone_options.progress = [&](size_t done, size_t total) { options.progress("phones", done, total); };
    PhoneStageResult aligned = align_phones(jobs, phone_options);
    for (size_t i = 0; i < jobs.size(); ++i)
      if (aligned.timings[i]) phones.emplace(jobs[i].id, std::move(*aligned.timings[i]));
    report.phones_aligned = aligned.aligned;
    report.phones_failed = aligned.failed;
    options.log("phones: " + std::to_string(aligned.aligned) + " clips aligned (" + std::to_string(aligned.from_cache) +
                " from the cache), " + std::to_string(aligned.failed) + " failed");
    timer.end("phones", false);
  }

  // Stage hmm.
  if (wants(options, "hmm")) {
    const fs::path alphas_path = work / "alphas.txt";
    const fs::path mono_path = ModelDir{options.model_dir}.monophones();
    const fs::path tied_path = ModelDir{options.model_dir}.tied();
    timer.begin();
    // Run without the phones stage: its cache from an earlier run, where there is one.
    if (!wants(options, "phones") && fs::is_directory(phones_dir))
      for (const auto& c : corpus.clips)
        if (const fs::path f = phones_dir / (c.id + ".phones"); fs::exists(f)) {
          try {
            phones.emplace(c.id, load_phone_file(f));
          } catch (const Error& e) {
            options.log(std::string("warning: ") + e.what() + "; clip left out of HMM training");
          }
        }
    std::vector<fs::path> hmm_inputs{alphas_path};
    for (const auto& [id, timing] : phones) hmm_inputs.push_back(phones_dir / (id + ".phones"));
    const fs::path corrections_path = ModelDir{options.model_dir}.boundary_corrections();
    std::vector<fs::path> hmm_outputs{mono_path, tied_path, work / "hmm_log.txt"};
    // Corrections are learned only from clips with phones; a table beside HMMs trained without it
    // would be applied to them by say/synth/eval, so it goes (and the HMMs are retrained).
    const bool correcting = options.boundary_corrections && !phones.empty();
    if (correcting) hmm_outputs.push_back(corrections_path);
    const bool stale_table = !correcting && fs::exists(corrections_path);
    const fs::path settings_path = work / "hmm_settings.txt";
    const std::string settings = hmm_settings(options);
    const bool up_to_date = !stale_table && same_settings(settings_path, settings) && fresh(hmm_outputs, hmm_inputs);
    if (up_to_date) {
      options.log("hmm: outputs are up to date, skipped");
      report.skipped_stages.push_back("hmm");
    } else {
      if (!fs::exists(alphas_path)) throw Error("hmm stage needs the motion stage's " + alphas_path.string());
      std::map<std::string, const capture::CorpusClip*> by_id;
      for (const auto& c : corpus.clips) by_id[c.id] = &c;
      std::vector<HmmClip> clips;
      std::set<std::string> vocabulary;
      for (auto& a : load_alphas(alphas_path)) {
        const auto it = by_id.find(a.id);
        if (it == by_id.end()) continue;  // a clip of an earlier, larger run
        for (const auto& w : capture::spoken_words(it->second->words)) vocabulary.insert(w);
        HmmClip clip{a.id, std::move(a.alphas), it->second->words, std::nullopt};
        if (const auto p = phones.find(a.id); p != phones.end()) clip.phones = p->second.timing;
        clips.push_back(std::move(clip));
      }
      if (stale_table) {
        fs::remove(corrections_path);
        options.log("hmm: removed " + corrections_path.string() + " (these HMMs are trained without boundary corrections)");
      }
      std::optional<speech::BoundaryCorrections> corrections;
      if (correcting) corrections = correct_boundaries(clips, phones, options.hmm, options.log);
      const speech::Lexicon lexicon =
          speech::Lexicon::load(speech::Lexicon::default_path(), {vocabulary.begin(), vocabulary.end()});
      HmmStageOptions hmm_options = options.hmm;
      hmm_options.threads = options.threads ? int(options.threads) : 2;
      const HmmStageResult hmm = run_hmm_stage(clips, lexicon, hmm_options, options.log);
      hmm::save_model_set(hmm.monophones, mono_path);
      hmm::save_model_set(hmm.tied, tied_path);
      if (fs::remove(ModelDir{options.model_dir}.rest_offset()))  // fitted to the old tied set
        options.log("hmm: removed rest_offset.txt (fitted to the previous HMMs)");
      // After the HMMs: an interrupted run never leaves a new table beside old models.
      if (corrections) {
        corrections->save(corrections_path);
        options.log("boundaries: " + corrections_path.string());
      }
      write_file_atomically(settings_path, [&](std::ostream& out) { out << settings; });
      save_hmm_log(make_hmm_log(hmm), work / "hmm_log.txt");
      report.dev_monophone_ll = hmm.dev_monophone_ll;
      report.dev_tied_ll = hmm.dev_tied_ll;
    }
    timer.end("hmm", up_to_date);
  }
  // Stage rest: the rest offset model from the training clips (rest_stage.h). Always rerun
  // (about a second in a release build): its inputs include the clip set and split, which no file date shows.
  if (wants(options, "rest")) {
    const ModelDir model{options.model_dir};
    const fs::path alphas_path = work / "alphas.txt";
    const fs::path corrections_path = model.boundary_corrections();
    timer.begin();
    for (const auto& f : {alphas_path, model.tied(), model.landmarks()})
      if (!fs::exists(f)) throw Error("rest stage needs " + f.string() + " (the motion and hmm stages)");
    const LandmarkModel landmarks = load_landmark_model(model.landmarks());
    const int modes = int(landmarks.modes.cols());
    const hmm::ModelSet tied = hmm::load_model_set(model.tied(), 3 * modes);
    std::optional<speech::BoundaryCorrections> corrections;
    if (fs::exists(corrections_path)) corrections = speech::BoundaryCorrections::load(corrections_path);
    std::set<std::string> known;
    for (const auto& c : corpus.clips) known.insert(c.id);
    // The hmm stage's clip order and split: the motion stage's clips that are in the corpus.
    std::vector<RestClip> clips;
    size_t index = 0;
    for (auto& a : load_alphas(alphas_path)) {
      if (!known.count(a.id)) continue;
      const bool dev = is_dev_clip(options.hmm, index++);
      const fs::path phone_file = phones_dir / (a.id + ".phones");
      const fs::path track_file = tracks_dir / (a.id + ".track");
      if (dev || !fs::exists(phone_file) || !fs::exists(track_file)) continue;
      try {
        AlignedPhones aligned = load_phone_file(phone_file);
        if (corrections && !aligned.words.empty()) corrections->apply(aligned.timing, aligned.words);
        const capture::ClipTrack track = capture::load_track(track_file);
        RestClip clip;
        clip.id = a.id;
        clip.alphas = std::move(a.alphas);
        clip.fps = track.fps;
        clip.phones = std::move(aligned.timing);
        clip.photo_frame = -1;
        for (int f = 0; f < track.frame_count(); ++f) {
          const bool usable = track.status[size_t(f)] != capture::FrameStatus::kLost;
          clip.usable.push_back(usable);
          if (usable && clip.photo_frame < 0) clip.photo_frame = f;
        }
        if (clip.photo_frame < 0) continue;
        clip.photo_shape = normalise_frame(frame_points(track, clip.photo_frame), landmarks.reference);
        clips.push_back(std::move(clip));
      } catch (const Error& e) {
        options.log(std::string("warning: rest: ") + a.id + " left out: " + e.what());
      }
    }
    RestStageResult rest = run_rest_stage(clips, tied, landmarks, options.log);
    if (rest.model) {
      rest.model->fitted_to = files_fingerprint(model.rest_offset_inputs());
      save_rest_offset(*rest.model, model.rest_offset());
    } else if (fs::remove(model.rest_offset())) {
      // Too few clips to fit (a video-only run has none with phones): none left from other models.
      options.log("rest: removed " + model.rest_offset().string() + " of earlier models");
    }
    timer.end("rest", false);
  }
  // Stage report: from the files the stages above left, so it also runs by itself.
  if (wants(options, "report")) {
    timer.begin();
    report.report_path = run_report_stage({options.model_dir, work, options.data_dir}, options.log).report;
    timer.end("report", false);
  }
  return report;
}

}  // namespace likeness::train
