#pragma once
// The frame loop of live playback, for any renderer that presents into a GLFW window: the
// audio device's clock (SDL2, kiosk/media/audio_player.h) says which motion-track frame is being
// heard, so a slow frame skips track frames instead of letting the mouth fall behind the voice;
// without a usable audio device it warns and runs by the wall clock. `likeness say --window`
// (live_playback.h: the avatar's scene) and `likeness project --window` (the face through the
// projector's warp) both run it.
#include <functional>

#include "avatar/audio/audio_file.h"
#include "kiosk/playback/live_playback.h"
#include "kiosk/window/glfw_window.h"

namespace likeness::playback {

struct ClockedOptions {
  bool sound = true;          // false: the wall clock, no audio device opened
  double tail_seconds = 0.5;  // the last (rest) frame held after the speech
  double max_seconds = 0;     // > 0: stop after this long whatever is left
};

// Presents track frame `frame` (0 .. frames - 1); returns whether a frame reached the window.
using PresentTrackFrame = std::function<bool(int frame)>;

// Plays `audio` and calls `present` with the frame the clock is at until the longer of the audio
// and the track (`track_frames` at `fps`), plus the tail, is over, Escape is pressed or the
// window is closed.
PlaybackReport play_clocked(window::GlfwWindow& window, int track_frames, double fps, const audio::Audio& audio,
                            const ClockedOptions& options, const PresentTrackFrame& present);

}  // namespace likeness::playback
