#include "kiosk/playback/live_playback.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "avatar/common/error.h"
#include "engine/context.h"
#include "kiosk/playback/clocked_playback.h"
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

  std::vector<float> alphas;
  ClockedOptions clocked;
  clocked.sound = options.sound;
  clocked.tail_seconds = options.tail_seconds;
  return play_clocked(win, track.frames(), track.fps, audio, clocked, [&](int frame) {
    return scene.present_frame(app::track_pose(track, frame, alphas), presenter);
  });
}

}  // namespace likeness::playback
