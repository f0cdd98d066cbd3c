#include "kiosk/playback/live_playback.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <GLFW/glfw3.h>

#include "avatar/common/error.h"
#include "engine/context.h"
#include "kiosk/media/audio_player.h"
#include "kiosk/window/swapchain_presenter.h"

namespace likeness::playback {

int track_frame_at(double seconds, double fps, int frames) {
  if (frames <= 0) return 0;
  return std::clamp(int(std::floor(seconds * fps)), 0, frames - 1);
}

PlaybackReport play_in_window(const app::AvatarAssets& assets, const synth::MotionTrack& track,
                              const audio::Audio& audio, const PlaybackOptions& options) {
  synth::validate(track, "motion track");
  window::GlfwWindow win(options.window);
  engine::Context context(win.context_options());
  app::AvatarScene scene(context, assets, options.view);
  window::SwapchainPresenter presenter(context, scene.frames(), win);

  PlaybackReport report;
  std::unique_ptr<media::PlaybackClock> clock;
  if (options.sound) {
    try {
      clock = std::make_unique<media::AudioPlayer>(audio.samples, audio.sample_rate);
      report.audio_clock = true;
    } catch (const Error& e) {
      std::fprintf(stderr, "likeness: warning: %s; playing without sound\n", e.what());
    }
  }
  if (!clock) clock = media::make_wall_clock();

  const double end = std::max(audio.duration(), track.frames() / track.fps) + options.tail_seconds;
  std::vector<float> alphas;
  int last_shown = -1;
  clock->start();
  while (!win.should_close()) {
    glfwPollEvents();
    if (glfwGetKey(win.handle(), GLFW_KEY_ESCAPE) == GLFW_PRESS) break;
    report.seconds = clock->seconds();
    if (report.seconds >= end) break;
    const int frame = track_frame_at(report.seconds, track.fps, track.frames());
    if (scene.present_frame(app::track_pose(track, frame, alphas), presenter)) {
      ++report.frames_presented;
      if (frame != last_shown) ++report.track_frames_shown;
      last_shown = frame;
    }
  }
  return report;
}

}  // namespace likeness::playback
