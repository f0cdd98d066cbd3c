#include "kiosk/media/audio_player.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <string>

#include <SDL2/SDL.h>

#include "avatar/common/error.h"

namespace likeness::media {
namespace {

using Clock = std::chrono::steady_clock;

class WallClock final : public PlaybackClock {
 public:
  void start() override { start_ = Clock::now(); }
  double seconds() const override { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  Clock::time_point start_ = Clock::now();
};

}  // namespace

std::unique_ptr<PlaybackClock> make_wall_clock() { return std::make_unique<WallClock>(); }

struct AudioPlayer::Impl {
  std::vector<int16_t> samples;
  int rate = 0;
  SDL_AudioDeviceID device = 0;
  int buffer_samples = 0;
  // Samples the device has taken, the silence after the end included: the clock keeps running
  // at the device's pace after the speech (a player holds the rest pose on it).
  std::atomic<int64_t> handed{0};
  std::atomic<Clock::rep> last_callback_ns{0};  // steady-clock ticks at the latest request
  bool started = false;

  static void callback(void* user, Uint8* stream, int bytes) {
    auto* self = static_cast<Impl*>(user);
    const int64_t wanted = bytes / int64_t(sizeof(int16_t));
    const int64_t from = self->handed.load();
    const int64_t count = std::clamp<int64_t>(int64_t(self->samples.size()) - from, 0, wanted);
    if (count > 0) std::memcpy(stream, self->samples.data() + from, size_t(count) * sizeof(int16_t));
    std::memset(stream + count * int64_t(sizeof(int16_t)), 0, size_t(bytes - count * int64_t(sizeof(int16_t))));
    self->handed.store(from + wanted);
    self->last_callback_ns.store(Clock::now().time_since_epoch().count());
  }
};

AudioPlayer::AudioPlayer(std::vector<int16_t> mono, int sample_rate) : impl_(std::make_unique<Impl>()) {
  if (sample_rate < 8000 || sample_rate > 96000)
    throw Error("audio playback: sample rate " + std::to_string(sample_rate) + " Hz is outside 8000..96000");
  impl_->samples = std::move(mono);
  impl_->rate = sample_rate;
  if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) throw Error(std::string("audio playback: ") + SDL_GetError());
  SDL_AudioSpec want{}, have{};
  want.freq = sample_rate;
  want.format = AUDIO_S16SYS;
  want.channels = 1;
  want.samples = 512;  // about 23 ms at 22 kHz: small, so the clock's steps are small
  want.callback = &Impl::callback;
  want.userdata = impl_.get();
  impl_->device = SDL_OpenAudioDevice(nullptr, 0, &want, &have, 0);  // SDL converts if it must
  if (impl_->device == 0) {
    const std::string reason = SDL_GetError();
    SDL_QuitSubSystem(SDL_INIT_AUDIO);
    throw Error("audio playback: no audio output device (" + reason + ")");
  }
  impl_->buffer_samples = have.samples;
}

AudioPlayer::~AudioPlayer() {
  SDL_CloseAudioDevice(impl_->device);
  SDL_QuitSubSystem(SDL_INIT_AUDIO);
}

void AudioPlayer::start() {
  impl_->last_callback_ns.store(Clock::now().time_since_epoch().count());
  impl_->started = true;
  SDL_PauseAudioDevice(impl_->device, 0);
}

double AudioPlayer::seconds() const {
  if (!impl_->started) return 0.0;
  const int64_t handed = impl_->handed.load();
  const Clock::duration since(Clock::now().time_since_epoch().count() - impl_->last_callback_ns.load());
  const double since_callback = std::chrono::duration<double>(since).count();
  const double heard = double(handed - impl_->buffer_samples) / impl_->rate + since_callback;
  return std::clamp(heard, 0.0, double(handed) / impl_->rate);
}

bool AudioPlayer::finished() const {
  return impl_->handed.load() >= int64_t(impl_->samples.size()) + impl_->buffer_samples;
}

double AudioPlayer::duration() const { return double(impl_->samples.size()) / impl_->rate; }

}  // namespace likeness::media
