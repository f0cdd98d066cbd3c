#pragma once
// `likeness eval`: synthesized motion against the real video, clip by clip.
//
// For each clip: the real video's 68-point track (dlib, cached per clip), normalised as training
// normalised it; the clip's phone timing (the timing source: the speech aligner on the clip's
// audio with the align file's words); the methods' alpha_t at the video's rate, each mapped back
// to the 68 points from the clip's first usable frame as rest shape; the measures of metrics.h
// against the real frames. Methods:
//   static     the rest shape, alpha = 0 throughout (what a photograph alone gives);
//   viseme     one target per phone at phone centres, linear in between (viseme_baseline.h);
//   monophone  MLPG from the monophone HMM set (hmm_monophone.txt);
//   full       MLPG from the tied-state triphone set (hmm_tied.txt);
//   oracle     (on request) the real track projected onto the modes: the motion model's ceiling.
// Nothing about one clip stops the run: a clip that cannot be read, tracked or aligned is
// skipped with its reason. Expected failures of the run itself (no data folder, no model file,
// no clip left to evaluate) throw likeness::Error.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "avatar/eval/clip_score.h"
#include "avatar/eval/eval_data.h"
#include "avatar/eval/timing_source.h"

namespace likeness::eval {

// The four methods of the contract, evaluated by default.
inline const std::vector<std::string>& all_methods() {
  static const std::vector<std::string> methods{"static", "viseme", "monophone", "full"};
  return methods;
}
// Plus a diagnostic on request: "oracle", the real track's own displacement from the rest
// projected onto the N modes. It needs no speech and is the ceiling of any method that drives
// this motion model: what it misses, the modes cannot express.
inline const std::vector<std::string>& known_methods() {
  static const std::vector<std::string> methods{"static", "viseme", "monophone", "full", "oracle"};
  return methods;
}

enum class Split { kAll, kDev, kTrain };

struct EvalOptions {
  std::filesystem::path data_dir;
  std::filesystem::path model_dir;  // landmarks.txt, hmm_monophone.txt, hmm_tied.txt
  std::filesystem::path work_dir;   // the track cache goes to WORK/tracks; empty: no cache
  std::vector<std::string> ids;     // only these clips (empty: all)
  // kDev: the clips the hmm stage held out: of the clips `likeness train` reads (sorted by id,
  // tracked and not dropped), every dev_every-th (hmm_stage.h); kTrain: the others. Needs every
  // clip's track first (from the cache when it is there).
  Split split = Split::kAll;
  int dev_every = 10;
  int limit = 0;         // the first N selected clips; 0 = all
  unsigned threads = 0;  // 0 = hardware concurrency
  std::vector<std::string> methods = all_methods();
  TimingSourceFactory timing;  // required
  std::string timing_name;     // what the report calls it ("aligner", "recognised", "corpus")
  // The aligner's MLLR speaker adaptation, for the report only (the timing source applies it).
  std::filesystem::path acoustic_adaptation;
  std::filesystem::path acoustic_model;  // empty: Debian's en-us (for the report only, too)
  std::filesystem::path boundary_corrections;  // the aligner's (for the report only); empty: none
  bool text_path = true;       // also time text -> eSpeak NG -> phones -> motion (text_rtf)
  bool series = false;         // keep per-frame apertures and the phone timing in the report
  // Undo the photograph's passing expression with MODEL/rest_offset.txt (train/rest_offset.h)
  // when the file is there (one fitted to other models than the folder's is an error); false
  // (`--rest photograph`): every method moves from the first frame exactly as tracked. Applies to
  // every method but oracle, static included: the avatar's face at rest is the corrected
  // photograph, whatever drives it, so the methods stay compared like for like. The offset was
  // fitted on the training split: on `--split train` or `all` it is scored on clips it saw.
  bool neutralise_rest = true;
  ScoreOptions score;
  std::function<void(const std::string&)> log = [](const std::string&) {};
  std::function<void(const std::string& stage, size_t done, size_t total)> progress;
};

struct ClipEval {
  std::string id;
  std::string transcript;
  int frames = 0;           // real track
  int synth_frames = 0;     // synthesized
  int rest_frame = 0;
  bool rest_neutralised = false;  // the rest offset was applied to this clip's methods
  int phones = 0, bilabial_segments = 0;
  std::map<std::string, MethodScore> methods;
  std::vector<double> word_boundary_errors_ms;  // |start| and |end| differences, per word
  // Timing by recognition (no transcript): the words heard, and their word-level edit distance
  // from the align file's words (word_errors.h).
  std::optional<std::string> recognised;
  int word_errors = 0, reference_words = 0;
  double audio_seconds = 0.0, speech_seconds = 0.0;  // the speech path: timing + full synthesis, wall
  double speech_cpu_seconds = 0.0;                    // the same in the worker thread's CPU time
  double text_audio_seconds = 0.0, text_seconds = 0.0;  // the text path, wall (eSpeak NG in a child process)
  double text_motion_cpu_seconds = 0.0;  // of which the motion synthesis, in thread CPU time
  std::vector<std::string> notes;
  std::vector<double> real_aperture;  // per frame, NaN where lost
  speech::PhoneTiming timing;         // the phones the methods were driven by
  std::map<std::string, Eigen::MatrixXd> alphas;  // per method, frames x N (kept with `series`)
};

struct MethodSummary {
  double mouth_rmse_iod = 0.0;    // pooled over all frames of all clips
  std::optional<double> aperture_r;       // mean over clips with a defined r
  std::optional<double> bilabial_closure; // share of all segments
  std::optional<double> aperture_lag_ms;  // median over clips
  int clips_with_r = 0, bilabial_segments = 0;
};

struct EvalSummary {
  std::map<std::string, MethodSummary> methods;
  std::optional<double> align_word_median_ms, align_word_p90_ms;
  // Seconds of audio per second of computation. speech_rtf by the worker thread's CPU time (one
  // core, as the target states it), speech_wall_rtf by wall time on the shared machine;
  // text_rtf by wall time (eSpeak NG runs in a child process), text_motion_rtf the motion
  // synthesis alone by thread CPU time.
  std::optional<double> speech_rtf, speech_wall_rtf, text_rtf, text_motion_rtf;
  double speech_audio_seconds = 0.0, speech_seconds = 0.0, speech_cpu_seconds = 0.0;
  double text_audio_seconds = 0.0, text_seconds = 0.0, text_motion_cpu_seconds = 0.0;
  int word_boundaries = 0;
  // Recognition's word errors over the clips' words (substitutions + deletions + insertions
  // over reference words), when the timing recognised the words. A clip whose recognition failed
  // (RecognitionFailed: skipped) counts every one of its words as an error.
  std::optional<double> word_error_rate;
  int recognised_clips = 0, recognition_failures = 0;
  int recognition_word_errors = 0, recognition_reference_words = 0;
};

struct EvalReport {
  std::vector<ClipEval> clips;        // evaluated, in id order
  std::vector<SkippedClip> skipped;   // with reasons, in id order
  EvalSummary summary;
  std::string timing_name;
  std::string rest;  // "photograph" or "neutralised" (the rest offset model was loaded)
  std::vector<std::string> methods;
  unsigned threads = 0;
  size_t tracked_from_cache = 0;
};

EvalReport run_eval(const EvalOptions& options);

// The summary of per-clip results (exposed for tests).
EvalSummary summarise(const std::vector<ClipEval>& clips, const std::vector<std::string>& methods);

}  // namespace likeness::eval
