// likeness plot: a motion track (likeness-motion) drawn over time as a PNG, the modes, the lip
// aperture they give and the phones, for checking a synthesis without rendering it.
#include <cstdio>
#include <memory>
#include <string>

#include "avatar/common/error.h"
#include "avatar/common/plot.h"
#include "avatar/synth/motion_track.h"
#include "avatar/synth/track_figure.h"
#include "avatar/train/lip_aperture.h"
#include "avatar/train/model_dir.h"
#include "avatar/train/model_files.h"
#include "kiosk/cli/commands.h"

namespace likeness::cli {

void add_plot_command(CLI::App& app) {
  struct Options {
    std::string track, model, output;
    int modes = 4;
  };
  auto options = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("plot", "Draw a motion track's modes, lip aperture and phones over time as a PNG");
  cmd->add_option("track", options->track, "Motion track (likeness-motion), e.g. from `likeness synth`")
      ->required()->check(CLI::ExistingFile);
  cmd->add_option("--model", options->model, "Model folder whose landmarks.txt gives the lip aperture; default: the "
                                              "committed GRID s1 models");
  cmd->add_option("--modes", options->modes, "How many modes to draw")->capture_default_str()->check(CLI::Range(0, 64));
  cmd->add_option("-o,--output", options->output, "Output PNG")->required();
  cmd->footer("Example: likeness synth --text \"Hello\" -o hello.motion && likeness plot hello.motion -o hello.png");
  cmd->callback([options] {
    const synth::MotionTrack track = synth::load_motion_track(options->track);
    const train::ModelDir dir{options->model.empty() ? train::default_model_dir() : std::filesystem::path(options->model)};
    const train::LandmarkModel landmarks = train::load_landmark_model(dir.landmarks());
    if (landmarks.modes.cols() != track.modes())
      throw Error(options->track + ": the track has " + std::to_string(track.modes()) + " modes but " +
                  dir.landmarks().string() + " has " + std::to_string(landmarks.modes.cols()));
    const std::vector<double> aperture = train::lip_aperture(landmarks, landmarks.reference, track.alphas);
    plot::save_png(synth::draw_track_figure(track, aperture, options->modes), options->output);
    std::printf("wrote %s (%d frames, %zu phones)\n", options->output.c_str(), track.frames(),
                track.timing.phones.size());
  });
}

}  // namespace likeness::cli
