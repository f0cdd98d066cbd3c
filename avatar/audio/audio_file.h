#pragma once
// Audio in and out: any file FFmpeg's libraries read (WAV, FLAC, the audio of MP4/MKV, ...),
// decoded, mixed down to mono and resampled; and 16-bit PCM WAV written atomically.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace likeness::audio {

struct Audio {
  std::vector<int16_t> samples;  // mono
  int sample_rate = 0;           // Hz
  double duration() const { return sample_rate > 0 ? double(samples.size()) / sample_rate : 0.0; }
};

// The first audio stream of the file, mono, at `sample_rate` Hz (16 kHz: what PocketSphinx's
// en-us model expects). Throws likeness::Error naming the file and the cause: missing,
// unreadable, not a media file, no audio stream, undecodable (corrupt) or empty.
Audio load_audio(const std::filesystem::path& path, int sample_rate = 16000);

// Band-limited resampling (libswresample) of mono audio.
Audio resample(const Audio& audio, int sample_rate);

// Mono 16-bit PCM WAV, written to a temporary beside the file and renamed into place.
void save_wav(const Audio& audio, const std::filesystem::path& path);

}  // namespace likeness::audio
