#pragma once
// A speaking avatar as a video file other tools read: H.264 (libx264, yuv420p) and AAC audio in
// an MP4, through FFmpeg's libraries. Frames and audio may come in any interleaving; the muxer
// orders them. The file is written under a temporary name beside the target and renamed into
// place by finish(), so a failure (or a writer destroyed without finish()) leaves whatever was
// at the target untouched.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>

#include "avatar/common/image_io.h"

namespace likeness::media {

struct Mp4Format {
  uint32_t width = 0, height = 0;  // even (yuv420p halves both); 16 .. 8192
  int fps = 30;                    // frames per second, 1 .. 240
  int crf = 20;                    // x264 constant rate factor: 0 lossless .. 51; 18-23 look clean
  int audio_rate = 0;              // Hz of the mono 16-bit audio given to add_audio; 0: no audio track
};

class Mp4Writer {
 public:
  // Opens the encoders and the temporary file. Throws likeness::Error naming the cause: a bad
  // format, an encoder FFmpeg lacks, a directory that cannot be written.
  Mp4Writer(const std::filesystem::path& path, const Mp4Format& format);
  ~Mp4Writer();  // without finish(): the temporary is removed
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // One video frame, RGBA8 of exactly the format's size; frame i is shown at i / fps.
  void add_frame(const RgbaImage& frame);
  // Audio continuing the previous call's; buffered into AAC frames.
  void add_audio(std::span<const int16_t> mono);
  // Flushes the encoders, writes the index and renames the file into place.
  void finish();

  int64_t frames_written() const;
  const Mp4Format& format() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace likeness::media
