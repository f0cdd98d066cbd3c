#include "avatar/audio/audio_file.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
#include <libswresample/swresample.h>
}

namespace likeness::audio {
namespace {

// A file whose header promises more than this share of audio that never came is truncated
// (a WAV cut short still decodes: libavformat stops at the end of the file without an error).
constexpr double kTruncatedShare = 0.95;

std::string av_message(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

struct FormatCloser {
  void operator()(AVFormatContext* c) const { avformat_close_input(&c); }
};
struct CodecFreer {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct SwrFreer {
  void operator()(SwrContext* c) const { swr_free(&c); }
};
struct PacketFreer {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct FrameFreer {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
using SwrPtr = std::unique_ptr<SwrContext, SwrFreer>;

// A mono S16 converter from the given input layout/format/rate.
SwrPtr make_converter(const AVChannelLayout& in_layout, AVSampleFormat in_format, int in_rate, int out_rate,
                      const std::string& what) {
  SwrContext* raw = nullptr;
  AVChannelLayout mono = AV_CHANNEL_LAYOUT_MONO;
  AVChannelLayout in = {};  // FFmpeg 5.1 takes the layouts non-const
  int rc = av_channel_layout_copy(&in, &in_layout);
  if (rc >= 0) rc = swr_alloc_set_opts2(&raw, &mono, AV_SAMPLE_FMT_S16, out_rate, &in, in_format, in_rate, 0, nullptr);
  av_channel_layout_uninit(&in);
  SwrPtr swr(raw);
  if (rc < 0 || !swr || (rc = swr_init(swr.get())) < 0)
    throw Error(what + ": cannot set up the conversion to mono " + std::to_string(out_rate) + " Hz (" + av_message(rc) + ")");
  return swr;
}

// Converts `count` input samples (or flushes, for in == nullptr) and appends to out.
void convert(SwrContext* swr, const uint8_t** in, int count, std::vector<int16_t>& out, const std::string& what) {
  const int room = swr_get_out_samples(swr, count);
  if (room <= 0) return;
  const size_t old = out.size();
  out.resize(old + static_cast<size_t>(room));
  uint8_t* dst = reinterpret_cast<uint8_t*>(out.data() + old);
  const int got = swr_convert(swr, &dst, room, in, count);
  if (got < 0) throw Error(what + ": resampling failed (" + av_message(got) + ")");
  out.resize(old + static_cast<size_t>(got));
}

uint32_t little_u32(const std::string& b, size_t at) {
  uint32_t v = 0;
  for (size_t k = 0; k < 4; ++k) v |= uint32_t(static_cast<unsigned char>(b[at + k])) << (8 * k);
  return v;
}

// libavformat decodes a WAV cut short without complaint (it stops at the end of the file), so a
// RIFF file's data chunk is checked against the file size here. Other formats rely on the
// header duration check after decoding.
void check_wav_not_truncated(const std::filesystem::path& path, const std::string& name) {
  std::ifstream in(path, std::ios::binary);
  std::string head(1 << 16, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  if (head.size() < 12 || head.compare(0, 4, "RIFF") != 0 || head.compare(8, 4, "WAVE") != 0) return;
  const auto file_size = static_cast<uint64_t>(std::filesystem::file_size(path));
  size_t at = 12;
  while (at + 8 <= head.size()) {
    const uint32_t size = little_u32(head, at + 4);
    if (head.compare(at, 4, "data") == 0) {
      const uint64_t end = at + 8 + uint64_t(size);
      if (size != 0xFFFFFFFFu && end > file_size)  // 0xFFFFFFFF: streamed WAV of unknown length
        throw Error(name + ": truncated: its header declares " + std::to_string(size) + " bytes of audio data, the file holds " +
                    std::to_string(file_size - std::min<uint64_t>(file_size, at + 8)));
      return;
    }
    at += 8 + size + (size & 1);
  }
}

}  // namespace

Audio load_audio(const std::filesystem::path& path, int sample_rate) {
  const std::string name = "audio file '" + path.string() + "'";
  if (sample_rate < 1000 || sample_rate > 384000)
    throw Error(name + ": sample rate " + std::to_string(sample_rate) + " Hz out of range");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(name + " not found");
  if (std::filesystem::is_directory(path, ec)) throw Error(name + " is a directory");
  check_wav_not_truncated(path, name);

  av_log_set_level(AV_LOG_QUIET);  // the causes go into the exception instead
  AVFormatContext* raw_format = nullptr;
  int rc = avformat_open_input(&raw_format, path.c_str(), nullptr, nullptr);
  if (rc < 0) throw Error(name + ": not a readable media file (" + av_message(rc) + ")");
  std::unique_ptr<AVFormatContext, FormatCloser> format(raw_format);
  if ((rc = avformat_find_stream_info(format.get(), nullptr)) < 0)
    throw Error(name + ": cannot read the stream information (" + av_message(rc) + ")");

  const AVCodec* codec = nullptr;
  const int stream_index = av_find_best_stream(format.get(), AVMEDIA_TYPE_AUDIO, -1, -1, &codec, 0);
  if (stream_index == AVERROR_STREAM_NOT_FOUND) throw Error(name + ": has no audio stream");
  if (stream_index < 0 || !codec) throw Error(name + ": no decoder for its audio stream (" + av_message(stream_index) + ")");
  AVStream* stream = format->streams[stream_index];

  std::unique_ptr<AVCodecContext, CodecFreer> decoder(avcodec_alloc_context3(codec));
  if (!decoder) throw Error(name + ": out of memory");
  if ((rc = avcodec_parameters_to_context(decoder.get(), stream->codecpar)) < 0 ||
      (rc = avcodec_open2(decoder.get(), codec, nullptr)) < 0)
    throw Error(name + ": cannot open the " + codec->name + " decoder (" + av_message(rc) + ")");
  if (decoder->sample_rate <= 0 || decoder->ch_layout.nb_channels <= 0)
    throw Error(name + ": audio stream without sample rate or channels");
  // Some containers leave the layout unspecified; the default one for the count mixes the same.
  if (decoder->ch_layout.order == AV_CHANNEL_ORDER_UNSPEC) {
    const int channels = decoder->ch_layout.nb_channels;
    av_channel_layout_uninit(&decoder->ch_layout);
    av_channel_layout_default(&decoder->ch_layout, channels);
  }

  std::unique_ptr<AVPacket, PacketFreer> packet(av_packet_alloc());
  std::unique_ptr<AVFrame, FrameFreer> frame(av_frame_alloc());
  SwrPtr swr;
  Audio out;
  out.sample_rate = sample_rate;
  int64_t decoded_input_samples = 0;
  int input_rate = decoder->sample_rate;

  const auto drain = [&]() {
    while (true) {
      const int r = avcodec_receive_frame(decoder.get(), frame.get());
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      if (r < 0) throw Error(name + ": corrupt audio data (" + av_message(r) + ")");
      if (!swr) {
        input_rate = frame->sample_rate > 0 ? frame->sample_rate : decoder->sample_rate;
        swr = make_converter(frame->ch_layout.nb_channels > 0 ? frame->ch_layout : decoder->ch_layout,
                             static_cast<AVSampleFormat>(frame->format), input_rate, sample_rate, name);
      }
      convert(swr.get(), const_cast<const uint8_t**>(frame->extended_data), frame->nb_samples, out.samples, name);
      decoded_input_samples += frame->nb_samples;
      av_frame_unref(frame.get());
    }
  };

  while (true) {
    rc = av_read_frame(format.get(), packet.get());
    if (rc == AVERROR_EOF) break;
    if (rc < 0) throw Error(name + ": read error (" + av_message(rc) + ")");
    if (packet->stream_index == stream_index) {
      const int sent = avcodec_send_packet(decoder.get(), packet.get());
      av_packet_unref(packet.get());
      if (sent < 0 && sent != AVERROR(EAGAIN)) throw Error(name + ": corrupt audio data (" + av_message(sent) + ")");
      drain();
    } else {
      av_packet_unref(packet.get());
    }
  }
  avcodec_send_packet(decoder.get(), nullptr);  // flush the decoder's delay
  drain();
  if (swr) convert(swr.get(), nullptr, 0, out.samples, name);

  if (out.samples.empty()) throw Error(name + ": the audio stream is empty");
  if (stream->duration > 0 && stream->time_base.den > 0) {
    const double declared = static_cast<double>(stream->duration) * av_q2d(stream->time_base);
    const double got = static_cast<double>(decoded_input_samples) / input_rate;
    if (got < kTruncatedShare * declared)
      throw Error(name + ": truncated: its header declares " + std::to_string(declared) + " s of audio, only " +
                  std::to_string(got) + " s could be decoded");
  }
  return out;
}

Audio resample(const Audio& audio, int sample_rate) {
  if (audio.sample_rate <= 0) throw Error("resample: input without a sample rate");
  if (sample_rate < 1000 || sample_rate > 384000)
    throw Error("resample: sample rate " + std::to_string(sample_rate) + " Hz out of range");
  if (audio.sample_rate == sample_rate || audio.samples.empty()) return Audio{audio.samples, sample_rate};
  AVChannelLayout mono = AV_CHANNEL_LAYOUT_MONO;
  SwrPtr swr = make_converter(mono, AV_SAMPLE_FMT_S16, audio.sample_rate, sample_rate, "resample");
  Audio out;
  out.sample_rate = sample_rate;
  out.samples.reserve(static_cast<size_t>(audio.duration() * sample_rate) + 64);
  // swr_convert takes an int count: feed long inputs in pieces.
  constexpr size_t kPiece = 1 << 20;
  for (size_t at = 0; at < audio.samples.size(); at += kPiece) {
    const int count = static_cast<int>(std::min(kPiece, audio.samples.size() - at));
    const uint8_t* in = reinterpret_cast<const uint8_t*>(audio.samples.data() + at);
    convert(swr.get(), &in, count, out.samples, "resample");
  }
  convert(swr.get(), nullptr, 0, out.samples, "resample");
  return out;
}

void save_wav(const Audio& audio, const std::filesystem::path& path) {
  if (audio.sample_rate <= 0) throw Error("cannot write '" + path.string() + "': audio without a sample rate");
  const uint64_t data_bytes = audio.samples.size() * 2;
  if (data_bytes > 0xFFFFFFFFull - 36) throw Error("cannot write '" + path.string() + "': too long for a WAV file");
  std::vector<unsigned char> bytes;
  bytes.reserve(44 + data_bytes);
  const auto text = [&](const char* s) { bytes.insert(bytes.end(), s, s + 4); };
  const auto u32 = [&](uint64_t v) {
    for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<unsigned char>((v >> (8 * k)) & 0xFF));
  };
  const auto u16 = [&](unsigned v) {
    bytes.push_back(static_cast<unsigned char>(v & 0xFF));
    bytes.push_back(static_cast<unsigned char>((v >> 8) & 0xFF));
  };
  const auto rate = static_cast<uint64_t>(audio.sample_rate);
  text("RIFF");
  u32(36 + data_bytes);
  text("WAVE");
  text("fmt ");
  u32(16);
  u16(1);  // PCM
  u16(1);  // mono
  u32(rate);
  u32(rate * 2);  // bytes per second
  u16(2);         // block align
  u16(16);        // bits per sample
  text("data");
  u32(data_bytes);
  for (const int16_t s : audio.samples) u16(static_cast<uint16_t>(s));  // little endian
  write_bytes_atomically(path, bytes);
}

}  // namespace likeness::audio
