#pragma once
// Live playback of an utterance's audio (SDL2) with the clock that drives the animation: the
// face shows the frame of the sample the listener hears now, so sound and mouth stay together
// however the render loop stutters.
#include <cstdint>
#include <memory>
#include <vector>

namespace likeness::media {

// Seconds since playback started, as the listener experiences it.
class PlaybackClock {
 public:
  virtual ~PlaybackClock() = default;
  virtual void start() = 0;
  virtual double seconds() const = 0;
};

// A steady clock: for machines without an audio device (the animation still runs in real time).
std::unique_ptr<PlaybackClock> make_wall_clock();

class AudioPlayer final : public PlaybackClock {
 public:
  // Opens the default output device for mono 16-bit audio at `sample_rate`. Throws
  // likeness::Error naming SDL's reason when there is no usable device (the caller may fall
  // back to make_wall_clock()). SDL_AUDIODRIVER chooses the driver as usual (tests: "disk").
  AudioPlayer(std::vector<int16_t> mono, int sample_rate);
  ~AudioPlayer() override;
  AudioPlayer(const AudioPlayer&) = delete;
  AudioPlayer& operator=(const AudioPlayer&) = delete;

  void start() override;
  // Samples the device has taken (silence after the end included), less the device's buffer
  // (still to be heard), plus the time since the device last asked for more, never past what it
  // has taken. Keeps running after the audio ends.
  double seconds() const override;
  bool finished() const;  // every sample has been through the device's buffer
  double duration() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace likeness::media
