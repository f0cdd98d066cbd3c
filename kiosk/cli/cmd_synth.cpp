// likeness synth: text (eSpeak NG) or recorded speech (PocketSphinx alignment) to a motion track,
// with the phone timing as HTK labels / Praat TextGrid and the speech as WAV on request.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "avatar/audio/audio_file.h"
#include "avatar/common/error.h"
#include "avatar/hmm/model_file.h"
#include "avatar/speech/phone_export.h"
#include "avatar/synth/synthesize.h"
#include "avatar/train/model_dir.h"
#include "kiosk/app/utterance.h"
#include "kiosk/cli/commands.h"
#include "kiosk/cli/utterance_options.h"

namespace likeness::cli {
namespace {

struct SynthOptions {
  app::UtteranceRequest speech;
  std::string model, set = "full", output, wav, lab, textgrid;
  double fps = 30.0;
  std::uint32_t seed = 1;
};

}  // namespace

void add_synth_command(CLI::App& app) {
  auto o = std::make_shared<SynthOptions>();
  auto* cmd = app.add_subcommand("synth", "Synthesize facial motion from text or recorded speech (a motion track)");
  add_utterance_options(*cmd, o->speech);
  cmd->add_option("--model", o->model, "Model folder (likeness train's output); default: the committed GRID s1 models");
  cmd->add_option("--set", o->set, "HMM set: full (tied-state triphones) or monophone")->capture_default_str()
      ->check(CLI::IsMember({"full", "monophone"}));
  cmd->add_option("--fps", o->fps, "Output frame rate")->capture_default_str()->check(CLI::Range(1.0, 240.0));
  cmd->add_option("--seed", o->seed, "Seed of the blinks and the gaze")->capture_default_str();
  cmd->add_option("-o,--output", o->output, "Motion track to write (likeness-motion)")->required();
  cmd->add_option("--wav", o->wav, "Also write the speech as 16-bit WAV");
  cmd->add_option("--lab", o->lab, "Also write the phone timing as HTK labels");
  cmd->add_option("--textgrid", o->textgrid, "Also write the phone timing as a Praat TextGrid");
  cmd->footer("Examples:\n  likeness synth --text \"Welcome to the museum.\" -o welcome.motion --wav welcome.wav\n"
              "  likeness synth --audio talk.flac --transcript \"bin blue at f two now\" -o talk.motion --lab talk.lab");
  cmd->callback([o] {
    // eSpeak's worker first, while this process is small (app::start_text_speech says why).
    const std::optional<speech::EspeakSynthesizer> espeak = app::start_text_speech(o->speech);
    // The model before the (slower) speech step, so a bad model folder fails first.
    const train::ModelDir dir{o->model.empty() ? train::default_model_dir() : std::filesystem::path(o->model)};
    const hmm::ModelSet set = hmm::load_model_set(o->set == "full" ? dir.tied() : dir.monophones());
    o->speech.boundary_corrections = dir.boundary_corrections_if_any().string();
    const app::Utterance said = app::make_utterance(o->speech, espeak ? &*espeak : nullptr);
    for (const auto& w : said.warnings) std::fprintf(stderr, "likeness: warning: %s\n", w.c_str());

    synth::SynthesisOptions options;
    options.fps = o->fps;
    options.seed = o->seed;
    const synth::MotionTrack track = synth::synthesize_motion(set, said.timing, options);
    synth::save_motion_track(track, o->output);
    if (!o->wav.empty()) audio::save_wav(said.audio, o->wav);
    if (!o->lab.empty()) speech::write_htk_labels(o->lab, said.timing);
    if (!o->textgrid.empty()) speech::write_praat_textgrid(o->textgrid, said.timing);
    std::printf("wrote %s: %.2f s, %zu phones, %d frames at %g fps\n", o->output.c_str(), said.timing.duration,
                said.timing.phones.size(), track.frames(), track.fps);
  });
}

}  // namespace likeness::cli
