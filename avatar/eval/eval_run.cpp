#include "avatar/eval/eval_run.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <set>
#include <thread>

#include "avatar/capture/dataset_tracker.h"
#include "avatar/common/error.h"
#include "avatar/eval/thread_cpu_clock.h"
#include "avatar/eval/viseme_baseline.h"
#include "avatar/eval/word_errors.h"
#include "avatar/hmm/model_file.h"
#include "avatar/speech/espeak_synthesizer.h"
#include "avatar/synth/synthesize.h"
#include "avatar/train/model_dir.h"
#include "avatar/train/model_files.h"
#include "avatar/train/rest_offset.h"

namespace likeness::eval {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Models {
  train::LandmarkModel landmarks;
  std::optional<hmm::ModelSet> monophones, tied;
  std::optional<VisemeTargets> visemes;
  std::optional<train::RestOffsetModel> rest_offset;
};

bool wants(const std::vector<std::string>& methods, const std::string& m) {
  return std::find(methods.begin(), methods.end(), m) != methods.end();
}

Models load_models(const EvalOptions& options) {
  Models models;
  const fs::path landmarks = options.model_dir / "landmarks.txt";
  models.landmarks = train::load_landmark_model(landmarks);
  const int modes = int(models.landmarks.modes.cols());
  // The HMMs model alpha, delta and delta-delta of the same N modes.
  const int dim = 3 * modes;
  if (wants(options.methods, "viseme") || wants(options.methods, "monophone"))
    models.monophones = hmm::load_model_set(options.model_dir / "hmm_monophone.txt", dim);
  if (wants(options.methods, "full") || options.text_path)
    models.tied = hmm::load_model_set(options.model_dir / "hmm_tied.txt", dim);
  if (wants(options.methods, "viseme")) models.visemes.emplace(*models.monophones, modes);
  const fs::path rest_offset = train::ModelDir{options.model_dir}.rest_offset();
  if (options.neutralise_rest && fs::exists(rest_offset)) {
    models.rest_offset = train::load_rest_offset(rest_offset);
    if (models.rest_offset->modes() != modes)
      throw Error(rest_offset.string() + ": " + std::to_string(models.rest_offset->modes()) + " modes, " +
                  landmarks.string() + " has " + std::to_string(modes));
    if (models.rest_offset->fitted_to != train::files_fingerprint(train::ModelDir{options.model_dir}.rest_offset_inputs()))
      throw Error(rest_offset.string() + " was fitted to other models than this folder's landmarks.txt, hmm_tied.txt "
                  "and boundary_corrections.txt: run `likeness train --stages rest` again, or evaluate with --rest photograph");
  }
  return models;
}

synth::SynthesisOptions synthesis_options(double fps) {
  synth::SynthesisOptions o;
  o.fps = fps;
  return o;
}

std::vector<Segment> bilabial_segments(const speech::PhoneTiming& timing) {
  std::vector<Segment> out;
  for (const auto& p : timing.phones)
    if (p.phone == "P" || p.phone == "B" || p.phone == "M") out.push_back({p.start, p.end});
  return out;
}

std::vector<double> word_boundary_errors(const EvalClip& clip, const std::vector<WordSpan>& aligned,
                                         std::vector<std::string>& notes) {
  std::vector<double> errors;
  if (aligned.empty()) return errors;
  std::vector<const capture::AlignedWord*> truth;
  for (const auto& w : clip.words)
    if (!w.is_silence()) truth.push_back(&w);
  if (truth.size() != aligned.size()) {
    notes.push_back("the aligner returned " + std::to_string(aligned.size()) + " words, the align file has " +
                    std::to_string(truth.size()) + ": word boundaries not compared");
    return errors;
  }
  for (size_t i = 0; i < truth.size(); ++i)
    if (aligned[i].word != truth[i]->word) {  // recognised: as many words, not the same ones
      notes.push_back("the words heard are not the align file's: word boundaries not compared");
      return errors;
    }
  for (size_t i = 0; i < truth.size(); ++i) {
    errors.push_back(1000.0 * std::abs(aligned[i].start - truth[i]->start_seconds()));
    errors.push_back(1000.0 * std::abs(aligned[i].end - truth[i]->end_seconds()));
  }
  return errors;
}

// The rest offset at the start of speech less its part along the inner-lip opening (the aperture
// is close to linear in the alphas: the lower lip's points minus the upper's along the face's
// down axis, over the IOD; the eye points that give the axis and the IOD move little with the
// modes). The photograph's lip gap is kept, so until the speech starts the lips close as far as
// without the offset (the settling, applied whole, then moves the opening too: rest_offset.h).
// With the opening neutralised too, the dev clips' full bilabial closure fell from 0.890 to
// 0.847 (mouth RMSE 0.0223 against 0.0239 with it kept; eighth session, docs/evaluation.md).
Eigen::VectorXd keep_lip_opening(const train::LandmarkModel& landmarks, const Eigen::Matrix2Xd& rest,
                                 Eigen::VectorXd offset) {
  const auto modes = offset.size();
  const double at_rest = inner_lip_aperture(rest);
  Eigen::VectorXd gradient(modes);
  for (Eigen::Index k = 0; k < modes; ++k)
    gradient[k] = inner_lip_aperture(train::landmarks_from_alphas(landmarks, rest, Eigen::VectorXd::Unit(modes, k))) -
                  at_rest;
  if (gradient.squaredNorm() > 0) offset -= gradient * (gradient.dot(offset) / gradient.squaredNorm());
  return offset;
}

// One clip, start to end; throws likeness::Error for a clip to skip.
ClipEval evaluate_clip(const EvalClip& clip, const capture::ClipTrack& track, const Models& models,
                       TimingSource& source, const speech::EspeakSynthesizer* text, const EvalOptions& options) {
  ClipEval out;
  out.id = clip.id;
  out.transcript = clip.transcript();
  const RealClip real = normalise_clip(track, models.landmarks.reference);
  out.frames = real.frames();
  out.rest_frame = real.rest_frame;
  if (real.rest_frame > 0)
    out.notes.push_back("frame 0 has no face; rest shape from frame " + std::to_string(real.rest_frame));

  ClipSpeech speech = source.timing(clip, real.frames() / real.fps);
  out.notes.insert(out.notes.end(), speech.warnings.begin(), speech.warnings.end());
  out.phones = int(speech.timing.phones.size());
  out.real_aperture = real.aperture;
  out.timing = speech.timing;
  out.word_boundary_errors_ms = word_boundary_errors(clip, speech.words, out.notes);
  if (speech.recognised) {
    const std::vector<std::string> reference = split_words(out.transcript), heard = split_words(*speech.recognised);
    out.recognised = speech.recognised;
    out.reference_words = int(reference.size());
    out.word_errors = word_edit_distance(reference, heard);
  }
  const std::vector<Segment> bilabials = bilabial_segments(speech.scoring_timing ? *speech.scoring_timing : speech.timing);
  out.bilabial_segments = int(bilabials.size());
  const int modes = int(models.landmarks.modes.cols());

  std::map<std::string, Eigen::MatrixXd> alphas;
  double full_seconds = 0.0, full_cpu_seconds = 0.0;
  for (const std::string& method : options.methods) {
    if (method == "static") {
      alphas[method] = Eigen::MatrixXd::Zero(real.frames(), modes);
    } else if (method == "oracle") {
      alphas[method] = project_onto_modes(real, models.landmarks);
    } else if (method == "viseme") {
      alphas[method] = viseme_trajectory(*models.visemes, speech.timing, real.fps, real.frames());
    } else {
      const hmm::ModelSet& set = method == "full" ? *models.tied : *models.monophones;
      const auto start = Clock::now();
      const double cpu_start = thread_cpu_seconds();
      alphas[method] = synth::synthesize_motion(set, speech.timing, synthesis_options(real.fps)).alphas;
      if (method == "full") full_seconds = seconds_since(start), full_cpu_seconds = thread_cpu_seconds() - cpu_start;
    }
  }
  if (models.rest_offset) {
    const auto predicted = train::predict_rest_offset(
        *models.rest_offset, train::photo_coordinates(models.landmarks, real.shapes[size_t(real.rest_frame)]));
    if (predicted) {
      // The photograph's lip gap starts the clip; the settling, lip opening included, follows the
      // speech (rest_offset.h). `static` stays the rest shape at the start: it never moves.
      const Eigen::VectorXd start = keep_lip_opening(models.landmarks, real.shapes[size_t(real.rest_frame)], predicted->offset);
      std::vector<double> settled;  // per frame, the same for every method
      for (const auto& [method, a] : alphas)
        for (Eigen::Index f = Eigen::Index(settled.size()); f < a.rows(); ++f)
          settled.push_back(train::settle_weight(speech.timing, double(f) / real.fps));
      for (auto& [method, a] : alphas) {
        if (method == "oracle") continue;
        const bool settles = method != "static";
        for (Eigen::Index f = 0; f < a.rows(); ++f)
          a.row(f) += (start + (settles ? settled[size_t(f)] : 0.0) * predicted->settle).transpose();
      }
      out.rest_neutralised = true;
    } else {
      out.notes.push_back("the first frame is outside the training photographs' range: rest left as tracked");
    }
  }
  for (const auto& [method, a] : alphas) {
    if (method == "monophone" || method == "full") out.synth_frames = int(a.rows());
    out.methods[method] = score_method(real, models.landmarks, a, bilabials, options.score);
  }
  if (options.series) out.alphas = alphas;
  if (out.synth_frames == 0) out.synth_frames = real.frames();
  if (std::abs(out.synth_frames - out.frames) > 1)
    out.notes.push_back("synthesized " + std::to_string(out.synth_frames) + " frames for a track of " +
                        std::to_string(out.frames) + "; the shorter length is compared");
  if (speech.audio_seconds > 0 && wants(options.methods, "full")) {
    out.audio_seconds = speech.audio_seconds;
    out.speech_seconds = speech.seconds + full_seconds;
    out.speech_cpu_seconds = speech.cpu_seconds + full_cpu_seconds;
  }

  if (text != nullptr) {
    // The text path as a kiosk runs it: text -> eSpeak NG (audio + phones) -> motion.
    const auto start = Clock::now();
    const speech::SynthesizedSpeech spoken = text->synthesize(out.transcript);
    if (!spoken.timing.phones.empty()) {
      const double cpu_start = thread_cpu_seconds();
      synth::synthesize_motion(*models.tied, spoken.timing, synthesis_options(real.fps));
      out.text_motion_cpu_seconds = thread_cpu_seconds() - cpu_start;
      out.text_seconds = seconds_since(start);
      out.text_audio_seconds = double(spoken.audio.size()) / spoken.sample_rate;
    }
  }
  return out;
}

std::vector<EvalClip> select_clips(const EvalOptions& options, const EvalFolder& folder,
                                   std::vector<SkippedClip>& skipped) {
  std::vector<EvalClip> clips = folder.clips;
  if (!options.ids.empty()) {
    std::set<std::string> wanted(options.ids.begin(), options.ids.end());
    std::set<std::string> present;
    std::vector<EvalClip> kept;
    for (auto& c : clips)
      if (wanted.contains(c.id)) present.insert(c.id), kept.push_back(std::move(c));
    for (const auto& id : wanted)
      if (!present.contains(id)) {
        const bool listed_bad = std::any_of(folder.skipped.begin(), folder.skipped.end(),
                                            [&](const SkippedClip& s) { return s.id == id; });
        if (!listed_bad) skipped.push_back({id, "not in the data folder"});
      }
    clips = std::move(kept);
  }
  return clips;
}

// The rate from the summary's counts (clips heard and clips whose recognition failed).
void set_word_error_rate(EvalSummary& s) {
  if (s.recognition_reference_words > 0)
    s.word_error_rate = double(s.recognition_word_errors) / s.recognition_reference_words;
}

}  // namespace

