// The track file: exact round trip, and planted corruptions that must each fail with a message
// naming the file and the cause.
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "avatar/capture/track_file.h"
#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "planted_tracks.h"
#include "tests/support/expect_error.h"

namespace likeness::capture {
namespace {

namespace fs = std::filesystem;
using test::lose;
using test::planted_track;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)

// Byte offsets for the planted id "bbaf2n" (L = 6).
constexpr size_t kVersionAt = 14;
constexpr size_t kIdLengthAt = 18;
constexpr size_t kFramesAt = 28;
constexpr size_t kPointsAt = 32;
constexpr size_t kFpsAt = 36;
constexpr size_t kFirstRecordAt = 40;
constexpr size_t kRecordSize = 1 + 8 * kPointCount;

static_assert(std::endian::native == std::endian::little, "the layout test reads floats in place");

void put_u32(std::string& bytes, size_t at, uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[at + size_t(i)] = static_cast<char>((value >> (8 * i)) & 0xffu);
}

std::string parse_error(const std::string& bytes) {
  const std::string message = likeness::test::error_message([&] { parse_track(bytes, "planted.track"); }, "parse_track");
  EXPECT_EQ(message.rfind("track file 'planted.track': ", 0), 0u) << message;
  return message;
}

void expect_same(const ClipTrack& a, const ClipTrack& b) {
  EXPECT_EQ(a.clip_id, b.clip_id);
  EXPECT_EQ(a.fps, b.fps);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.points_xy, b.points_xy) << "floats must round-trip bit-exactly";
}

TEST(TrackFile, LayoutMatchesTheDocumentation) {
  const std::string bytes = format_track(planted_track(75));
  EXPECT_EQ(bytes.size(), 34 + 6 + 75 * kRecordSize);
  EXPECT_EQ(bytes.substr(0, 14), "likeness-track");
  EXPECT_EQ(bytes.substr(22, 6), "bbaf2n");
  EXPECT_EQ(static_cast<unsigned char>(bytes[kFramesAt]), 75u);
  EXPECT_EQ(static_cast<unsigned char>(bytes[kPointsAt]), 68u);
  float fps = 0;
  std::memcpy(&fps, bytes.data() + kFpsAt, 4);  // little-endian host
  EXPECT_EQ(fps, 25.0f);
  float x0 = 0;
  std::memcpy(&x0, bytes.data() + kFirstRecordAt + 1, 4);
  EXPECT_EQ(x0, 100.0f);
}

TEST(TrackFile, RoundTripThroughAFile) {
  ClipTrack track = planted_track(75);
  lose(track, 5, 2);
  track.status[40] = FrameStatus::kInterpolated;
  track.frame(3)[7] = 123.456789f;
  const fs::path path = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "capture" / "round_trip.track";
  save_track(track, path);
  expect_same(load_track(path), track);
}

TEST(TrackFile, TruncationAnywhereIsReported) {
  const std::string good = format_track(planted_track(5));
  for (const size_t keep : {size_t(0), size_t(5), size_t(14), size_t(16), kIdLengthAt + 2, size_t(24),
                            kFramesAt + 1, kPointsAt + 3, kFpsAt, kFirstRecordAt,
                            kFirstRecordAt + kRecordSize + 100, good.size() - 1}) {
    const std::string m = parse_error(good.substr(0, keep));
    if (keep < 14) {
      EXPECT_CONTAINS(m, "not a track file") << keep;
    } else {
      EXPECT_CONTAINS(m, "truncated") << keep;
    }
  }
  EXPECT_CONTAINS(parse_error(good.substr(0, good.size() - 1)),
                  "5 frames need " + std::to_string(good.size()) + " bytes, the file has " +
                      std::to_string(good.size() - 1));
}

TEST(TrackFile, HeaderCorruptions) {
  const std::string good = format_track(planted_track(5));
  std::string bad = good;
  bad[3] = 'X';
  EXPECT_CONTAINS(parse_error(bad), "magic 'likeness-track' is missing");
  bad = good;
  put_u32(bad, kVersionAt, 2);
  EXPECT_CONTAINS(parse_error(bad), "version 2 is not supported (this build reads version 1)");
  bad = good;
  put_u32(bad, kIdLengthAt, 0);
  EXPECT_CONTAINS(parse_error(bad), "clip id length 0 is outside 1..255");
  bad = good;
  bad[22] = '\n';
  EXPECT_CONTAINS(parse_error(bad), "non-printable");
  bad = good;
  put_u32(bad, kFramesAt, 0);
  EXPECT_CONTAINS(parse_error(bad), "frame count 0 is outside");
  bad = good;
  put_u32(bad, kFramesAt, 6);
  EXPECT_CONTAINS(parse_error(bad), "truncated: 6 frames need");
  bad = good;
  put_u32(bad, kPointsAt, 67);
  EXPECT_CONTAINS(parse_error(bad), "point count 67 is not 68");
  bad = good;
  put_u32(bad, kFpsAt, std::bit_cast<uint32_t>(-25.0f));
  EXPECT_CONTAINS(parse_error(bad), "frame rate is not a positive number");
  EXPECT_CONTAINS(parse_error(good + "x"), "1 unexpected bytes after the last frame");
}

TEST(TrackFile, RecordCorruptions) {
  const std::string good = format_track(planted_track(5));
  std::string bad = good;
  bad[kFirstRecordAt + 2 * kRecordSize] = 3;
  EXPECT_CONTAINS(parse_error(bad), "frame 2: status 3 is not 0 (tracked), 1 (interpolated) or 2 (lost)");
  bad = good;
  // Frame 1, point 4, y.
  put_u32(bad, kFirstRecordAt + kRecordSize + 1 + 4 * (2 * 4 + 1),
          std::bit_cast<uint32_t>(std::numeric_limits<float>::quiet_NaN()));
  EXPECT_CONTAINS(parse_error(bad), "frame 1, point 4: y is not finite");
  bad = good;
  put_u32(bad, kFirstRecordAt + 1, std::bit_cast<uint32_t>(std::numeric_limits<float>::infinity()));
  EXPECT_CONTAINS(parse_error(bad), "frame 0, point 0: x is not finite");
}

TEST(TrackFile, LoadNamesTheMissingFile) {
  const fs::path path = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "capture" / "no_such.track";
  EXPECT_ERROR_CONTAINS(load_track(path), path.string()) << "loaded";
}

TEST(TrackFile, AnUnwritableIdIsRefused) {
  ClipTrack track = planted_track(2);
  track.clip_id = std::string(256, 'a');
  EXPECT_THROW(format_track(track), Error);
  track.clip_id.clear();
  EXPECT_THROW(format_track(track), Error);
}

}  // namespace
}  // namespace likeness::capture
