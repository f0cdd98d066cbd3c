// likeness say: the avatar speaks. Text or a recording -> phones -> motion track -> rendered
// frames, written as an H.264 + AAC MP4 (and/or PNG frames), or played live in a window where
// the audio clock drives the animation.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "avatar/common/error.h"
#include "avatar/common/image_io.h"
#include "avatar/hmm/model_file.h"
#include "avatar/photo/avatar_package.h"
#include "avatar/synth/synthesize.h"
#include "avatar/train/model_dir.h"
#include "engine/context.h"
#include "kiosk/app/avatar_scene.h"
#include "kiosk/app/photo_avatar.h"
#include "kiosk/app/utterance.h"
#include "kiosk/cli/commands.h"
#include "kiosk/cli/utterance_options.h"
#include "kiosk/media/mp4_writer.h"
#include "kiosk/playback/live_playback.h"

namespace likeness::cli {
namespace {

namespace fs = std::filesystem;

struct SayOptions {
  app::UtteranceRequest speech;
  std::string avatar, model, output, png_dir, track, aa = "none";
  int fps = 30, crf = 20;
  uint32_t width = 0, height = 0, samples = 4, monitor = 0;
  bool window = false, fullscreen = false, mute = false;
  std::uint32_t seed = 1;
};

// The photo's shape at `height` lines when no size is given (even sides, for H.264).
void choose_size(const photo::Avatar& avatar, SayOptions& o) {
  const double aspect = double(avatar.frame.width) / double(avatar.frame.height);
  if (o.height == 0) o.height = o.width == 0 ? 720 : uint32_t(std::lround(o.width / aspect));
  if (o.width == 0) o.width = uint32_t(std::lround(o.height * aspect));
  o.width += o.width % 2;
  o.height += o.height % 2;
}

fs::path frame_path(const fs::path& dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", index);
  return dir / name;
}

}  // namespace

void add_say_command(CLI::App& app) {
  auto o = std::make_shared<SayOptions>();
  auto* cmd = app.add_subcommand("say", "Make the avatar speak: an MP4 (H.264 + AAC) and/or PNG frames");
  cmd->add_option("--avatar", o->avatar, "Avatar folder from `likeness build`")->required()->check(CLI::ExistingDirectory);
  add_utterance_options(*cmd, o->speech);
  cmd->add_option("-o,--output", o->output, "MP4 to write");
  cmd->add_option("--png-dir", o->png_dir, "Also write every frame as PNG into this folder (frame_00000.png, ...)");
  cmd->add_flag("--window", o->window, "Play it live in a window with sound (the audio clock drives the face)");
  cmd->add_flag("--fullscreen", o->fullscreen, "With --window: fullscreen, as a kiosk shows it");
  cmd->add_option("--monitor", o->monitor, "With --window: which monitor (0: primary)")->capture_default_str();
  cmd->add_flag("--mute", o->mute, "With --window: no sound (the wall clock drives the face)");
  cmd->add_option("--track", o->track, "Also write the motion track (likeness-motion) the frames were rendered from");
  cmd->add_option("--fps", o->fps, "Frame rate")->capture_default_str()->check(CLI::Range(1, 120));
  cmd->add_option("--width", o->width, "Output width (default: the photo's shape at --height)")->check(CLI::Range(16, 8192));
  cmd->add_option("--height", o->height, "Output height (default 720)")->check(CLI::Range(16, 8192));
  cmd->add_option("--samples", o->samples, "MSAA samples (1, 2, 4, 8)")->capture_default_str()->check(CLI::IsMember({1, 2, 4, 8}));
  cmd->add_option("--aa", o->aa, "Post-process anti-aliasing: none; fxaa (edges smoothed after rendering, inside "
                              "the face's rectangle; with --samples 1 an alternative to MSAA); fxaa-features "
                              "(the same over the eyes and mouth only: the photo avatar's edges, cheaper); "
                              "costs in docs/performance.md")
      ->capture_default_str()
      ->check(CLI::IsMember({"none", "fxaa", "fxaa-features"}));
  cmd->add_option("--crf", o->crf, "H.264 quality: 0 lossless .. 51; 18-23 look clean")->capture_default_str()
      ->check(CLI::Range(0, 51));
  cmd->add_option("--model", o->model, "Model folder; default: the committed GRID s1 models");
  cmd->add_option("--seed", o->seed, "Seed of the blinks and the gaze")->capture_default_str();
  cmd->footer("Example: likeness build -o astronaut && likeness say --avatar astronaut --text \"Welcome!\" -o welcome.mp4");
  cmd->callback([o] {
    if (o->output.empty() && o->png_dir.empty() && !o->window)
      throw Error("nowhere to put the result: give -o OUT.mp4, --png-dir DIR and/or --window");
    // eSpeak's worker first, while this process is small (app::start_text_speech says why).
    const std::optional<speech::EspeakSynthesizer> espeak = app::start_text_speech(o->speech);
    // Everything that can fail on bad files first, before the slow steps.
    const photo::Avatar avatar = photo::load_avatar(o->avatar);
    const train::ModelDir dir{o->model.empty() ? train::default_model_dir() : fs::path(o->model)};
    const hmm::ModelSet set = hmm::load_model_set(dir.tied());
    o->speech.boundary_corrections = dir.boundary_corrections_if_any().string();
    choose_size(avatar, *o);
    const app::Utterance said = app::make_utterance(o->speech, espeak ? &*espeak : nullptr);
    for (const auto& w : said.warnings) std::fprintf(stderr, "likeness: warning: %s\n", w.c_str());

    synth::SynthesisOptions synthesis;
    synthesis.fps = o->fps;
    synthesis.seed = o->seed;
    const synth::MotionTrack track = synth::synthesize_motion(set, said.timing, synthesis);

    app::AvatarView view;
    view.width = o->width;
    view.height = o->height;
    view.samples = o->samples;
    view.aa = o->aa == "fxaa"            ? engine::PostAntiAliasing::Fxaa
              : o->aa == "fxaa-features" ? engine::PostAntiAliasing::FxaaFeatures
                                         : engine::PostAntiAliasing::None;
    const app::AvatarAssets assets = app::assets_from_avatar(avatar);
    if (!o->track.empty()) synth::save_motion_track(track, o->track);
    if (!o->output.empty() || !o->png_dir.empty()) {
      engine::Context context;
      app::AvatarScene scene(context, assets, view);
      std::unique_ptr<media::Mp4Writer> video;
      if (!o->output.empty()) {
        video = std::make_unique<media::Mp4Writer>(o->output, media::Mp4Format{o->width, o->height, o->fps, o->crf,
                                                                               said.audio.sample_rate});
        video->add_audio(said.audio.samples);
      }
      if (!o->png_dir.empty()) fs::create_directories(o->png_dir);
      scene.render_track(track, [&](int index, RgbaImage&& frame) {
        if (video) video->add_frame(frame);
        if (!o->png_dir.empty()) save_png(frame, frame_path(o->png_dir, index));
      });
      if (video) video->finish();
      std::printf("wrote %s%s%s: %.2f s, %zu phones, %d frames at %d fps, %ux%u (%s)\n", o->output.c_str(),
                  o->output.empty() || o->png_dir.empty() ? "" : " and ", o->png_dir.c_str(), said.timing.duration,
                  said.timing.phones.size(), track.frames(), o->fps, o->width, o->height, context.info().name.c_str());
    }
    if (o->window) {
      playback::PlaybackOptions play;
      play.window.fullscreen = o->fullscreen;
      play.window.monitor = o->monitor;
      play.window.width = o->width;
      play.window.height = o->height;
      play.view = view;
      play.sound = !o->mute;
      const playback::PlaybackReport shown = playback::play_in_window(assets, track, said.audio, play);
      std::printf("played %.2f s in a window: %d frames shown, %d of the track's %d frames, %s clock\n", shown.seconds,
                  shown.frames_presented, shown.track_frames_shown, track.frames(),
                  shown.audio_clock ? "audio" : "wall");
    }
  });
}

}  // namespace likeness::cli
