// likeness project: the avatar projected onto the engraved glass face. The animated face is
// drawn in face space and sampled through the calibration's warp map into the projector's
// image (kiosk/app/face_space_projection.h); frames go to PNGs and/or a window on the projector's
// monitor (fullscreen there: the warp's pixels are the projector's pixels). What the face says
// comes from a motion track, or from --text / --audio, synthesized here and spoken in the window
// with the audio clock driving the frames (kiosk/playback/clocked_playback.h, as `say --window`).
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "avatar/common/error.h"
#include "avatar/common/image_io.h"
#include "avatar/hmm/model_file.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/avatar_package.h"
#include "avatar/synth/motion_track.h"
#include "avatar/synth/synthesize.h"
#include "avatar/train/model_dir.h"
#include "calib/calibration_file.h"
#include "calib/surface.h"
#include "calib/warp_map.h"
#include "engine/context.h"
#include "kiosk/app/face_space_projection.h"
#include "kiosk/app/photo_avatar.h"
#include "kiosk/app/prototype_avatar.h"
#include "kiosk/app/utterance.h"
#include "kiosk/cli/commands.h"
#include "kiosk/cli/utterance_options.h"
#include "kiosk/media/audio_player.h"
#include "kiosk/playback/clocked_playback.h"
#include "kiosk/window/glfw_window.h"
#include "kiosk/window/swapchain_presenter.h"

