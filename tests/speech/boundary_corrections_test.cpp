// Word-boundary corrections (avatar/speech/boundary_corrections.h): the boundaries of a planted
// alignment and their kinds, a fit that recovers planted offsets (and ignores an outlier), the
// fallbacks, an application that keeps the phone-timing contract, and the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/speech/boundary_corrections.h"
#include "tests/support/expect_error.h"

namespace likeness::speech {
namespace {

// SIL | B IH N (bin) | B L UW (blue) | SIL | AE T (at) | SIL
PhoneTiming planted_timing() {
  PhoneTiming t;
  t.phones = {{"SIL", 0, 0.0, 0.5}, {"B", 0, 0.5, 0.6},  {"IH", 1, 0.6, 0.7}, {"N", 0, 0.7, 0.8},
              {"B", 0, 0.8, 0.9},   {"L", 0, 0.9, 1.0},  {"UW", 1, 1.0, 1.1}, {"SIL", 0, 1.1, 1.3},
              {"AE", 1, 1.3, 1.4},  {"T", 0, 1.4, 1.5},  {"SIL", 0, 1.5, 2.0}};
  t.duration = 2.0;
  return t;
}
const std::vector<TimeSpan> kPlantedWords = {{0.5, 0.8}, {0.8, 1.1}, {1.3, 1.5}};

void expect_contract(const PhoneTiming& t) {
  ASSERT_FALSE(t.phones.empty());
  EXPECT_DOUBLE_EQ(t.phones.front().start, 0.0);
  EXPECT_DOUBLE_EQ(t.phones.back().end, t.duration);
  for (size_t i = 0; i < t.phones.size(); ++i) {
    EXPECT_GT(t.phones[i].end, t.phones[i].start) << i;
    if (i > 0) {
      EXPECT_DOUBLE_EQ(t.phones[i].start, t.phones[i - 1].end) << i;
    }
  }
}

TEST(WordBoundaries, EachBoundaryOnceWithItsKind) {
  const auto b = word_boundaries(planted_timing(), kPlantedWords);
  ASSERT_EQ(b.size(), 5u);
  EXPECT_EQ(b[0].kind, BoundaryKind::kOnset);
  EXPECT_EQ(b[0].phone, 1u);
  EXPECT_EQ(b[0].starts_word, 0);
  EXPECT_EQ(b[1].kind, BoundaryKind::kJunction);  // bin|blue: one point, the end of one and start of the other
  EXPECT_EQ(b[1].phone, 4u);
  EXPECT_EQ(b[1].starts_word, 1);
  EXPECT_EQ(b[1].ends_word, 0);
  EXPECT_EQ(b[2].kind, BoundaryKind::kPauseIn);
  EXPECT_EQ(b[2].phone, 7u);
  EXPECT_EQ(b[3].kind, BoundaryKind::kPauseOut);
  EXPECT_EQ(b[3].phone, 8u);
  EXPECT_EQ(b[4].kind, BoundaryKind::kOffset);
  EXPECT_EQ(b[4].phone, 10u);
  EXPECT_EQ(b[4].ends_word, 2);
}

TEST(WordBoundaries, AWordAtTheVeryStartHasNoOnsetAndAStrayEdgeIsAnError) {
  PhoneTiming t;
  t.phones = {{"B", 0, 0.0, 0.1}, {"IH", 1, 0.1, 0.2}, {"N", 0, 0.2, 0.3}};
  t.duration = 0.3;
  EXPECT_TRUE(word_boundaries(t, {{0.0, 0.3}}).empty());
  EXPECT_THROW(word_boundaries(t, {{0.05, 0.3}}), Error);
}

// Training clips whose aligner put every onset 30 ms late and every junction after N 20 ms early.
std::vector<BoundaryExample> planted_examples(int clips) {
  std::vector<BoundaryExample> out;
  for (int c = 0; c < clips; ++c) {
    BoundaryExample e{planted_timing(), kPlantedWords, kPlantedWords};
    e.truth[0].start -= 0.030;
    e.truth[0].end += 0.020;
    e.truth[1].start += 0.020;
    out.push_back(e);
  }
  // One clip the reference labelled 400 ms off at the onset: the median is not moved by it.
  out.front().truth[0].start = 0.1;
  return out;
}

TEST(BoundaryCorrections, FitRecoversPlantedOffsetsAndFallsBack) {
  int skipped = -1;
  auto examples = planted_examples(6);
  examples.push_back({planted_timing(), kPlantedWords, {{0.5, 0.8}}});  // another word count
  const BoundaryCorrections c = BoundaryCorrections::fit(examples, &skipped);
  EXPECT_EQ(skipped, 1);
  EXPECT_NEAR(c.shift(BoundaryKind::kOnset, "SIL", "B"), -0.030, 1e-12);
  EXPECT_NEAR(c.shift(BoundaryKind::kJunction, "N", "B"), 0.020, 1e-12);
  EXPECT_NEAR(c.shift(BoundaryKind::kPauseIn, "UW", "SIL"), 0.0, 1e-12);
  // An unseen pair: the kind and the word's own phone (onset: the right one), then the kind alone.
  EXPECT_NEAR(c.shift(BoundaryKind::kOnset, "NOISE_LIKE_SIL", "B"), -0.030, 1e-12);
  EXPECT_NEAR(c.shift(BoundaryKind::kJunction, "N", "K"), 0.020, 1e-12);
  EXPECT_NEAR(c.shift(BoundaryKind::kJunction, "M", "K"), 0.020, 1e-12);
  // Nothing learned for a kind: no shift.
  const BoundaryCorrections few = BoundaryCorrections::fit(planted_examples(2));
  EXPECT_TRUE(few.empty());
  EXPECT_EQ(few.shift(BoundaryKind::kOnset, "SIL", "B"), 0.0);
}

TEST(BoundaryCorrections, ApplyingTheFitRestoresTheTruthAndKeepsTheContract) {
  const auto examples = planted_examples(6);
  const BoundaryCorrections c = BoundaryCorrections::fit(examples);
  PhoneTiming t = planted_timing();
  std::vector<TimeSpan> words = kPlantedWords;
  EXPECT_EQ(c.apply(t, words), 2);  // the onset and the junction
  expect_contract(t);
  const auto& truth = examples.back().truth;
  for (size_t k = 0; k < words.size(); ++k) {
    EXPECT_NEAR(words[k].start, truth[k].start, 1e-12) << k;
    EXPECT_NEAR(words[k].end, truth[k].end, 1e-12) << k;
  }
  EXPECT_NEAR(t.phones[1].start, 0.47, 1e-12);  // the word's first phone moved with it
  EXPECT_NEAR(t.phones[3].end, 0.82, 1e-12);
  // Negative control: an empty table moves nothing.
  PhoneTiming same = planted_timing();
  std::vector<TimeSpan> same_words = kPlantedWords;
  EXPECT_EQ(BoundaryCorrections().apply(same, same_words), 0);
  EXPECT_EQ(same_words[0].start, 0.5);
}

TEST(BoundaryCorrections, AShiftPastANeighbourIsClampedToItsShortestPhone) {
  const auto path = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "speech" / "clamp.corrections";
  std::filesystem::create_directories(path.parent_path());
  write_file_atomically(path, [](std::ostream& o) {
    o << "likeness-boundary-corrections 1\nentries 1\njunction * * 300 5\n";
  });
  const BoundaryCorrections c = BoundaryCorrections::load(path);
  PhoneTiming t = planted_timing();
  std::vector<TimeSpan> words = kPlantedWords;
  EXPECT_EQ(c.apply(t, words), 1);
  expect_contract(t);
  // The junction would move to 1.1; the B after it keeps kMinPhone.
  EXPECT_NEAR(words[1].start, 0.9 - BoundaryCorrections::kMinPhone, 1e-12);
  EXPECT_NEAR(t.phones[4].end - t.phones[4].start, BoundaryCorrections::kMinPhone, 1e-12);
}

TEST(BoundaryCorrections, AnOffsetBeyondHalfASecondIsNotLearned) {
  auto examples = planted_examples(6);
  for (auto& e : examples) e.truth[0].start = e.words[0].start - 0.6;  // every onset 600 ms off
  const BoundaryCorrections c = BoundaryCorrections::fit(examples);
  EXPECT_EQ(c.shift(BoundaryKind::kOnset, "SIL", "B"), 0.0);  // no entry at any level
  EXPECT_NEAR(c.shift(BoundaryKind::kJunction, "N", "B"), 0.020, 1e-12);  // the rest is learned
  // What fit writes, load reads.
  const auto path = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "speech" / "far.corrections";
  std::filesystem::create_directories(path.parent_path());
  c.save(path);
  EXPECT_EQ(BoundaryCorrections::load(path).size(), c.size());
}

BoundaryCorrections table_of(const std::string& name, const std::string& lines) {
  const auto path = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "speech" / name;
  std::filesystem::create_directories(path.parent_path());
  write_file_atomically(path, [&](std::ostream& o) { o << "likeness-boundary-corrections 1\n" << lines; });
  return BoundaryCorrections::load(path);
}

TEST(BoundaryCorrections, SilenceKeepsSixFramesAndAShortNeighbourIsNotPushedBack) {
  // The onset moved 470 ms earlier: the leading SIL keeps kMinSilence.
  const BoundaryCorrections early = table_of("early.corrections", "entries 1\nonset * * -470 5\n");
  PhoneTiming t = planted_timing();
  std::vector<TimeSpan> words = kPlantedWords;
  EXPECT_EQ(early.apply(t, words), 1);
  EXPECT_NEAR(words[0].start, BoundaryCorrections::kMinSilence, 1e-12);
  expect_contract(t);
  // A first phone already shorter than kMinPhone: moving the onset later would have to be
  // clamped back before where it is; it stays.
  const BoundaryCorrections later = table_of("later.corrections", "entries 1\nonset * * 20 5\n");
  PhoneTiming short_b = planted_timing();
  short_b.phones[1].end = short_b.phones[2].start = 0.52;
  std::vector<TimeSpan> short_words = kPlantedWords;
  EXPECT_EQ(later.apply(short_b, short_words), 0);
  EXPECT_EQ(short_words[0].start, 0.5);
}

TEST(BoundaryCorrections, AFolderIsNotAFile) {
  const auto dir = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "speech" / "folder.corrections";
  std::filesystem::create_directories(dir);
  EXPECT_ERROR_CONTAINS(BoundaryCorrections::load(dir), "is not a file") << "a folder loaded";
}

TEST(BoundaryCorrections, FileRoundTripAndDamage) {
  const auto dir = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "speech";
  std::filesystem::create_directories(dir);
  const BoundaryCorrections c = BoundaryCorrections::fit(planted_examples(6));
  c.save(dir / "fit.corrections");
  const BoundaryCorrections back = BoundaryCorrections::load(dir / "fit.corrections");
  EXPECT_EQ(back.size(), c.size());
  EXPECT_NEAR(back.shift(BoundaryKind::kOnset, "SIL", "B"), -0.030, 1e-9);
  EXPECT_NEAR(back.shift(BoundaryKind::kJunction, "N", "B"), 0.020, 1e-9);

  const std::vector<std::pair<std::string, std::string>> cases = {
      {"likeness-phones 1\nentries 0\n", "bad magic"},
      {"likeness-boundary-corrections 2\nentries 0\n", "version"},
      {"likeness-boundary-corrections 1\nentries 1\nstart SIL B -30 5\n", ":3: unknown boundary kind 'start'"},
      {"likeness-boundary-corrections 1\nentries 1\nonset SIL XX -30 5\n", "'XX' is not a CMU phone"},
      {"likeness-boundary-corrections 1\nentries 1\nonset SIL B -900 5\n", "beyond +-500 ms"},
      {"likeness-boundary-corrections 1\nentries 1\nonset SIL B nan 5\n", "shift"},
      {"likeness-boundary-corrections 1\nentries 1\nonset SIL B -30 0\n", "count 0 is out of range"},
      {"likeness-boundary-corrections 1\nentries 2\nonset SIL B -30 5\nonset SIL B -20 5\n", ":4: a second entry"},
      {"likeness-boundary-corrections 1\nentries 2\nonset SIL B -30 5\n", "truncated"},
      {"likeness-boundary-corrections 1\nentries 0\nonset SIL B -30 5\n", "unexpected content"},
  };
  for (const auto& [text, cause] : cases) {
    write_file_atomically(dir / "bad.corrections", [&](std::ostream& o) { o << text; });
    EXPECT_ERROR_CONTAINS(BoundaryCorrections::load(dir / "bad.corrections"), cause) << "file: " << text;
  }
}

}  // namespace
}  // namespace likeness::speech
