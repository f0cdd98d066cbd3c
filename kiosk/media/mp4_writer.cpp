#include "kiosk/media/mp4_writer.h"

#include <unistd.h>

#include <string>
#include <system_error>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
}

#include "avatar/common/error.h"
#include "kiosk/media/rgba_to_yuv.h"

namespace likeness::media {
namespace {

std::string av_message(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

void check(int code, const std::string& what) {
  if (code < 0) throw Error(what + ": " + av_message(code));
}

struct CodecContextDeleter {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
using CodecContext = std::unique_ptr<AVCodecContext, CodecContextDeleter>;
using Frame = std::unique_ptr<AVFrame, FrameDeleter>;
using Packet = std::unique_ptr<AVPacket, PacketDeleter>;

void validate(const Mp4Format& f, const std::filesystem::path& path) {
  const std::string where = path.string() + ": ";
  if (f.width < 16 || f.height < 16 || f.width > 8192 || f.height > 8192)
    throw Error(where + "video size " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                " is outside 16..8192");
  if (f.width % 2 != 0 || f.height % 2 != 0)
    throw Error(where + "video size " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                " must be even (H.264 in yuv420p halves both)");
  if (f.fps < 1 || f.fps > 240) throw Error(where + "frame rate " + std::to_string(f.fps) + " is outside 1..240");
  if (f.crf < 0 || f.crf > 51) throw Error(where + "crf " + std::to_string(f.crf) + " is outside 0..51");
  if (f.audio_rate != 0 && (f.audio_rate < 8000 || f.audio_rate > 96000))
    throw Error(where + "audio rate " + std::to_string(f.audio_rate) + " Hz is outside 8000..96000");
}

}  // namespace

struct Mp4Writer::Impl {
  std::filesystem::path path, temporary;
  Mp4Format format;
  AVFormatContext* container = nullptr;
  CodecContext video, audio;
  AVStream* video_stream = nullptr;
  AVStream* audio_stream = nullptr;
  Frame picture, sound;
  Packet packet{av_packet_alloc()};
  std::vector<float> pending;  // audio not yet a whole AAC frame
  int64_t frames = 0, samples_sent = 0;
  bool finished = false;

  ~Impl() {
    if (container != nullptr) {
      if (container->pb != nullptr) avio_closep(&container->pb);
      avformat_free_context(container);
    }
    if (!finished && !temporary.empty()) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
    }
  }

  std::string where() const { return path.string(); }

  // Sends one frame (nullptr: flush) and writes every packet the encoder has ready.
  void encode(AVCodecContext* codec, AVStream* stream, const AVFrame* frame) {
    check(avcodec_send_frame(codec, frame), where() + ": encoding");
    for (;;) {
      const int got = avcodec_receive_packet(codec, packet.get());
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got, where() + ": encoding");
      // x264 leaves the duration 0; the muxer would then give the last frame none and players
      // drop it. A video frame lasts one tick of its 1/fps time base.
      if (packet->duration == 0 && codec->codec_type == AVMEDIA_TYPE_VIDEO) packet->duration = 1;
      av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(container, packet.get()), where() + ": writing");
    }
  }

  void open_video() {
    const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
    if (codec == nullptr) throw Error(where() + ": FFmpeg has no libx264 encoder (install libavcodec59 from Debian)");
    video.reset(avcodec_alloc_context3(codec));
    video->width = int(format.width);
    video->height = int(format.height);
    video->time_base = AVRational{1, format.fps};
    video->framerate = AVRational{format.fps, 1};
    video->pix_fmt = AV_PIX_FMT_YUV420P;
    video->gop_size = 2 * format.fps;  // a key frame every 2 s: seeking in a player stays quick
    if (container->oformat->flags & AVFMT_GLOBALHEADER) video->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    // veryfast: export must keep up with real time on two cores; the quality is set by crf.
    av_opt_set(video->priv_data, "preset", "veryfast", 0);
    av_opt_set(video->priv_data, "crf", std::to_string(format.crf).c_str(), 0);
    check(avcodec_open2(video.get(), codec, nullptr), where() + ": opening the H.264 encoder");
    video_stream = avformat_new_stream(container, nullptr);
    if (video_stream == nullptr) throw Error(where() + ": cannot add a video stream");
    video_stream->time_base = video->time_base;
    check(avcodec_parameters_from_context(video_stream->codecpar, video.get()), where() + ": video stream");

    picture.reset(av_frame_alloc());
    picture->format = video->pix_fmt;
    picture->width = video->width;
    picture->height = video->height;
    check(av_frame_get_buffer(picture.get(), 0), where() + ": video frame");
  }

