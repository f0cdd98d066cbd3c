#pragma once
// Test-only: writes planted samples as FLAC (or any format libavformat guesses from the name)
// with FFmpeg's own encoder, so that load_audio() is tested against files it did not write.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace likeness::audio::test {

// Interleaved 16-bit samples with `channels` channels at `sample_rate`, encoded by `codec_name`
// (e.g. "flac") into the container libavformat picks for the file name. Throws std::runtime_error.
void encode_with_libav(const std::filesystem::path& path, const std::vector<int16_t>& interleaved, int channels,
                       int sample_rate, const char* codec_name);

}  // namespace likeness::audio::test