namespace likeness::cli {
namespace {

namespace fs = std::filesystem;

// The warp map stores the engraved surface's texture coordinates, so the avatar must be drawn
// with the same mesh layout: same vertex count and the same uvs.
void check_avatar_matches_surface(const app::AvatarAssets& assets, const calib::Surface& surface) {
  if (assets.mesh.vertex_count() != surface.vertex_count())
    throw Error("the avatar's mesh has " + std::to_string(assets.mesh.vertex_count()) + " vertices, the engraved surface (" +
                surface.source + ") " + std::to_string(surface.vertex_count()) +
                ": project the avatar whose mesh was engraved (--mesh)");
  for (size_t v = 0; v < surface.vertex_count(); ++v) {
    const auto& a = assets.mesh.uvs[v];
    if (std::abs(a.x - surface.uvs[v].x()) > 1e-5 || std::abs(a.y - surface.uvs[v].y()) > 1e-5)
      throw Error("the avatar's texture coordinates differ from the engraved surface's at vertex " + std::to_string(v) +
                  ": the warp map would sample the wrong place");
  }
}

struct WindowRun {
  bool fullscreen = false;
  uint32_t monitor = 0;
  double seconds = 0;  // 0: until the track ends (a still: until closed or Esc)
  bool sound = true;   // with speech: false plays it by the wall clock, silent
};

// Plays the track (or shows the still) on a window. With `speech` (its audio goes with the
// track) the audio clock drives the frames and the face speaks; a track alone plays at its frame
// rate by the wall clock. Returns the frames presented.
int project_in_window(const app::AvatarAssets& assets, const calib::WarpMap& map, const app::ProjectionView& view,
                      const synth::MotionTrack* track, std::span<const float> still, const audio::Audio* speech,
                      const WindowRun& run) {
  window::WindowOptions wo;
  wo.width = uint32_t(map.width);
  wo.height = uint32_t(map.height);
  wo.title = "Likeness projector";
  wo.fullscreen = run.fullscreen;
  wo.monitor = run.monitor;
  wo.resizable = false;
  window::GlfwWindow win(wo);
  engine::Context context(win.context_options());
  app::FaceSpaceProjection projection(context, assets, {uint32_t(map.width), uint32_t(map.height), map.uvm}, view);
  window::SwapchainPresenter presenter(context, projection.frames(), win);
  const VkExtent2D size = win.framebuffer_size();
  if (size.width != uint32_t(map.width) || size.height != uint32_t(map.height))
    std::fprintf(stderr,
                 "likeness: warning: the window is %ux%u but the calibration is for %dx%d: the image is scaled and "
                 "misregisters; run the projector's monitor at its native mode\n",
                 size.width, size.height, map.width, map.height);
  std::vector<float> alphas;
  if (track && speech) {
    playback::ClockedOptions clocked;
    clocked.sound = run.sound;
    clocked.max_seconds = run.seconds;
    const playback::PlaybackReport r =
        playback::play_clocked(win, track->frames(), track->fps, *speech, clocked, [&](int frame) {
          return projection.present_frame(app::track_pose(*track, frame, alphas), presenter);
        });
    std::printf("spoke %.2f s in the window: %d of the track's %d frames shown, %s clock\n", r.seconds,
                r.track_frames_shown, track->frames(), r.audio_clock ? "audio" : "wall");
    return r.frames_presented;
  }
  const auto clock = media::make_wall_clock();
  int presented = 0;
  clock->start();
  while (!win.should_close()) {
    glfwPollEvents();
    if (glfwGetKey(win.handle(), GLFW_KEY_ESCAPE) == GLFW_PRESS) break;
    const double t = clock->seconds();
    if (run.seconds > 0 && t >= run.seconds) break;
    app::AvatarPose pose;
    if (track) {
      if (run.seconds <= 0 && t >= track->frames() / track->fps) break;
      const int frame = std::clamp(int(std::floor(t * track->fps)), 0, track->frames() - 1);
      pose = app::track_pose(*track, frame, alphas);
    } else {
      pose.alphas = still;
    }
    if (projection.present_frame(pose, presenter)) ++presented;
  }
  return presented;
}

}  // namespace

void add_project_command(CLI::App& app) {
  struct Options {
    app::UtteranceRequest speech;
    std::string calibration, warp, mesh, avatar, track, png_dir, output, model;
    int fps = 30;
    bool mute = false;
    std::vector<float> alphas;
    uint32_t face_space = 1024, monitor = 0;
    bool window = false, fullscreen = false;
    double seconds = 0;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "project", "Project the (animated) avatar onto the engraved glass face through the calibration's warp map");
  cmd->add_option("--calibration", o->calibration, "calibration.json (likeness calib ...)")->required();
  cmd->add_option("--warp", o->warp, "warp.warp baked for it; default: baked from the calibration now");
  cmd->add_option("--mesh", o->mesh, "The engraved surface's mesh; default: the prototype face")->check(CLI::ExistingFile);
  cmd->add_option("--avatar", o->avatar, "Avatar folder from `likeness build`; default: the prototype avatar (uv checker)")
      ->check(CLI::ExistingDirectory);
  auto* track_opt = cmd->add_option("--track", o->track,
                                    "Motion track (likeness-motion, e.g. from `likeness say --track`): one frame each");
  add_utterance_options(*cmd, o->speech);  // or say something: synthesized here, spoken with --window
  for (const char* name : {"--text", "--text-file", "--audio"}) cmd->get_option(name)->excludes(track_opt);
  cmd->add_option("--model", o->model, "With --text/--audio: model folder; default: the committed GRID s1 models");
  cmd->add_option("--fps", o->fps, "With --text/--audio: the motion's frame rate")->capture_default_str()
      ->check(CLI::Range(1, 120));
  cmd->add_flag("--mute", o->mute, "With --window and speech: no sound (the wall clock drives the face)");
  cmd->add_option("--alphas", o->alphas, "One still pose: mode weights alpha_1,alpha_2,... (without --track)")->delimiter(',');
  cmd->add_option("--png-dir", o->png_dir, "Write every projector frame here (frame_00000.png, ...)");
  cmd->add_option("-o,--output", o->output, "Write the first projector frame as this PNG");
  cmd->add_flag("--window", o->window,
                "Show it in a window (the projector's output), Esc to quit; with --text/--audio it speaks");
  cmd->add_flag("--fullscreen", o->fullscreen, "With --window: fullscreen on --monitor, as the installation runs");
  cmd->add_option("--monitor", o->monitor, "With --window: which monitor (0: primary)")->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "With --window: close after this many seconds (default: the track's end)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--face-space", o->face_space, "Face-space resolution (square)")->capture_default_str()
      ->check(CLI::Range(64u, 8192u));
  cmd->footer("Example: likeness say --avatar a --text Hello --track hello.motion -o hello.mp4 &&\n"
              "         likeness project --avatar a --track hello.motion --calibration sim/calibration.json "
              "--warp sim/warp.warp --png-dir projected/\n"
              "         likeness project --avatar a --text \"Welcome\" --calibration c.json --warp w.warp --window "
              "--fullscreen --monitor 1");
  cmd->callback([o] {
    if (o->png_dir.empty() && o->output.empty() && !o->window)
      throw Error("nowhere to put the result: give -o OUT.png, --png-dir DIR and/or --window");
    // eSpeak's worker first, while this process is small (app::start_text_speech says why).
    const std::optional<speech::EspeakSynthesizer> espeak = app::start_text_speech(o->speech);
    // Every file is checked before the slow steps.
    const calib::Surface surface = calib::load_surface(o->mesh.empty() ? mesh::prototype_mesh_path() : fs::path(o->mesh));
    const calib::Calibration c = calib::load_calibration(o->calibration);
    calib::check_matches(c, surface.hash, c.output_width(), c.output_height(), o->calibration);
    const calib::WarpMap map = o->warp.empty() ? calib::bake_warp_map(c, surface) : calib::load_warp_map(o->warp);
    if (map.width != c.output_width() || map.height != c.output_height())
      throw Error(o->warp + ": the warp map is " + std::to_string(map.width) + "x" + std::to_string(map.height) +
                  ", the calibration's projector " + std::to_string(c.output_width()) + "x" +
                  std::to_string(c.output_height()));
    app::AvatarAssets assets;
    if (!o->avatar.empty()) {
      assets = app::assets_from_avatar(photo::load_avatar(o->avatar));
    } else {
      const train::ModelDir dir{train::default_model_dir()};
      assets = app::make_prototype_avatar(motion::load_basis(dir.basis()), make_uv_checker(1024, 16), {});
    }
    check_avatar_matches_surface(assets, surface);
    std::optional<synth::MotionTrack> track;
    if (!o->track.empty()) track = synth::load_motion_track(o->track);
    std::optional<app::Utterance> said;
    if (!o->speech.text.empty() || !o->speech.text_file.empty() || !o->speech.audio.empty()) {
      const train::ModelDir dir{o->model.empty() ? train::default_model_dir() : fs::path(o->model)};
      const hmm::ModelSet set = hmm::load_model_set(dir.tied());
      o->speech.boundary_corrections = dir.boundary_corrections_if_any().string();
      said = app::make_utterance(o->speech, espeak ? &*espeak : nullptr);
      for (const auto& w : said->warnings) std::fprintf(stderr, "likeness: warning: %s\n", w.c_str());
      synth::SynthesisOptions synthesis;
      synthesis.fps = o->fps;
      track = synth::synthesize_motion(set, said->timing, synthesis);
    }

    app::ProjectionView view;
    view.face_space_size = o->face_space;
    if (o->window) {
      const int shown = project_in_window(assets, map, view, track ? &*track : nullptr, o->alphas,
                                          said ? &said->audio : nullptr,
                                          {o->fullscreen, o->monitor, o->seconds, !o->mute});
      std::printf("projected in a window: %d frames presented\n", shown);
      if (o->png_dir.empty() && o->output.empty()) return;
    }
    engine::Context context;
    app::FaceSpaceProjection projection(context, assets, {uint32_t(map.width), uint32_t(map.height), map.uvm}, view);
    if (!o->png_dir.empty()) fs::create_directories(o->png_dir);
    const auto write = [&](int index, const RgbaImage& frame) {
      if (index == 0 && !o->output.empty()) save_png(frame, o->output);
      if (o->png_dir.empty()) return;
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", index);
      save_png(frame, fs::path(o->png_dir) / name);
    };
    int frames = 1;
    if (track) {
      projection.render_track(*track, [&](int i, RgbaImage&& frame) { write(i, frame); });
      frames = track->frames();
    } else {
      app::AvatarPose pose;
      pose.alphas = o->alphas;
      write(0, projection.render_frame(pose));
    }
    std::printf("projected %d frame%s at %dx%d (%zu of %d pixels on the surface, face space %u, %s)\n", frames,
                frames == 1 ? "" : "s", map.width, map.height, map.valid_count(), map.width * map.height, o->face_space,
                context.info().name.c_str());
  });
}

}  // namespace likeness::cli
