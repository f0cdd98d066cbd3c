// The MP4 writer against FFmpeg's own demuxer and OpenCV's reader: what was written is what a
// player sees (frame count, frame content, audio length), and failures leave nothing behind.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

extern "C" {
#include <libavformat/avformat.h>
}

#include "avatar/common/error.h"
#include "kiosk/media/mp4_writer.h"

namespace likeness::media {
namespace {

namespace fs = std::filesystem;

fs::path output_dir() {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "mp4_writer";
  fs::create_directories(dir);
  return dir;
}

// A frame whose grey level encodes its index, so frame order survives lossy coding.
RgbaImage grey_frame(uint32_t w, uint32_t h, uint8_t level) {
  RgbaImage image{w, h, std::vector<uint8_t>(size_t(w) * h * 4, level)};
  for (size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return image;
}

std::vector<int16_t> tone(int rate, double seconds) {
  std::vector<int16_t> s(size_t(std::lround(rate * seconds)));
  for (size_t i = 0; i < s.size(); ++i) s[i] = int16_t(8000.0 * std::sin(2.0 * M_PI * 440.0 * double(i) / rate));
  return s;
}

struct StreamInfo {
  double video_seconds = 0, audio_seconds = 0;
  int64_t video_frames = 0;
  std::string video_codec, audio_codec;
};

StreamInfo probe(const fs::path& path) {
  AVFormatContext* in = nullptr;
  EXPECT_EQ(avformat_open_input(&in, path.c_str(), nullptr, nullptr), 0);
  EXPECT_GE(avformat_find_stream_info(in, nullptr), 0);
  StreamInfo info;
  for (unsigned i = 0; i < in->nb_streams; ++i) {
    const AVStream* s = in->streams[i];
    const double seconds = double(s->duration) * av_q2d(s->time_base);
    if (s->codecpar->codec_type == AVMEDIA_TYPE_VIDEO) {
      info.video_seconds = seconds;
      info.video_frames = s->nb_frames;
      info.video_codec = avcodec_get_name(s->codecpar->codec_id);
    } else if (s->codecpar->codec_type == AVMEDIA_TYPE_AUDIO) {
      info.audio_seconds = seconds;
      info.audio_codec = avcodec_get_name(s->codecpar->codec_id);
    }
  }
  avformat_close_input(&in);
  return info;
}

TEST(Mp4Writer, FramesAndAudioArriveAsWritten) {
  const fs::path path = output_dir() / "ramp.mp4";
  const int fps = 25, frames = 50, rate = 22050;
  Mp4Writer writer(path, {64, 48, fps, 18, rate});
  const std::vector<int16_t> audio = tone(rate, 2.0);
  for (int f = 0; f < frames; ++f) {
    writer.add_frame(grey_frame(64, 48, uint8_t(30 + 4 * f)));
    // Audio in uneven pieces, as a synthesiser delivers it.
    const size_t from = audio.size() * size_t(f) / frames, to = audio.size() * size_t(f + 1) / frames;
    writer.add_audio(std::span(audio).subspan(from, to - from));
  }
  writer.finish();

  const StreamInfo info = probe(path);
  EXPECT_EQ(info.video_codec, "h264");
  EXPECT_EQ(info.audio_codec, "aac");
  EXPECT_EQ(info.video_frames, frames);
  EXPECT_NEAR(info.video_seconds, 2.0, 1e-6);
  // AAC works in 1024-sample frames: the last one may round the length up by < 1024 samples.
  EXPECT_NEAR(info.audio_seconds, 2.0, 1024.0 / rate);

  cv::VideoCapture capture(path.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  std::vector<double> levels;
  for (cv::Mat image; capture.read(image);) levels.push_back(cv::mean(image)[0]);
  ASSERT_EQ(levels.size(), size_t(frames));
  for (int f = 0; f < frames; ++f) EXPECT_NEAR(levels[size_t(f)], 30 + 4 * f, 3.0) << "frame " << f;
}

TEST(Mp4Writer, VideoWithoutAudio) {
  const fs::path path = output_dir() / "silent.mp4";
  Mp4Writer writer(path, {32, 32, 30, 23, 0});
  for (int f = 0; f < 30; ++f) writer.add_frame(grey_frame(32, 32, 100));
  EXPECT_THROW(writer.add_audio(std::vector<int16_t>(10)), Error);
  writer.finish();
  const StreamInfo info = probe(path);
  EXPECT_EQ(info.video_frames, 30);
  EXPECT_TRUE(info.audio_codec.empty());
}

TEST(Mp4Writer, RejectsBadFormatsAndFrames) {
  const fs::path path = output_dir() / "bad.mp4";
  EXPECT_THROW(Mp4Writer(path, {63, 48, 25, 20, 0}), Error);   // odd width
  EXPECT_THROW(Mp4Writer(path, {64, 48, 0, 20, 0}), Error);    // no frame rate
  EXPECT_THROW(Mp4Writer(path, {64, 48, 25, 60, 0}), Error);   // crf out of range
  EXPECT_THROW(Mp4Writer(path, {64, 48, 25, 20, 100}), Error); // audio rate out of range
  Mp4Writer writer(path, {64, 48, 25, 20, 0});
  EXPECT_THROW(writer.add_frame(grey_frame(32, 48, 0)), Error);
  EXPECT_THROW(writer.finish(), Error);  // nothing to write
}

TEST(Mp4Writer, UnwritableDirectoryIsNamed) {
  try {
    Mp4Writer writer("/proc/likeness-no-such-dir/out.mp4", {64, 48, 25, 20, 0});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/likeness-no-such-dir/out.mp4"), std::string::npos) << e.what();
  }
}

TEST(Mp4Writer, AbandonedWriteKeepsTheOldFile) {
  const fs::path path = output_dir() / "kept.mp4";
  { std::ofstream(path) << "previous good file"; }
  {
    Mp4Writer writer(path, {64, 48, 25, 20, 22050});
    writer.add_frame(grey_frame(64, 48, 10));
    // Destroyed without finish(): as when rendering fails half-way.
  }
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "previous good file");
  for (const auto& entry : fs::directory_iterator(output_dir()))
    EXPECT_EQ(entry.path().filename().string().find(".kept.mp4.tmp"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace likeness::media
