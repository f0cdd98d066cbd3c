#include "tests/audio/encode_with_libav.h"

#include <algorithm>
#include <stdexcept>
#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
}

namespace likeness::audio::test {
namespace {

void check(int rc, const char* what) {
  if (rc < 0) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(rc, text, sizeof text);
    throw std::runtime_error(std::string("encode_with_libav: ") + what + ": " + text);
  }
}

}  // namespace

void encode_with_libav(const std::filesystem::path& path, const std::vector<int16_t>& interleaved, int channels,
                       int sample_rate, const char* codec_name) {
  AVFormatContext* format = nullptr;
  check(avformat_alloc_output_context2(&format, nullptr, nullptr, path.c_str()), "output format");
  const AVCodec* codec = avcodec_find_encoder_by_name(codec_name);
  if (!codec) throw std::runtime_error("encode_with_libav: no encoder " + std::string(codec_name));
  AVStream* stream = avformat_new_stream(format, nullptr);
  AVCodecContext* encoder = avcodec_alloc_context3(codec);
  encoder->sample_fmt = AV_SAMPLE_FMT_S16;
  encoder->sample_rate = sample_rate;
  av_channel_layout_default(&encoder->ch_layout, channels);
  encoder->time_base = AVRational{1, sample_rate};
  check(avcodec_open2(encoder, codec, nullptr), "open encoder");
  check(avcodec_parameters_from_context(stream->codecpar, encoder), "stream parameters");
  stream->time_base = encoder->time_base;
  check(avio_open(&format->pb, path.c_str(), AVIO_FLAG_WRITE), "open file");
  check(avformat_write_header(format, nullptr), "header");

  AVFrame* frame = av_frame_alloc();
  AVPacket* packet = av_packet_alloc();
  const int frame_size = encoder->frame_size > 0 ? encoder->frame_size : 1024;
  const auto send = [&](AVFrame* f) {
    check(avcodec_send_frame(encoder, f), "send frame");
    while (avcodec_receive_packet(encoder, packet) == 0) {
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "write packet");
    }
  };
  const size_t total = interleaved.size() / static_cast<size_t>(channels);
  for (size_t at = 0; at < total; at += static_cast<size_t>(frame_size)) {
    const int count = static_cast<int>(std::min<size_t>(static_cast<size_t>(frame_size), total - at));
    frame->nb_samples = count;
    frame->format = AV_SAMPLE_FMT_S16;
    frame->sample_rate = sample_rate;
    check(av_channel_layout_copy(&frame->ch_layout, &encoder->ch_layout), "layout");
    check(av_frame_get_buffer(frame, 0), "frame buffer");
    std::copy_n(interleaved.data() + at * static_cast<size_t>(channels), static_cast<size_t>(count * channels),
                reinterpret_cast<int16_t*>(frame->data[0]));
    frame->pts = static_cast<int64_t>(at);
    send(frame);
    av_frame_unref(frame);
  }
  send(nullptr);
  check(av_write_trailer(format), "trailer");
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&encoder);
  avio_closep(&format->pb);
  avformat_free_context(format);
}

}  // namespace likeness::audio::test
