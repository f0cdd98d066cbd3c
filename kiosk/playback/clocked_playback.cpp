#include "kiosk/playback/clocked_playback.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include <GLFW/glfw3.h>

#include "avatar/common/error.h"
#include "kiosk/media/audio_player.h"

namespace likeness::playback {

PlaybackReport play_clocked(window::GlfwWindow& win, int track_frames, double fps, const audio::Audio& audio,
                            const ClockedOptions& options, const PresentTrackFrame& present) {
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

  double end = std::max(audio.duration(), fps > 0 ? track_frames / fps : 0.0) + options.tail_seconds;
  if (options.max_seconds > 0) end = std::min(end, options.max_seconds);
  int last_shown = -1;
  clock->start();
  while (!win.should_close()) {
    glfwPollEvents();
    if (glfwGetKey(win.handle(), GLFW_KEY_ESCAPE) == GLFW_PRESS) break;
    report.seconds = clock->seconds();
    if (report.seconds >= end) break;
    const int frame = track_frame_at(report.seconds, fps, track_frames);
    if (present(frame)) {
      ++report.frames_presented;
      if (frame != last_shown) ++report.track_frames_shown;
      last_shown = frame;
    }
  }
  return report;
}

}  // namespace likeness::playback
