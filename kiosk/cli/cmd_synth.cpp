// likeness synth: text (eSpeak NG) or recorded speech (PocketSphinx alignment) to a motion track,
// with the phone timing as HTK labels / Praat TextGrid and the speech as WAV on request.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "avatar/audio/audio_file.h"
#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/hmm/model_file.h"
#include "avatar/speech/espeak_synthesizer.h"
#include "avatar/speech/phone_export.h"
#include "avatar/speech/speech_aligner.h"
#include "avatar/synth/synthesize.h"
#include "avatar/train/model_dir.h"
#include "kiosk/cli/commands.h"

namespace likeness::cli {
namespace {

struct SynthOptions {
  std::string text, text_file, audio, transcript, model, set = "full", output, wav, lab, textgrid;
  std::string voice = "en-us";
  int rate = 175;
  double fps = 30.0;
  std::uint32_t seed = 1;
};

struct Speech {
  audio::Audio audio;
  speech::PhoneTiming timing;
  std::vector<std::string> warnings;
};

Speech speech_from_text(const SynthOptions& o) {
  const std::string text = o.text_file.empty() ? o.text : read_file(o.text_file);
  speech::EspeakOptions espeak;
  espeak.voice = o.voice;
  espeak.words_per_minute = o.rate;
  const speech::SynthesizedSpeech said = speech::EspeakSynthesizer(espeak).synthesize(text);
  if (said.timing.phones.empty()) throw Error("the text has nothing to say (it is empty or only spaces)");
  return {{said.audio, said.sample_rate}, said.timing, said.warnings};
}

Speech speech_from_audio(const SynthOptions& o) {
  audio::Audio recorded = audio::load_audio(o.audio, 16000);
  const speech::SpeechAligner aligner;
  speech::SpeechAlignment aligned = aligner.align(recorded, o.transcript);
  return {std::move(recorded), std::move(aligned.timing), std::move(aligned.warnings)};
}

}  // namespace

void add_synth_command(CLI::App& app) {
  auto o = std::make_shared<SynthOptions>();
  auto* cmd = app.add_subcommand("synth", "Synthesize facial motion from text or recorded speech (a motion track)");
  auto* text = cmd->add_option("--text", o->text, "Text to speak (UTF-8), through eSpeak NG");
  auto* text_file = cmd->add_option("--text-file", o->text_file, "Read the text from a file")->check(CLI::ExistingFile);
  auto* audio = cmd->add_option("--audio", o->audio, "Recorded speech (WAV, FLAC, MP4, MKV, ...)")->check(CLI::ExistingFile);
  cmd->add_option("--transcript", o->transcript, "What the recording says; without it the speech is recognised first")
      ->needs(audio);
  text->excludes(text_file)->excludes(audio);
  text_file->excludes(audio);
  cmd->add_option("--model", o->model, "Model folder (likeness train's output); default: the committed GRID s1 models");
  cmd->add_option("--set", o->set, "HMM set: full (tied-state triphones) or monophone")->capture_default_str()
      ->check(CLI::IsMember({"full", "monophone"}));
  cmd->add_option("--fps", o->fps, "Output frame rate")->capture_default_str()->check(CLI::Range(1.0, 240.0));
  cmd->add_option("--seed", o->seed, "Seed of the blinks and the gaze")->capture_default_str();
  cmd->add_option("--voice", o->voice, "eSpeak NG voice (text only)")->capture_default_str();
  cmd->add_option("--rate", o->rate, "eSpeak NG words per minute (text only)")->capture_default_str()
      ->check(CLI::Range(80, 450));
  cmd->add_option("-o,--output", o->output, "Motion track to write (likeness-motion)")->required();
  cmd->add_option("--wav", o->wav, "Also write the speech as 16-bit WAV");
  cmd->add_option("--lab", o->lab, "Also write the phone timing as HTK labels");
  cmd->add_option("--textgrid", o->textgrid, "Also write the phone timing as a Praat TextGrid");
  cmd->footer("Examples:\n  likeness synth --text \"Welcome to the museum.\" -o welcome.motion --wav welcome.wav\n"
              "  likeness synth --audio talk.flac --transcript \"bin blue at f two now\" -o talk.motion --lab talk.lab");
  cmd->callback([o] {
    if (o->text.empty() && o->text_file.empty() && o->audio.empty())
      throw Error("nothing to synthesize: give --text, --text-file or --audio");
    // Load the model before the (slower) speech step, so a bad model folder fails first.
    const train::ModelDir dir{o->model.empty() ? train::default_model_dir() : std::filesystem::path(o->model)};
    const hmm::ModelSet set = hmm::load_model_set(o->set == "full" ? dir.tied() : dir.monophones());
    const Speech said = o->audio.empty() ? speech_from_text(*o) : speech_from_audio(*o);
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
