#pragma once
// `likeness say --window`: the avatar speaking live in a window (fullscreen on a chosen monitor
// for a kiosk) with its sound. The audio clock drives the animation: every displayed frame
// shows the motion-track frame of the sample being heard, so a slow frame skips track frames
// rather than letting the mouth fall behind the voice.
#include <cstdint>

#include "avatar/audio/audio_file.h"
#include "avatar/synth/motion_track.h"
#include "kiosk/app/avatar_scene.h"
#include "kiosk/window/glfw_window.h"

namespace likeness::playback {

struct PlaybackOptions {
  window::WindowOptions window;
  app::AvatarView view;   // the render size; the presenter letterboxes it into the window
  bool sound = true;      // false: a wall clock instead of the audio device
  double tail_seconds = 0.5;  // the rest pose held after the speech before the window closes
};

struct PlaybackReport {
  int frames_presented = 0;   // window frames shown
  int track_frames_shown = 0; // distinct motion-track frames among them
  bool audio_clock = false;   // false: no audio device, the wall clock drove the animation
  double seconds = 0.0;       // by the clock that drove it
};

// The track frame to show `seconds` into playback: floor(seconds * fps), within the track.
int track_frame_at(double seconds, double fps, int frames);

// Plays until the speech and its tail are over or the window is closed (Escape closes it).
// Throws likeness::Error when there is no display or no Vulkan device for the window.
PlaybackReport play_in_window(const app::AvatarAssets& assets, const synth::MotionTrack& track,
                              const audio::Audio& audio, const PlaybackOptions& options);

}  // namespace likeness::playback
