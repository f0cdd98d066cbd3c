// GRID align files and ids: planted good and bad files, every code of the id, a planted corpus
// folder with one problem of each kind.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "avatar/capture/grid_corpus.h"
#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "tests/support/expect_error.h"

namespace likeness::capture {
namespace {

namespace fs = std::filesystem;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)

void parse(const std::string& text) { parse_align(text, "planted.align"); }

TEST(ParseAlign, ReadsWordsAndSilences) {
  const std::string text =
      "0 23750 sil\n23750 29500 bin\n\n29500 34000 blue\r\n34000 35000 sp\n"
      "35000 35500 at\n35500 41000 f\n41000 47250 two\n47250 53000 now\n53000 74500 sil";
  const std::vector<AlignedWord> words = parse_align(text, "good.align");
  ASSERT_EQ(words.size(), 9u);
  EXPECT_EQ(words[1].word, "bin");
  EXPECT_EQ(words[1].start, 23750);
  EXPECT_EQ(words[1].end, 29500);
  EXPECT_EQ(words[2].word, "blue") << "a CRLF line ending is accepted";
  EXPECT_TRUE(words[0].is_silence());
  EXPECT_TRUE(words[3].is_silence()) << "sp is a short pause";
  EXPECT_FALSE(words[1].is_silence());
  EXPECT_DOUBLE_EQ(words[1].start_seconds(), 0.95);
  EXPECT_EQ(spoken_words(words), (std::vector<std::string>{"bin", "blue", "at", "f", "two", "now"}));
}

TEST(ParseAlign, GapsBetweenWordsAreAllowed) {
  EXPECT_EQ(parse_align("0 100 sil\n200 300 bin\n", "gap").size(), 2u);
}

TEST(ParseAlign, BadLinesNameTheFileLineAndCause) {
  const std::string good = "0 23750 sil\n";
  EXPECT_ERROR_CONTAINS(parse(good + "23750 29500\n"), "planted.align:2:", "expected 'start end word', found 2 fields");
  EXPECT_ERROR_CONTAINS(parse(good + "23750 29500 bin extra\n"), "found 4 fields");
  EXPECT_ERROR_CONTAINS(parse(good + "23750 2950x bin\n"),
                        "planted.align:2:", "end time '2950x' is not a non-negative integer");
  EXPECT_ERROR_CONTAINS(parse("-5 100 sil\n"), "start time '-5'");
  EXPECT_ERROR_CONTAINS(parse("1.5 100 sil\n"), "start time '1.5'");
  EXPECT_ERROR_CONTAINS(parse("0 99999999999 sil\n"), "end time '99999999999'");
  EXPECT_ERROR_CONTAINS(parse(good + "23750 29500 Bin\n"), "word 'Bin' is not lower-case letters");
  EXPECT_ERROR_CONTAINS(parse(good + "29500 29500 bin\n"), "planted.align:2:", "end 29500 is not after start 29500");
  EXPECT_ERROR_CONTAINS(parse(good + "30000 29500 bin\n"), "is not after start");
}

TEST(ParseAlign, NonMonotonicTimesAreErrors) {
  EXPECT_ERROR_CONTAINS(parse("0 23750 sil\n23750 29500 bin\n29000 34000 blue\n"),
                        "planted.align:3:", "not monotonic", "'blue' starts at 29000, before 'bin' ends at 29500");
}

TEST(ParseAlign, EmptyFileIsAnError) {
  EXPECT_ERROR_CONTAINS(parse(""), "planted.align: no words");
  EXPECT_ERROR_CONTAINS(parse("\n  \n"), "no words");
}

TEST(DecodeSentence, TheDocumentedExample) {
  EXPECT_EQ(decode_sentence_text("bbaf2n"), "bin blue at f two now");
}

TEST(DecodeSentence, EveryCode) {
  EXPECT_EQ(decode_sentence_text("lgbz1a"), "lay green by z one again");
  EXPECT_EQ(decode_sentence_text("prix9p"), "place red in x nine please");
  EXPECT_EQ(decode_sentence_text("swwa5s"), "set white with a five soon");
  EXPECT_EQ(decode_sentence_text("bbaz3n"), "bin blue at z three now");
  const char* digits[] = {"zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine"};
  const std::string digit_codes = "z123456789";
  for (size_t i = 0; i < digit_codes.size(); ++i) {
    const std::string id = std::string("bba") + "f" + digit_codes[i] + "n";
    EXPECT_EQ(decode_sentence(id)[4], digits[i]) << id;
  }
  for (char letter = 'a'; letter <= 'z'; ++letter) {
    if (letter == 'w') continue;
    EXPECT_EQ(decode_sentence(std::string("bba") + letter + "2n")[3], std::string(1, letter));
  }
}

TEST(DecodeSentence, BadIdsSayWhichPosition) {
  EXPECT_ERROR_CONTAINS(decode_sentence("bbaf2"), "expected 6 characters, found 5");
  EXPECT_ERROR_CONTAINS(decode_sentence("xbaf2n"), "'x' at position 1 is not a command (b/l/p/s) code");
  EXPECT_ERROR_CONTAINS(decode_sentence("bxaf2n"), "position 2 is not a colour");
  EXPECT_ERROR_CONTAINS(decode_sentence("bbxf2n"), "position 3 is not a preposition");
  EXPECT_ERROR_CONTAINS(decode_sentence("bbaw2n"), "position 4 is not a letter (a..z without w)");
  EXPECT_ERROR_CONTAINS(decode_sentence("bbaf0n"), "position 5 is not a digit");
  EXPECT_ERROR_CONTAINS(decode_sentence("bbaf2x"), "position 6 is not an adverb");
}

TEST(CheckAlignment, MatchesAndMismatches) {
  const auto words = parse_align("0 10 sil\n10 20 bin\n20 30 blue\n30 40 at\n40 50 f\n50 60 sp\n"
                                 "60 70 two\n70 80 now\n80 90 sil\n", "a");
  EXPECT_NO_THROW(check_alignment_matches_id("bbaf2n", words));
  EXPECT_ERROR_CONTAINS(check_alignment_matches_id("bbaf3n", words),
                        "'bin blue at f two now' differ from the sentence its id codes, "
                        "'bin blue at f three now'")
      << "mismatch not found";
}

TEST(AlignUnits, OneThousandUnitsPerFrameAt25Fps) {
  EXPECT_EQ(align_units_to_frame(0, 25.0), 0);
  EXPECT_EQ(align_units_to_frame(999, 25.0), 0);
  EXPECT_EQ(align_units_to_frame(1000, 25.0), 1);
  EXPECT_EQ(align_units_to_frame(23750, 25.0), 23);
  EXPECT_EQ(align_units_to_frame(74500, 25.0), 74);
  EXPECT_EQ(align_units_to_frame(25000, 30.0), 30);
}

TEST(ReadCorpus, GoodClipsAndOneErrorPerBadFile) {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "capture" / "planted_corpus";
  fs::remove_all(dir);
  auto put = [&](const std::string& relative, const std::string& text) {
    write_file_atomically(dir / relative, [&](std::ostream& out) { out << text; });
  };
  const std::string bbaf2n = "0 10 sil\n10 20 bin\n20 30 blue\n30 40 at\n40 50 f\n50 60 two\n"
                             "60 70 now\n70 80 sil\n";
  put("video/bbaf2n.mp4", "");
  put("align/bbaf2n.align", bbaf2n);
  put("video/bbaf3n.mp4", "");  // align words say "two", the id "three"
  put("align/bbaf3n.align", bbaf2n);
  put("video/lgbz1a.mp4", "");  // bad line
  put("align/lgbz1a.align", "0 10 sil\n10 x lay\n");
  put("video/only_video.mp4", "");
  put("align/pbbc6p.align", bbaf2n);  // no video
  put("video/notes.txt", "ignored: not a .mp4");

  const Corpus corpus = read_corpus(dir);
  ASSERT_EQ(corpus.clips.size(), 1u);
  EXPECT_EQ(corpus.clips[0].id, "bbaf2n");
  EXPECT_EQ(corpus.clips[0].video, dir / "video" / "bbaf2n.mp4");
  EXPECT_EQ(corpus.clips[0].words.size(), 8u);
  ASSERT_EQ(corpus.errors.size(), 4u);
  std::string all;
  for (const CorpusFileError& e : corpus.errors) all += e.path.string() + ": " + e.reason + "\n";
  EXPECT_CONTAINS(all, "bbaf3n.align: clip 'bbaf3n': align words");
  EXPECT_CONTAINS(all, "lgbz1a.align:2: end time 'x'");
  EXPECT_CONTAINS(all, "only_video.mp4: no align file");
  EXPECT_CONTAINS(all, "pbbc6p.align: no video file");
}

TEST(ReadCorpus, MissingFolderThrows) {
  EXPECT_THROW(read_corpus(fs::path(LIKENESS_TEST_OUTPUT_DIR) / "capture" / "no_such_corpus"), Error);
}

}  // namespace
}  // namespace likeness::capture
