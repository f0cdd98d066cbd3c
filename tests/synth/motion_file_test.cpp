// The motion-track file: an exact round trip, and a clear error (file, line, cause) for each kind
// of corruption.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/synth/motion_track.h"
#include "avatar/synth/synthesize.h"
#include "tests/synth/planted_synth.h"
#include "tests/support/expect_error.h"
#include "tests/support/replaced_once.h"

namespace likeness::synth {
namespace {

namespace fs = std::filesystem;

MotionTrack example() {
  SynthesisOptions options;
  options.fps = 30.0;
  options.seed = 5;
  return synthesize_motion(testing::planted_set(), testing::planted_timing(), options);
}

fs::path output_dir() {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "synth";
  fs::create_directories(dir);
  return dir;
}

void expect_equal(const MotionTrack& a, const MotionTrack& b) {
  EXPECT_EQ(a.fps, b.fps);
  EXPECT_EQ(a.alphas, b.alphas);
  EXPECT_EQ(a.blink, b.blink);
  ASSERT_EQ(a.gaze.size(), b.gaze.size());
  for (size_t f = 0; f < a.gaze.size(); ++f) {
    EXPECT_EQ(a.gaze[f].yaw, b.gaze[f].yaw);
    EXPECT_EQ(a.gaze[f].pitch, b.gaze[f].pitch);
  }
  EXPECT_EQ(a.timing.duration, b.timing.duration);
  ASSERT_EQ(a.timing.phones.size(), b.timing.phones.size());
  for (size_t p = 0; p < a.timing.phones.size(); ++p) {
    EXPECT_EQ(a.timing.phones[p].phone, b.timing.phones[p].phone);
    EXPECT_EQ(a.timing.phones[p].stress, b.timing.phones[p].stress);
    EXPECT_EQ(a.timing.phones[p].start, b.timing.phones[p].start);
    EXPECT_EQ(a.timing.phones[p].end, b.timing.phones[p].end);
  }
}

TEST(MotionFile, SynthesizedTrackHasEverything) {
  const MotionTrack track = example();
  EXPECT_EQ(track.frames(), 216);  // 7.2 s at 30 fps
  EXPECT_EQ(track.modes(), 2);
  EXPECT_EQ(track.blink.size(), 216u);
  EXPECT_EQ(track.gaze.size(), 216u);
  EXPECT_EQ(track.timing.phones.size(), 4u);
  // Same seed, same track; another seed changes blinks or gaze, never the speech motion.
  expect_equal(track, example());
  SynthesisOptions other;
  other.fps = 30.0;
  other.seed = 6;
  const MotionTrack changed = synthesize_motion(testing::planted_set(), testing::planted_timing(), other);
  EXPECT_EQ(changed.alphas, track.alphas);
}

TEST(MotionFile, RoundTripIsExact) {
  MotionTrack track = example();
  track.blink[3] = 0.123456789012345678;  // values that need all their digits
  track.gaze[7] = {-12.3456789, 1e-17};
  const fs::path path = output_dir() / "round_trip.motion";
  save_motion_track(track, path);
  expect_equal(track, load_motion_track(path));
  // A track without phones (made without speech) is fine too.
  track.timing.phones.clear();
  expect_equal(track, parse_motion_track(format_motion_track(track), "no_phones"));
}

TEST(MotionFile, FormatIsVersionedText) {
  const std::string text = format_motion_track(example());
  EXPECT_EQ(text.rfind("likeness-motion 1\nfps 30\nframes 216\nmodes 2\nduration 7.2\nphones 4\nphone SIL 0 0 1.2\n", 0), 0u)
      << text.substr(0, 200);
  EXPECT_EQ(text.substr(text.size() - 4), "end\n");
}

// Expects parsing `text` to fail with an error naming `line` (when > 0) and containing `cause`.
void expect_error(const std::string& text, int line, const std::string& cause) {
  const std::string what = likeness::test::error_message([&] { parse_motion_track(text, "bad.motion"); }, cause);
  if (line > 0) {
    EXPECT_EQ(what.rfind("bad.motion:" + std::to_string(line) + ": ", 0), 0u) << what;
  }
  EXPECT_NE(what.find(cause), std::string::npos) << what;
}

// The good file with the first occurrence of `from` replaced by `to`.
std::string replaced(const std::string& from, const std::string& to) {
  return likeness::test::replaced_once(format_motion_track(example()), from, to);
}

// The good file with word `word` (0 is "frame") of frame `frame`'s line set to `value`.
std::string with_frame_word(int frame, size_t word, const std::string& value) {
  std::string text = format_motion_track(example());
  const size_t begin = text.find("\nframe " + std::to_string(frame) + " ") + 1;
  const size_t end = text.find('\n', begin);
  std::vector<std::string> words;
  for (size_t pos = begin; pos < end;) {
    const size_t next = std::min(text.find(' ', pos), end);
    words.push_back(text.substr(pos, next - pos));
    pos = next + 1;
  }
  EXPECT_LT(word, words.size());
  words.at(word) = value;
  std::string line;
  for (const std::string& w : words) line += (line.empty() ? "" : " ") + w;
  return text.replace(begin, end - begin, line);
}

TEST(MotionFile, CorruptFilesAreClearErrors) {
  // Header: lines 1-6, phones 7-10, frames 11-226, end 227 (216 frames of 2 modes).
  expect_error(replaced("likeness-motion 1", "likeness-mesh 1"), 1, "expected 'likeness-motion'");
  expect_error(replaced("likeness-motion 1", "likeness-motion 2"), 1, "version 2 is not supported");
  expect_error(replaced("fps 30", "fps 0"), 2, "frame rate");
  expect_error(replaced("fps 30", "fps nan"), 2, "not a finite number");
  expect_error(replaced("frames 216", "frames 0"), 3, "out of range");
  expect_error(replaced("modes 2", "modes two"), 4, "not an integer");
  expect_error(replaced("phone SIL 0 0 1.2", "phone XX 0 0 1.2"), 10, "phone 0 'XX' is not a CMU phone");
  expect_error(replaced("phone SIL 0 0 1.2", "phone SIL 0 0 1.1"), 10, "must be contiguous");
  expect_error(replaced("phone SIL 0 0 1.2", "phone SIL 5 0 1.2"), 7, "stress 5");
  expect_error(replaced("phone SIL 0 0 1.2", "phone SIL 0 0"), 7, "expected 4 values, found 3");
  expect_error(replaced("\nframe 1 ", "\nframe 2 "), 12, "expected frame 1, found 2");
  expect_error(replaced("\nframe 0 ", "\nframe 0 1 "), 11, "expected 6 values, found 7");
  expect_error(with_frame_word(5, 2, "inf"), 16, "frame 5 alpha: 'inf' is not a finite number");
  expect_error(with_frame_word(5, 3, "nan"), 16, "not a finite number");
  expect_error(with_frame_word(6, 4, "1.5"), 17, "frame 6: blink weight 1.5");
  expect_error(with_frame_word(7, 5, "120"), 18, "within +-90 degrees");
  expect_error(with_frame_word(7, 6, "-91"), 18, "within +-90 degrees");
  // Truncated in the frames, or just the closing line missing; content after the end.
  const std::string good = format_motion_track(example());
  expect_error(good.substr(0, good.find("\nframe 100 ") + 1), 110, "file ends early (truncated?) while expecting 'frame'");
  expect_error(replaced("\nend\n", "\n"), 226, "file ends early (truncated?) while expecting 'end'");
  expect_error(replaced("\nend\n", "\nend\nframe 216 0 0 0 0 0\n"), 228, "unexpected content after 'end'");
  expect_error("", 0, "file ends early");
  // Comments and blank lines are allowed anywhere and counted in the line numbers.
  expect_error(replaced("\nframe 215 ", "\n# a comment line\n\nframe 214 "), 228, "expected frame 215, found 214");
  EXPECT_NO_THROW(parse_motion_track(replaced("\nframe 215 ", "\n# a comment\n\nframe 215 "), "commented.motion"));
}

TEST(MotionFile, SavingAnInvalidTrackIsAnErrorAndWritesNothing) {
  MotionTrack track = example();
  track.blink[0] = 1.5;
  EXPECT_THROW(format_motion_track(track), Error);
  const fs::path path = output_dir() / "never_written.motion";
  fs::remove(path);
  EXPECT_THROW(save_motion_track(track, path), Error);
  EXPECT_FALSE(fs::exists(path));
  track = example();
  track.gaze[0].yaw = 120.0;
  EXPECT_THROW(format_motion_track(track), Error);
  track = example();
  track.blink.pop_back();
  EXPECT_THROW(format_motion_track(track), Error);
  track = example();
  track.alphas(3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(format_motion_track(track), Error);
  track = example();
  track.timing.phones[1].phone = "Q";
  EXPECT_THROW(format_motion_track(track), Error);
}

TEST(MotionFile, MissingFileIsAnError) {
  EXPECT_THROW(load_motion_track(output_dir() / "no_such_file.motion"), Error);
}

}  // namespace
}  // namespace likeness::synth
