// likeness eval: synthesized motion against the real video of the same sentence, per clip and
// summarised, into a JSON file (avatar/eval/eval_json.h; method and figures: docs/evaluation.md).
#include <cstdio>
#include <unistd.h>

#include "avatar/common/error.h"
#include "avatar/eval/aligner_timing.h"
#include "avatar/eval/eval_json.h"
#include "avatar/eval/eval_run.h"
#include "avatar/train/model_dir.h"
#include "kiosk/cli/commands.h"

namespace likeness::cli {
namespace {

struct EvalCli {
  eval::EvalOptions options;
  std::filesystem::path json;
  std::filesystem::path ids_file;
  std::string split = "all";
  std::string timing = "aligner";
  std::string rest = "neutralised";
  std::filesystem::path acoustic_adaptation;
  std::filesystem::path acoustic_model;
  bool no_text = false;
  bool no_boundary_corrections = false;
};

std::string figure(const std::optional<double>& v, const char* format) {
  if (!v) return "-";
  char text[32];
  std::snprintf(text, sizeof text, format, *v);
  return text;
}

void print_summary(const eval::EvalReport& report) {
  const auto& s = report.summary;
  size_t neutralised = 0;
  for (const auto& c : report.clips) neutralised += c.rest_neutralised ? 1 : 0;
  std::printf("evaluated %zu clips (%zu skipped), timing: %s, rest: %s (%zu of the clips neutralised)\n",
              report.clips.size(), report.skipped.size(), report.timing_name.c_str(), report.rest.c_str(), neutralised);
  std::printf("%-10s %15s %11s %17s %16s\n", "method", "mouth_rmse_iod", "aperture_r", "bilabial_closure",
              "aperture_lag_ms");
  for (const auto& name : report.methods) {
    const auto it = s.methods.find(name);
    if (it == s.methods.end()) continue;
    const auto& m = it->second;
    std::printf("%-10s %15s %11s %17s %16s\n", name.c_str(), figure(m.mouth_rmse_iod, "%.4f").c_str(),
                figure(m.aperture_r, "%.3f").c_str(), figure(m.bilabial_closure, "%.3f").c_str(),
                figure(m.aperture_lag_ms, "%.1f").c_str());
  }
  std::printf("word boundaries: median %s ms, p90 %s ms\n", figure(s.align_word_median_ms, "%.1f").c_str(),
              figure(s.align_word_p90_ms, "%.1f").c_str());
  if (s.recognised_clips + s.recognition_failures > 0)
    std::printf("recognition without the transcript: word error rate %s over %d clips (%d of them heard nothing that aligned)\n",
                figure(s.word_error_rate, "%.3f").c_str(), s.recognised_clips + s.recognition_failures,
                s.recognition_failures);
  std::printf("speed (x real time): speech %s on one core (%s by wall time), text %s (its motion synthesis %s on one core)\n",
              figure(s.speech_rtf, "%.1f").c_str(), figure(s.speech_wall_rtf, "%.1f").c_str(),
              figure(s.text_rtf, "%.1f").c_str(), figure(s.text_motion_rtf, "%.0f").c_str());
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto cli = std::make_shared<EvalCli>();
  auto& o = cli->options;
  auto* cmd = app.add_subcommand("eval", "Compare synthesized motion with the real video (GRID layout), per clip, as JSON");
  cmd->add_option("--data", o.data_dir, "Folder with video/<id>.mp4 and align/<id>.align")->required();
  cmd->add_option("--model", o.model_dir, "Model folder: landmarks.txt, hmm_monophone.txt, hmm_tied.txt")->required();
  cmd->add_option("--json", cli->json, "Result file to write (per-clip results and a summary)")->required();
  cmd->add_option("--work", o.work_dir, "Track cache folder (WORK/tracks/<id>.track); default: eval-work beside the JSON");
  cmd->add_option("--limit", o.limit, "Evaluate the first N selected clips")->check(CLI::NonNegativeNumber);
  cmd->add_option("--ids", cli->ids_file, "Only the clips listed in FILE (one id a line, or an hmm_log.txt's dev_clip lines)");
  cmd->add_option("--split", cli->split, "all, or the hmm stage's dev / train split (every 10th tracked clip by id)")
      ->capture_default_str()->check(CLI::IsMember({"all", "dev", "train"}));
  cmd->add_option("--methods", o.methods, "Methods to compare")->delimiter(',')->capture_default_str()
      ->check(CLI::IsMember(eval::known_methods()));
  cmd->add_option("--timing", cli->timing,
                  "Phone timing: aligner (the speech path: audio + transcript through PocketSphinx), recognised "
                  "(the speech path without the transcript: words recognised first, then aligned; the align "
                  "file's words score the recognition) or corpus (align-file word times, phones split evenly; "
                  "a diagnostic)")
      ->capture_default_str()->check(CLI::IsMember({"aligner", "recognised", "corpus"}));
  // An explicit option, not picked up from the model folder: eval is the measurement of what
  // the adaptation changes, so the baseline and the adapted run must differ only by this flag.
  cmd->add_option("--acoustic-adaptation", cli->acoustic_adaptation,
                  "MLLR transform of PocketSphinx's acoustic model for the aligner (e.g. "
                  "avatar/models/grid-s1/acoustic.mllr; docs/evaluation.md)");
  cmd->add_option("--acoustic-model", cli->acoustic_model,
                  "PocketSphinx acoustic model folder for the aligner (default: Debian's en-us; e.g. a MAP-adapted copy)");
  cmd->add_option("--threads", o.threads, "Worker threads (0: all cores)");
  cmd->add_flag("--no-text", cli->no_text, "Skip timing the text path (text_rtf)");
  // Picked up from the model folder, unlike the adaptation: its HMMs were trained on the
  // corrected phones, so synthesis must see boundaries placed the same way.
  cmd->add_flag("--no-boundary-corrections", cli->no_boundary_corrections,
                "Ignore the model folder's boundary_corrections.txt (the aligner's word boundaries as decoded)");
  cmd->add_option("--rest", cli->rest,
                  "neutralised: undo the first frame's passing expression with the model folder's rest_offset.txt "
                  "(trained on the same speaker; docs/evaluation.md); photograph: move from the first frame as tracked")
      ->capture_default_str()->check(CLI::IsMember({"neutralised", "photograph"}));
  cmd->add_flag("--series", o.series, "Also write per-frame inner-lip apertures and each clip's phone timing");
  cmd->footer("Example: likeness eval --data ../shared/data/grid-s1 --model avatar/models/grid-s1 --split dev "
              "--json out/eval-dev.json");
  cmd->callback([cli] {
    auto& options = cli->options;
    // Before any work: a run of the dev split takes minutes, and the file is written last.
    const std::filesystem::path json_dir = cli->json.parent_path().empty() ? "." : cli->json.parent_path();
    if (!std::filesystem::is_directory(json_dir))
      throw Error("cannot write '" + cli->json.string() + "': folder '" + json_dir.string() + "' does not exist");
    if (!cli->ids_file.empty()) options.ids = eval::load_id_list(cli->ids_file);
    options.split = cli->split == "dev" ? eval::Split::kDev : cli->split == "train" ? eval::Split::kTrain : eval::Split::kAll;
    if (options.work_dir.empty()) options.work_dir = json_dir / "eval-work";
    options.text_path = !cli->no_text;
    options.neutralise_rest = cli->rest == "neutralised";
    options.timing_name = cli->timing;
    const bool uses_aligner = cli->timing != "corpus";
    if ((!cli->acoustic_adaptation.empty() || !cli->acoustic_model.empty()) && !uses_aligner)
      throw Error("--acoustic-adaptation and --acoustic-model change the aligner: they need --timing aligner or recognised");
    speech::AlignerOptions aligner;
    aligner.acoustic_mllr = cli->acoustic_adaptation;
    if (!cli->acoustic_model.empty()) aligner.acoustic_model = cli->acoustic_model;
    if (const auto corrections = train::ModelDir{options.model_dir}.boundary_corrections();
        !cli->no_boundary_corrections && uses_aligner && std::filesystem::exists(corrections))
      aligner.boundary_corrections = corrections;
    options.boundary_corrections = aligner.boundary_corrections;
    options.acoustic_adaptation = cli->acoustic_adaptation;
    options.acoustic_model = cli->acoustic_model;
    // A first aligner here, before the run: a bad transform fails at once, not after the tracks.
    if (!aligner.acoustic_mllr.empty() || !cli->acoustic_model.empty() || !aligner.boundary_corrections.empty())
      speech::SpeechAligner check(aligner);
    options.timing = uses_aligner ? eval::aligner_timing_factory(aligner, cli->timing == "recognised")
                                  : eval::corpus_timing_factory();
    options.log = [](const std::string& line) { std::fprintf(stderr, "[eval] %s\n", line.c_str()); };
    const bool tty = ::isatty(2);
    options.progress = [tty](const std::string& stage, size_t done, size_t total) {
      if (total == 0) return;
      if (tty) {
        std::fprintf(stderr, "\r[%s] %zu/%zu", stage.c_str(), done, total);
        if (done == total) std::fprintf(stderr, "\n");
      } else if (done == total || (done * 10 / total) != ((done - 1) * 10 / total)) {
        std::fprintf(stderr, "[%s] %zu/%zu\n", stage.c_str(), done, total);
      }
    };
    const eval::EvalReport report = eval::run_eval(options);
    eval::save_report(eval::report_json(report, options), cli->json);
    print_summary(report);
    std::printf("wrote %s\n", cli->json.string().c_str());
  });
}

}  // namespace likeness::cli