  void open_audio() {
    const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_AAC);
    if (codec == nullptr) throw Error(where() + ": FFmpeg has no AAC encoder");
    audio.reset(avcodec_alloc_context3(codec));
    audio->sample_fmt = AV_SAMPLE_FMT_FLTP;
    audio->sample_rate = format.audio_rate;
    av_channel_layout_default(&audio->ch_layout, 1);
    audio->bit_rate = 96000;
    audio->time_base = AVRational{1, format.audio_rate};
    if (container->oformat->flags & AVFMT_GLOBALHEADER) audio->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    check(avcodec_open2(audio.get(), codec, nullptr), where() + ": opening the AAC encoder");
    if (audio->frame_size <= 0) throw Error(where() + ": the AAC encoder gives no frame size");
    audio_stream = avformat_new_stream(container, nullptr);
    if (audio_stream == nullptr) throw Error(where() + ": cannot add an audio stream");
    audio_stream->time_base = audio->time_base;
    check(avcodec_parameters_from_context(audio_stream->codecpar, audio.get()), where() + ": audio stream");
    sound.reset(av_frame_alloc());
  }

  // Encodes `count` samples from `samples` as one AAC frame.
  void send_audio(const float* samples, int count) {
    sound->format = audio->sample_fmt;
    sound->sample_rate = audio->sample_rate;
    check(av_channel_layout_copy(&sound->ch_layout, &audio->ch_layout), where() + ": audio frame");
    sound->nb_samples = count;
    check(av_frame_get_buffer(sound.get(), 0), where() + ": audio frame");
    std::copy(samples, samples + count, reinterpret_cast<float*>(sound->data[0]));
    sound->pts = samples_sent;
    samples_sent += count;
    encode(audio.get(), audio_stream, sound.get());
    av_frame_unref(sound.get());
  }
};

Mp4Writer::Mp4Writer(const std::filesystem::path& path, const Mp4Format& format) : impl_(std::make_unique<Impl>()) {
  validate(format, path);
  Impl& m = *impl_;
  m.path = path;
  m.format = format;
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  // Appended piece by piece: GCC 12 at -O3 warns falsely (-Wrestrict) on "." + std::string.
  std::string name = path.filename().string();
  name.insert(name.begin(), '.');
  name += ".tmp-" + std::to_string(::getpid()) + ".mp4";
  m.temporary = dir / name;
  av_log_set_level(AV_LOG_ERROR);  // x264 and the muxer report statistics at the info level
  check(avformat_alloc_output_context2(&m.container, nullptr, "mp4", m.temporary.c_str()), m.where() + ": MP4 muxer");
  m.open_video();
  if (format.audio_rate != 0) m.open_audio();
  const int opened = avio_open(&m.container->pb, m.temporary.c_str(), AVIO_FLAG_WRITE);
  if (opened < 0) {
    m.temporary.clear();  // nothing was created
    throw Error("cannot write " + path.string() + ": " + av_message(opened));
  }
  AVDictionary* options = nullptr;
  // The index at the front: a kiosk's or browser's player starts without reading the whole file.
  av_dict_set(&options, "movflags", "+faststart", 0);
  const int header = avformat_write_header(m.container, &options);
  av_dict_free(&options);
  check(header, m.where() + ": writing the MP4 header");
}

Mp4Writer::~Mp4Writer() = default;

void Mp4Writer::add_frame(const RgbaImage& frame) {
  Impl& m = *impl_;
  if (m.finished) throw Error(m.where() + ": add_frame after finish");
  if (frame.width != m.format.width || frame.height != m.format.height || frame.pixels.size() != size_t(frame.width) * frame.height * 4)
    throw Error(m.where() + ": a " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                " frame for a " + std::to_string(m.format.width) + "x" + std::to_string(m.format.height) + " video");
  check(av_frame_make_writable(m.picture.get()), m.where() + ": video frame");
  rgba_to_yuv420p(frame.pixels.data(), int(frame.width), int(frame.height),
                  {m.picture->data[0], m.picture->data[1], m.picture->data[2], m.picture->linesize[0],
                   m.picture->linesize[1], m.picture->linesize[2]});
  m.picture->pts = m.frames++;
  m.encode(m.video.get(), m.video_stream, m.picture.get());
}

void Mp4Writer::add_audio(std::span<const int16_t> mono) {
  Impl& m = *impl_;
  if (m.finished) throw Error(m.where() + ": add_audio after finish");
  if (!m.audio) throw Error(m.where() + ": audio given to a video opened without an audio track");
  for (int16_t s : mono) m.pending.push_back(float(s) / 32768.0f);
  // Whole AAC frames are encoded from a moving start and the rest moved to the front once per
  // call: erasing each frame from the front would move the whole remainder each time, quadratic
  // in the length of one long call (a whole utterance's audio is given at once).
  const size_t frame_size = size_t(m.audio->frame_size);
  size_t start = 0;
  for (; m.pending.size() - start >= frame_size; start += frame_size)
    m.send_audio(m.pending.data() + start, int(frame_size));
  m.pending.erase(m.pending.begin(), m.pending.begin() + std::ptrdiff_t(start));
}

void Mp4Writer::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  if (m.frames == 0) throw Error(m.where() + ": no video frames were given");
  if (m.audio) {
    if (!m.pending.empty()) {
      // The encoder takes a short last frame when it says so; else the tail is padded with silence.
      if (!(m.audio->codec->capabilities & AV_CODEC_CAP_SMALL_LAST_FRAME))
        m.pending.resize(size_t(m.audio->frame_size), 0.0f);
      m.send_audio(m.pending.data(), int(m.pending.size()));
      m.pending.clear();
    }
    m.encode(m.audio.get(), m.audio_stream, nullptr);
  }
  m.encode(m.video.get(), m.video_stream, nullptr);
  check(av_write_trailer(m.container), m.where() + ": writing the MP4 index");
  check(avio_closep(&m.container->pb), m.where() + ": closing");
  std::error_code error;
  std::filesystem::rename(m.temporary, m.path, error);
  if (error) throw Error("cannot write " + m.path.string() + ": " + error.message());
  m.finished = true;
}

int64_t Mp4Writer::frames_written() const { return impl_->frames; }
const Mp4Format& Mp4Writer::format() const { return impl_->format; }

}  // namespace likeness::media
