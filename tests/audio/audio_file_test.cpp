// load_audio / resample / save_wav on planted signals: sines of known frequency and amplitude,
// written by save_wav itself and by FFmpeg's FLAC encoder, and the bad files a user can hand in.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "avatar/audio/audio_file.h"
#include "avatar/common/error.h"
#include "tests/audio/encode_with_libav.h"
#include "tests/support/expect_error.h"

namespace likeness::audio {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "audio" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<int16_t> sine(double hz, double amplitude, int rate, double seconds) {
  std::vector<int16_t> out(static_cast<size_t>(seconds * rate));
  for (size_t k = 0; k < out.size(); ++k)
    out[k] = static_cast<int16_t>(std::lround(amplitude * std::sin(2 * std::numbers::pi * hz * double(k) / rate)));
  return out;
}

// Amplitude of the `hz` component (Goertzel / single DFT bin) over the middle of the signal, so
// that filter edges at both ends do not count.
double amplitude_at(const Audio& a, double hz) {
  const size_t skip = a.samples.size() / 10, n = a.samples.size() - 2 * skip;
  double re = 0, im = 0;
  for (size_t k = 0; k < n; ++k) {
    const double phase = 2 * std::numbers::pi * hz * double(k) / a.sample_rate;
    re += a.samples[skip + k] * std::cos(phase);
    im += a.samples[skip + k] * std::sin(phase);
  }
  return 2 * std::hypot(re, im) / double(n);
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

TEST(AudioFile, SaveWavThenLoadGivesTheSameSamples) {
  const auto dir = fresh_dir("roundtrip");
  const Audio planted{sine(440, 12000, 16000, 0.5), 16000};
  save_wav(planted, dir / "a.wav");
  EXPECT_EQ(std::filesystem::file_size(dir / "a.wav"), 44 + 2 * planted.samples.size());
  const Audio back = load_audio(dir / "a.wav", 16000);
  EXPECT_EQ(back.sample_rate, 16000);
  EXPECT_EQ(back.samples, planted.samples);  // same rate: no resampling, bit-exact
  EXPECT_DOUBLE_EQ(back.duration(), 0.5);
}

TEST(AudioFile, LoadResamplesKeepingFrequencyAmplitudeAndLength) {
  const auto dir = fresh_dir("resample_on_load");
  save_wav(Audio{sine(440, 10000, 44100, 1.0), 44100}, dir / "a.wav");
  const Audio a = load_audio(dir / "a.wav", 16000);
  EXPECT_EQ(a.sample_rate, 16000);
  EXPECT_NEAR(a.duration(), 1.0, 0.002);
  EXPECT_NEAR(amplitude_at(a, 440), 10000, 100);
  EXPECT_LT(amplitude_at(a, 523), 100);  // negative control: another frequency is absent
}

TEST(AudioFile, ResampleIsBandLimited) {
  // 16 kHz -> 8 kHz: a 1 kHz tone passes, a 6 kHz tone (above the new 4 kHz Nyquist) must be
  // filtered out instead of folding down to 2 kHz.
  const Audio low{sine(1000, 8000, 16000, 1.0), 16000};
  const Audio high{sine(6000, 8000, 16000, 1.0), 16000};
  const Audio low8 = resample(low, 8000), high8 = resample(high, 8000);
  EXPECT_EQ(low8.sample_rate, 8000);
  EXPECT_NEAR(double(low8.samples.size()), 8000, 16);
  EXPECT_NEAR(amplitude_at(low8, 1000), 8000, 100);
  EXPECT_LT(amplitude_at(high8, 2000), 80);  // the alias, at least 40 dB down
  // Same rate and empty input are returned as they are.
  EXPECT_EQ(resample(low, 16000).samples, low.samples);
  EXPECT_TRUE(resample(Audio{{}, 16000}, 8000).samples.empty());
  EXPECT_THROW(resample(Audio{{1, 2}, 0}, 8000), Error);
  EXPECT_THROW(resample(low, 0), Error);
}

TEST(AudioFile, FlacStereoIsMixedDownToMono) {
  const auto dir = fresh_dir("flac");
  // Left 440 Hz, right 660 Hz, same amplitude: the mono mix holds both at the same level.
  const auto left = sine(440, 8000, 22050, 1.0), right = sine(660, 8000, 22050, 1.0);
  std::vector<int16_t> stereo;
  for (size_t k = 0; k < left.size(); ++k) {
    stereo.push_back(left[k]);
    stereo.push_back(right[k]);
  }
  test::encode_with_libav(dir / "a.flac", stereo, 2, 22050, "flac");
  const Audio a = load_audio(dir / "a.flac", 16000);
  EXPECT_NEAR(a.duration(), 1.0, 0.002);
  const double l = amplitude_at(a, 440), r = amplitude_at(a, 660);
  EXPECT_NEAR(l, r, 0.02 * l);   // both channels are in the mix, equally
  EXPECT_GT(l, 2000);            // and it is not silence
  EXPECT_LT(amplitude_at(a, 550), 0.01 * l);

  // Opposite phases cancel: proof that the channels are summed, not one of them picked.
  std::vector<int16_t> opposite;
  for (const int16_t s : left) {
    opposite.push_back(s);
    opposite.push_back(static_cast<int16_t>(-s));
  }
  test::encode_with_libav(dir / "b.flac", opposite, 2, 22050, "flac");
  EXPECT_LT(amplitude_at(load_audio(dir / "b.flac", 16000), 440), 20);
}

TEST(AudioFile, ErrorsNameTheFileAndTheCause) {
  const auto dir = fresh_dir("errors");
  EXPECT_ERROR_CONTAINS(load_audio(dir / "missing.wav"), "not found");
  EXPECT_ERROR_CONTAINS(load_audio(dir), "directory");

  write_text(dir / "notes.wav", "these are words, not audio\n");
  EXPECT_ERROR_CONTAINS(load_audio(dir / "notes.wav"), "notes.wav", "not a readable media file");

  // A WAV cut half-way through its data: the header still promises the whole second.
  save_wav(Audio{sine(440, 8000, 16000, 1.0), 16000}, dir / "whole.wav");
  const std::string bytes = [&] {
    std::ifstream in(dir / "whole.wav", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  write_text(dir / "cut.wav", bytes.substr(0, bytes.size() / 2));
  EXPECT_ERROR_CONTAINS(load_audio(dir / "cut.wav"), "truncated");
  write_text(dir / "header_only.wav", bytes.substr(0, 30));
  EXPECT_ERROR_CONTAINS(load_audio(dir / "header_only.wav"), "header_only.wav");
  EXPECT_NO_THROW(load_audio(dir / "whole.wav"));  // control: the uncut file loads

  // A media file without audio: a one-frame grey image.
  write_text(dir / "picture.pgm", std::string("P5\n2 2\n255\n") + std::string(4, '\x80'));
  EXPECT_ERROR_CONTAINS(load_audio(dir / "picture.pgm"), "no audio stream");

  save_wav(Audio{{}, 16000}, dir / "empty.wav");
  EXPECT_ERROR_CONTAINS(load_audio(dir / "empty.wav"), "empty");

  EXPECT_THROW(load_audio(dir / "whole.wav", 0), Error);
}

TEST(AudioFile, SaveWavIsAtomic) {
  const auto dir = fresh_dir("atomic");
  const Audio a{sine(440, 8000, 16000, 0.1), 16000};
  save_wav(a, dir / "keep.wav");
  EXPECT_THROW(save_wav(a, dir / "keep.wav" / "under_a_file.wav"), Error);  // not a directory
  const auto size = std::filesystem::file_size(dir / "keep.wav");
  EXPECT_THROW(save_wav(Audio{{1, 2, 3}, 0}, dir / "keep.wav"), Error);  // no rate: refused
  EXPECT_EQ(std::filesystem::file_size(dir / "keep.wav"), size);          // the old file is intact
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
}

}  // namespace
}  // namespace likeness::audio
