#include "avatar/capture/track_file.h"

#include <bit>
#include <cmath>
#include <cstring>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"

namespace likeness::capture {
namespace {

constexpr size_t kMagicSize = sizeof(kTrackMagic) - 1;
constexpr uint32_t kMaxIdLength = 255;
constexpr uint32_t kMaxFrames = 1000000;

void put_u32(std::string& out, uint32_t value) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((value >> (8 * i)) & 0xffu);
}

void put_f32(std::string& out, float value) { put_u32(out, std::bit_cast<uint32_t>(value)); }

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  [[noreturn]] void fail(const std::string& cause) const {
    throw Error("track file '" + source_ + "': " + cause);
  }

  void need(size_t count, const char* what) const {
    if (bytes_.size() - pos_ < count)
      fail("truncated at byte " + std::to_string(bytes_.size()) + " while reading " + what +
           " (needs " + std::to_string(pos_ + count) + " bytes)");
  }

  std::string_view take(size_t count, const char* what) {
    need(count, what);
    const std::string_view view = bytes_.substr(pos_, count);
    pos_ += count;
    return view;
  }

  uint32_t u32(const char* what) {
    const std::string_view raw = take(4, what);
    uint32_t value = 0;
    for (int i = 0; i < 4; ++i) value |= uint32_t(static_cast<unsigned char>(raw[size_t(i)])) << (8 * i);
    return value;
  }

  float f32(const char* what) { return std::bit_cast<float>(u32(what)); }

  uint8_t u8(const char* what) { return static_cast<uint8_t>(take(1, what)[0]); }

  size_t position() const { return pos_; }
  size_t size() const { return bytes_.size(); }

 private:
  std::string_view bytes_;
  const std::string& source_;
  size_t pos_ = 0;
};

}  // namespace

std::string format_track(const ClipTrack& track) {
  const size_t frames = track.status.size();
  if (track.clip_id.empty() || track.clip_id.size() > kMaxIdLength)
    throw Error("cannot write a track for clip id '" + track.clip_id + "': its length must be 1.." +
                std::to_string(kMaxIdLength));
  if (track.points_xy.size() != frames * 2 * kPointCount)
    throw Error("cannot write the track of '" + track.clip_id + "': " +
                std::to_string(track.points_xy.size()) + " coordinates for " +
                std::to_string(frames) + " frames");
  std::string out;
  out.reserve(34 + track.clip_id.size() + frames * (1 + 8 * kPointCount));
  out.append(kTrackMagic, kMagicSize);
  put_u32(out, kTrackVersion);
  put_u32(out, static_cast<uint32_t>(track.clip_id.size()));
  out += track.clip_id;
  put_u32(out, static_cast<uint32_t>(frames));
  put_u32(out, static_cast<uint32_t>(kPointCount));
  put_f32(out, track.fps);
  for (size_t f = 0; f < frames; ++f) {
    out += static_cast<char>(track.status[f]);
    for (const float value : track.frame(static_cast<int>(f))) put_f32(out, value);
  }
  return out;
}

ClipTrack parse_track(std::string_view bytes, const std::string& source_name) {
  Reader in(bytes, source_name);
  if (bytes.size() < kMagicSize || bytes.substr(0, kMagicSize) != std::string_view(kTrackMagic, kMagicSize))
    in.fail("not a track file (the magic 'likeness-track' is missing)");
  in.take(kMagicSize, "the magic");
  const uint32_t version = in.u32("the version");
  if (version != kTrackVersion)
    in.fail("version " + std::to_string(version) + " is not supported (this build reads version " +
            std::to_string(kTrackVersion) + ")");
  const uint32_t id_length = in.u32("the clip id length");
  if (id_length == 0 || id_length > kMaxIdLength)
    in.fail("clip id length " + std::to_string(id_length) + " is outside 1.." +
            std::to_string(kMaxIdLength));
  ClipTrack track;
  track.clip_id = std::string(in.take(id_length, "the clip id"));
  for (const char c : track.clip_id)
    if (c < 0x21 || c > 0x7e) in.fail("the clip id has a non-printable byte");
  const uint32_t frames = in.u32("the frame count");
  if (frames == 0 || frames > kMaxFrames)
    in.fail("frame count " + std::to_string(frames) + " is outside 1.." + std::to_string(kMaxFrames));
  const uint32_t points = in.u32("the point count");
  if (points != uint32_t(kPointCount))
    in.fail("point count " + std::to_string(points) + " is not " + std::to_string(kPointCount));
  track.fps = in.f32("the frame rate");
  if (!std::isfinite(track.fps) || !(track.fps > 0.0f)) in.fail("frame rate is not a positive number");

  const size_t record = 1 + 8 * size_t(kPointCount);
  const size_t expected = in.position() + size_t(frames) * record;
  if (bytes.size() < expected)
    in.fail("truncated: " + std::to_string(frames) + " frames need " + std::to_string(expected) +
            " bytes, the file has " + std::to_string(bytes.size()));
  if (bytes.size() > expected)
    in.fail(std::to_string(bytes.size() - expected) + " unexpected bytes after the last frame");

  track.resize(static_cast<int>(frames));
  for (uint32_t f = 0; f < frames; ++f) {
    const uint8_t status = in.u8("a frame status");
    if (status > uint8_t(FrameStatus::kLost))
      in.fail("frame " + std::to_string(f) + ": status " + std::to_string(status) +
              " is not 0 (tracked), 1 (interpolated) or 2 (lost)");
    track.status[f] = static_cast<FrameStatus>(status);
    const std::span<float> out = track.frame(static_cast<int>(f));
    for (size_t k = 0; k < out.size(); ++k) {
      out[k] = in.f32("a point");
      if (!std::isfinite(out[k]))
        in.fail("frame " + std::to_string(f) + ", point " + std::to_string(k / 2) + ": " +
                (k % 2 == 0 ? "x" : "y") + " is not finite");
    }
  }
  return track;
}

void save_track(const ClipTrack& track, const std::filesystem::path& path) {
  const std::string bytes = format_track(track);
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

ClipTrack load_track(const std::filesystem::path& path) {
  return parse_track(read_file(path), path.string());
}

}  // namespace likeness::capture
