// The phones stage's cache file: an exact round trip, and damaged files refused with the line.
#include <gtest/gtest.h>

#include <filesystem>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/train/phone_stage.h"
#include "tests/support/expect_error.h"

namespace likeness::train {
namespace {

std::filesystem::path out_dir() {
  const auto dir = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "train" / "phones";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(PhoneFile, RoundTripIsExact) {
  speech::PhoneTiming timing;
  timing.phones = {{"SIL", 0, 0.0, 0.61}, {"B", 0, 0.61, 0.68}, {"IH", 1, 0.68, 0.7300000000000001}, {"SIL", 0, 0.73, 1.0}};
  timing.duration = 3.0;
  const auto path = out_dir() / "round_trip.phones";
  const std::vector<speech::TimeSpan> words = {{0.61, 0.7300000000000001}};
  save_phone_file({timing, words}, path);
  const AlignedPhones loaded = load_phone_file(path);
  const speech::PhoneTiming& back = loaded.timing;
  ASSERT_EQ(loaded.words.size(), 1u);
  EXPECT_EQ(loaded.words[0].start, 0.61);
  EXPECT_EQ(loaded.words[0].end, 0.7300000000000001);
  ASSERT_EQ(back.phones.size(), timing.phones.size());
  EXPECT_EQ(back.duration, 3.0);
  for (size_t i = 0; i < back.phones.size(); ++i) {
    EXPECT_EQ(back.phones[i].phone, timing.phones[i].phone);
    EXPECT_EQ(back.phones[i].stress, timing.phones[i].stress);
    EXPECT_EQ(back.phones[i].start, timing.phones[i].start);
    EXPECT_EQ(back.phones[i].end, timing.phones[i].end);
  }
}

// Caches written before the words were stored still load (the phones stage realigns them).
TEST(PhoneFile, VersionOneLoadsWithoutWords) {
  const auto path = out_dir() / "version1.phones";
  write_file_atomically(path, [](std::ostream& o) { o << "likeness-phones 1\nduration 1\nphones 2\nSIL 0 0 0.5\nB 0 0.5 1\n"; });
  const AlignedPhones loaded = load_phone_file(path);
  EXPECT_EQ(loaded.timing.phones.size(), 2u);
  EXPECT_TRUE(loaded.words.empty());
}

TEST(PhoneFile, DamageIsReportedWithTheLine) {
  const auto path = out_dir() / "bad.phones";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"likeness-track 1\nduration 1\nphones 1\nSIL 0 0 1\n", "bad magic"},
      {"likeness-phones 9\nduration 1\nphones 1\nSIL 0 0 1\n", "version"},
      {"likeness-phones 1\nduration 1\nphones 1\nXX 0 0 1\n", ":4: 'XX' is not a CMU phone"},
      {"likeness-phones 1\nduration 1\nphones 1\nAA 3 0 1\n", ":4: stress 3 is out of range"},
      {"likeness-phones 1\nduration 1\nphones 1\nSIL 0 0.5 0.2\n", "out of order"},
      {"likeness-phones 1\nduration 1\nphones 2\nSIL 0 0 0.5\nB 0 0.4 0.6\n", ":5: phones overlap"},
      {"likeness-phones 1\nduration 1\nphones 0\n", "phone count 0 is out of range"},
      {"likeness-phones 1\nduration 1\nphones 3\nSIL 0 0 0.5\nB 0 0.5 0.6\n", "truncated"},
      {"likeness-phones 1\nduration 1\nphones 1\nSIL 0 0 0.5\nB 0 0.5 0.6\n", "unexpected content"},
      {"likeness-phones 1\n", "duration"},
      {"likeness-phones 2\nduration 1\nphones 1\nSIL 0 0 1\n", "truncated"},
      {"likeness-phones 2\nduration 1\nphones 1\nSIL 0 0 1\nwords 2\n0 1\n", "word count 2 is out of range"},
      {"likeness-phones 2\nduration 1\nphones 2\nSIL 0 0 0.5\nB 0 0.5 1\nwords 1\n0.7 0.6\n", ":7: word times out of order"},
      {"likeness-phones 2\nduration 1\nphones 3\nSIL 0 0 0.5\nB 0 0.5 0.7\nAA 1 0.7 1\nwords 2\n0.5 1\n0.7 1\n", ":9: words overlap"},
      {"likeness-phones 2\nduration 1\nphones 1\nSIL 0 0 1\nwords 0\nextra\n", "after the last word"},
      {"likeness-phones 2\nduration 1\nphones 2\nSIL 0 0 0.5\nB 0 0.5 1\nwords 1\n0.505 1\n", ":7: a word edge is not a phone boundary"},
      {"likeness-phones 2\nduration 1\nphones 2\nSIL 0 0 0.5\nB 0 0.5 1\nwords 1\n0.5 1.2\n", ":7: a word edge is not a phone boundary"},
  };
  for (const auto& [text, cause] : cases) {
    write_file_atomically(path, [&](std::ostream& o) { o << text; });
    EXPECT_ERROR_CONTAINS(load_phone_timing(path), cause) << "file: " << text;
  }
}

}  // namespace
}  // namespace likeness::train
