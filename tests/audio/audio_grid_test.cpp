// The audio track of a GRID s1 clip (AAC in MP4, 44.1 kHz) decoded through load_audio: its length
// matches the corpus alignment's, and there is speech where the alignment says words are.
#include <gtest/gtest.h>

#include <cmath>

#include "avatar/audio/audio_file.h"
#include "avatar/capture/grid_corpus.h"

namespace likeness::audio {
namespace {

const std::filesystem::path kGrid = LIKENESS_GRID_S1_DIR;

double rms(const Audio& a, double from, double to) {
  const auto b = static_cast<size_t>(from * a.sample_rate), e = static_cast<size_t>(to * a.sample_rate);
  double sum = 0;
  for (size_t k = b; k < e && k < a.samples.size(); ++k) sum += double(a.samples[k]) * a.samples[k];
  return std::sqrt(sum / double(e - b));
}

TEST(AudioGrid, DecodesTheAudioOfAnMp4Clip) {
  ASSERT_TRUE(std::filesystem::exists(kGrid / "video" / "bbaf2n.mp4")) << "GRID s1 data missing at " << kGrid;
  const Audio a = load_audio(kGrid / "video" / "bbaf2n.mp4");
  EXPECT_EQ(a.sample_rate, 16000);
  const auto words = capture::load_align(kGrid / "align" / "bbaf2n.align");
  EXPECT_NEAR(a.duration(), words.back().end_seconds(), 0.1);  // 3 s clips
  // Speech (bin blue at f two now) is far louder than the leading silence.
  const double silence = rms(a, 0.05, words.front().end_seconds() - 0.05);
  const double speech = rms(a, words[1].start_seconds(), words[words.size() - 2].end_seconds());
  EXPECT_GT(speech, 10 * silence) << speech << " vs " << silence;
}

}  // namespace
}  // namespace likeness::audio
