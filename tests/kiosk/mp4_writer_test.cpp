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
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "avatar/common/error.h"
#include "kiosk/media/mp4_writer.h"
#include "tests/support/expect_error.h"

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

// Every audio sample of the file, decoded by FFmpeg (mono float planar, as the writer encodes it;
// the decoder drops the encoder's priming samples as the file's edit list says).
std::vector<float> decode_audio(const fs::path& path) {
  AVFormatContext* in = nullptr;
  std::vector<float> out;
  if (avformat_open_input(&in, path.c_str(), nullptr, nullptr) != 0) return out;
  avformat_find_stream_info(in, nullptr);
  const int index = av_find_best_stream(in, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
  const AVCodec* codec = index >= 0 ? avcodec_find_decoder(in->streams[index]->codecpar->codec_id) : nullptr;
  AVCodecContext* decoder = codec ? avcodec_alloc_context3(codec) : nullptr;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  if (decoder && avcodec_parameters_to_context(decoder, in->streams[index]->codecpar) >= 0 &&
      avcodec_open2(decoder, codec, nullptr) == 0) {
    const auto drain = [&] {
      while (avcodec_receive_frame(decoder, frame) == 0) {
        EXPECT_EQ(frame->format, AV_SAMPLE_FMT_FLTP);
        const auto* samples = reinterpret_cast<const float*>(frame->data[0]);
        out.insert(out.end(), samples, samples + frame->nb_samples);
      }
    };
    while (av_read_frame(in, packet) >= 0) {
      if (packet->stream_index == index && avcodec_send_packet(decoder, packet) == 0) drain();
      av_packet_unref(packet);
    }
    avcodec_send_packet(decoder, nullptr);
    drain();
  }
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&decoder);
  avformat_close_input(&in);
  return out;
}

// A long utterance's audio given in one call (as `likeness say` does): every sample reaches the
// file, in order. The tone's pitch steps every second, so samples lost, repeated or shifted
// anywhere along it would show as a poor match to the input.
TEST(Mp4Writer, LongAudioInOneCallIsWrittenWhole) {
  const fs::path path = output_dir() / "long_audio.mp4";
  const int rate = 22050, seconds = 30;
  std::vector<int16_t> audio(size_t(rate) * seconds);
  double phase = 0;
  for (size_t i = 0; i < audio.size(); ++i) {
    phase += 2.0 * M_PI * (300.0 + 40.0 * double(i / size_t(rate))) / rate;
    audio[i] = int16_t(std::lround(8000.0 * std::sin(phase)));
  }
  Mp4Writer writer(path, {16, 16, 1, 30, rate});
  writer.add_audio(audio);
  for (int f = 0; f < seconds; ++f) writer.add_frame(grey_frame(16, 16, 80));
  writer.finish();

  const std::vector<float> decoded = decode_audio(path);
  // AAC codes whole 1024-sample frames: the last one may be padded by up to 1023 samples.
  ASSERT_GE(decoded.size(), audio.size());
  EXPECT_LT(decoded.size(), audio.size() + 1024);
  // Normalised correlation with the input, per second (AAC at 96 kbit/s keeps a tone nearly whole).
  double worst = 1.0;
  for (int s = 0; s < seconds; ++s) {
    double xy = 0, xx = 0, yy = 0;
    for (size_t i = size_t(s) * rate; i < size_t(s + 1) * rate; ++i) {
      const double x = audio[i] / 32768.0, y = decoded[i];
      xy += x * y, xx += x * x, yy += y * y;
    }
    worst = std::min(worst, xy / std::sqrt(xx * yy));
  }
  EXPECT_GT(worst, 0.99) << "the decoded audio does not follow the input";
  // The tail beyond the input is the padding: silence.
  for (size_t i = audio.size(); i < decoded.size(); ++i) ASSERT_LT(std::abs(decoded[i]), 0.02f) << "sample " << i;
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
  ASSERT_ERROR_CONTAINS(Mp4Writer writer("/proc/likeness-no-such-dir/out.mp4", {64, 48, 25, 20, 0}),
                        "/proc/likeness-no-such-dir/out.mp4");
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
