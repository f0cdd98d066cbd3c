// likeness train: learns the motion model (and, stage by stage, the HMMs) from GRID clips.
#include <cstdio>
#include <unistd.h>

#include "avatar/train/pipeline.h"
#include "kiosk/cli/commands.h"

namespace likeness::cli {

void add_train_command(CLI::App& app) {
  auto options = std::make_shared<train::TrainOptions>();
  auto state_alignment = std::make_shared<std::string>("uniform");  // -> options->hmm.uniform_states
  auto* cmd = app.add_subcommand("train", "Learn the motion model from motion-capture clips (GRID layout)");
  cmd->add_option("--data", options->data_dir, "Folder with video/<id>.mp4 and align/<id>.align")
      ->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", options->model_dir, "Model folder to write")->required();
  cmd->add_option("--work", options->work_dir, "Cache folder (tracks, alphas); default OUT/work");
  cmd->add_option("--limit", options->limit, "Train on the first N clips (quick checks, CI)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--modes", options->modes, "Number of motion modes N")->capture_default_str()->check(CLI::Range(1, 16));
  cmd->add_option("--threads", options->threads, "Worker threads for tracking (0: all cores)");
  cmd->add_option("--stages", options->stages, "Stages to run, in order")->delimiter(',')->capture_default_str()
      ->check(CLI::IsMember({"track", "motion", "phones", "hmm", "rest", "report"}));
  cmd->add_option("--tree-min-gain", options->hmm.tree_min_gain,
                  "Tree clustering: least log-likelihood gain of a split, per video frame (docs/training.md)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--tree-min-occupancy", options->hmm.tree_min_occupancy,
                  "Tree clustering: least video frames per tied state")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--phone-states", options->hmm.segment_states,
                  "Emitting states per phone model (training on acoustic phone segments)")
      ->capture_default_str()->check(CLI::Range(1, 8));
  cmd->add_option("--context-width", options->hmm.context_width,
                  "Neighbours per side the context-dependent models see: 1 triphones, 2 quinphones")
      ->capture_default_str()->check(CLI::Range(1, 2));
  cmd->add_option("--upsample", options->hmm.upsample,
                  "Video frames (25 fps) upsampled by this factor for the HMMs (4: 100 fps)")
      ->capture_default_str()->check(CLI::Range(1, 16));
  cmd->add_option("--silence-states", options->hmm.silence_states,
                  "Emitting states of the SIL model (training on acoustic phone segments)")
      ->capture_default_str()->check(CLI::Range(1, 12));
  cmd->add_option("--state-alignment", *state_alignment,
                  "Segmented training: each phone's states at equal fractions of its segment (uniform) or aligned by Baum-Welch")
      ->capture_default_str()->check(CLI::IsMember({"uniform", "baum-welch"}));
  cmd->add_flag("!--no-boundary-corrections", options->boundary_corrections,
               "Train on the aligner's phones as they are: no word-boundary corrections learned or written");
  cmd->footer("Example: likeness train --data ../shared/data/grid-s1 --out models/grid-s1 --limit 50");
  cmd->callback([options, state_alignment] {
    options->log = [](const std::string& line) { std::fprintf(stderr, "[train] %s\n", line.c_str()); };
    const bool tty = ::isatty(2);
    options->progress = [tty](const std::string& stage, size_t done, size_t total) {
      if (total == 0) return;
      if (tty) {
        const int width = 40, filled = int(width * done / total);
        std::fprintf(stderr, "\r[%s] [%.*s%*s] %zu/%zu", stage.c_str(), filled,
                     "########################################", width - filled, "", done, total);
        if (done == total) std::fprintf(stderr, "\n");
      } else if (done == total || (done * 10 / total) != ((done - 1) * 10 / total)) {
        std::fprintf(stderr, "[%s] %zu/%zu\n", stage.c_str(), done, total);
      }
    };
    options->hmm.uniform_states = *state_alignment == "uniform";
    const train::TrainReport report = train::run_training(*options);
    std::printf("trained: %zu clips listed, %zu tracked, %zu dropped, %zu failed\n", report.clips_listed,
                report.tracked, report.dropped, report.failed);
  });
}

}  // namespace likeness::cli