EvalSummary summarise(const std::vector<ClipEval>& clips, const std::vector<std::string>& methods) {
  EvalSummary s;
  for (const std::string& m : methods) {
    MethodSummary ms;
    double squared = 0.0, r_sum = 0.0;
    long points = 0;
    int closed = 0;
    std::vector<double> lags;
    for (const auto& c : clips) {
      const auto it = c.methods.find(m);
      if (it == c.methods.end()) continue;
      const MethodScore& score = it->second;
      squared += score.mouth_squared_sum;
      points += score.mouth_points;
      if (std::isfinite(score.aperture_r)) r_sum += score.aperture_r, ++ms.clips_with_r;
      if (score.lag_ms) lags.push_back(*score.lag_ms);
      ms.bilabial_segments += score.bilabial_segments;
      closed += score.bilabial_closed;
    }
    ms.mouth_rmse_iod = points > 0 ? std::sqrt(squared / double(points)) : std::nan("");
    if (ms.clips_with_r > 0) ms.aperture_r = r_sum / ms.clips_with_r;
    if (ms.bilabial_segments > 0) ms.bilabial_closure = double(closed) / ms.bilabial_segments;
    if (!lags.empty()) ms.aperture_lag_ms = median(lags);
    s.methods[m] = ms;
  }
  std::vector<double> boundaries;
  for (const auto& c : clips) {
    boundaries.insert(boundaries.end(), c.word_boundary_errors_ms.begin(), c.word_boundary_errors_ms.end());
    s.speech_audio_seconds += c.audio_seconds;
    s.speech_seconds += c.speech_seconds;
    s.speech_cpu_seconds += c.speech_cpu_seconds;
    s.text_motion_cpu_seconds += c.text_motion_cpu_seconds;
    s.text_audio_seconds += c.text_audio_seconds;
    s.text_seconds += c.text_seconds;
  }
  s.word_boundaries = int(boundaries.size());
  for (const auto& c : clips)
    if (c.recognised) {
      ++s.recognised_clips;
      s.recognition_reference_words += c.reference_words;
      s.recognition_word_errors += c.word_errors;
    }
  set_word_error_rate(s);
  if (!boundaries.empty()) {
    s.align_word_median_ms = median(boundaries);
    s.align_word_p90_ms = percentile(boundaries, 90.0);
  }
  if (s.speech_cpu_seconds > 0) s.speech_rtf = s.speech_audio_seconds / s.speech_cpu_seconds;
  if (s.speech_seconds > 0) s.speech_wall_rtf = s.speech_audio_seconds / s.speech_seconds;
  if (s.text_seconds > 0) s.text_rtf = s.text_audio_seconds / s.text_seconds;
  if (s.text_motion_cpu_seconds > 0) s.text_motion_rtf = s.text_audio_seconds / s.text_motion_cpu_seconds;
  return s;
}

EvalReport run_eval(const EvalOptions& options) {
  if (!options.timing) throw Error("eval: no timing source given");
  if (options.methods.empty()) throw Error("eval: no method to evaluate");
  for (const auto& m : options.methods)
    if (!wants(known_methods(), m))
      throw Error("eval: unknown method '" + m + "' (static, viseme, monophone, full, oracle)");
  if (options.split != Split::kAll && options.dev_every < 2) throw Error("eval: dev_every must be at least 2");
  EvalReport report;
  report.timing_name = options.timing_name;
  report.methods = options.methods;
  const EvalFolder folder = list_eval_folder(options.data_dir);
  report.skipped = folder.skipped;
  for (const auto& s : folder.skipped) options.log("skipped " + s.id + ": " + s.reason);
  std::vector<EvalClip> clips = select_clips(options, folder, report.skipped);
  if (options.split == Split::kAll && options.limit > 0 && clips.size() > size_t(options.limit))
    clips.resize(size_t(options.limit));
  if (clips.empty())
    throw Error("no clip to evaluate in '" + options.data_dir.string() + "'" +
                (folder.clips.empty() ? std::string(" (it holds no pair of video/<id>.mp4 and align/<id>.align)")
                                      : std::string(" (none matches the selection)")));
  // After the folder (a wrong folder fails at once), before tracking (a wrong model folder
  // does not wait for it).
  const Models models = load_models(options);
  report.rest = models.rest_offset ? "neutralised" : "photograph";

  // Tracks (from the cache where it is fresh).
  std::vector<capture::ClipJob> jobs;
  for (const auto& c : clips) jobs.push_back({c.id, c.video});
  capture::DatasetOptions track_options;
  if (!options.work_dir.empty()) track_options.cache_dir = options.work_dir / "tracks";
  track_options.threads = options.threads;
  if (options.progress) track_options.progress = [&](size_t d, size_t t) { options.progress("track", d, t); };
  capture::DatasetResult tracked = capture::track_clips(jobs, track_options);
  report.tracked_from_cache = tracked.summary.from_cache;
  options.log(capture::format_summary(tracked.summary));

  // Usable tracks; then the split, counted as the hmm stage counted (clips training reads).
  std::vector<size_t> usable;
  for (size_t i = 0; i < clips.size(); ++i) {
    const auto& r = tracked.clips[i];
    if (r.outcome == capture::ClipOutcome::kTracked) usable.push_back(i);
    else report.skipped.push_back({clips[i].id, std::string("tracking ") + capture::to_string(r.outcome) + ": " + r.reason});
  }
  std::vector<size_t> chosen;
  if (options.split == Split::kAll) {
    chosen = usable;
  } else {
    int index = 0;
    for (size_t i : usable) {
      if (!clips[i].grid_sentence) continue;  // training does not read it, so it is in no split
      const bool dev = index % options.dev_every == options.dev_every - 1;
      ++index;
      if (dev == (options.split == Split::kDev)) chosen.push_back(i);
    }
    if (options.limit > 0 && chosen.size() > size_t(options.limit)) chosen.resize(size_t(options.limit));
  }

  // The clips, on worker threads, each with its own timing source.
  const unsigned threads = std::max(1u, std::min<unsigned>(options.threads ? options.threads
                                                                           : std::thread::hardware_concurrency(),
                                                          unsigned(std::max<size_t>(chosen.size(), 1))));
  report.threads = threads;
  std::optional<speech::EspeakSynthesizer> text;
  // One worker process per thread, so that text_rtf never counts a wait for a worker.
  if (options.text_path) text.emplace(speech::EspeakOptions{.max_workers = int(threads)});
  // One timing source per thread, made here so that a source that cannot start (a missing
  // acoustic model) stops the run with its message before any work.
  std::vector<std::unique_ptr<TimingSource>> sources;
  for (unsigned t = 0; t < threads; ++t) {
    try {
      sources.push_back(options.timing());
    } catch (const Error& e) {
      throw Error(std::string("eval: the timing source could not start: ") + e.what());
    }
  }
  std::vector<std::optional<ClipEval>> results(chosen.size());
  std::vector<std::string> failures(chosen.size());
  std::vector<char> unheard(chosen.size(), 0);  // RecognitionFailed: every word missed
  std::atomic<size_t> next{0}, done{0};
  const auto worker = [&](TimingSource& source) {
    for (size_t k; (k = next++) < chosen.size();) {
      const size_t i = chosen[k];
      try {
        results[k] = evaluate_clip(clips[i], tracked.clips[i].track, models, source, text ? &*text : nullptr, options);
      } catch (const RecognitionFailed& e) {
        failures[k] = e.what();
        unheard[k] = 1;
      } catch (const std::exception& e) {
        failures[k] = e.what();
      }
      ++done;
    }
  };
  if (options.progress) options.progress("eval", 0, chosen.size());
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker, std::ref(*sources[t]));
  // Progress from this thread, so the caller's callback needs no lock.
  for (size_t seen = 0; seen < chosen.size();) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const size_t now = done.load();
    if (now != seen && options.progress) options.progress("eval", now, chosen.size());
    seen = now;
  }
  for (auto& t : pool) t.join();

  for (size_t k = 0; k < chosen.size(); ++k) {
    if (results[k]) report.clips.push_back(std::move(*results[k]));
    else {
      report.skipped.push_back({clips[chosen[k]].id, failures[k]});
      options.log("skipped " + clips[chosen[k]].id + ": " + failures[k]);
    }
  }
  std::sort(report.skipped.begin(), report.skipped.end(),
            [](const SkippedClip& a, const SkippedClip& b) { return a.id < b.id; });
  report.summary = summarise(report.clips, options.methods);
  EvalSummary& s = report.summary;
  for (size_t k = 0; k < chosen.size(); ++k)
    if (unheard[k]) {
      const int words = int(split_words(clips[chosen[k]].transcript()).size());
      ++s.recognition_failures;
      s.recognition_reference_words += words;
      s.recognition_word_errors += words;
    }
  set_word_error_rate(s);
  return report;
}

}  // namespace likeness::eval
