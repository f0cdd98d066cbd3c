// The corpus timing: align-file words, lexicon phones sharing each word's interval, SIL between.
#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "avatar/eval/corpus_timing.h"
#include "tests/support/expect_error.h"

namespace likeness::eval {
namespace {

const speech::Lexicon& lexicon() {
  static const speech::Lexicon l = speech::Lexicon::parse(
      "(\"bin\" nil (((b ih n) 1)))\n(\"zero\" nil (((z ih) 1) ((r ow) 0)))\n", "planted lexicon");
  return l;
}

TEST(CorpusTiming, PhonesShareTheWordAndSilencesFillTheRest) {
  // 1000 units = 40 ms.
  const std::vector<capture::AlignedWord> words{{0, 10000, "sil"}, {10000, 25000, "bin"},
                                                {30000, 50000, "zero"}, {50000, 60000, "sil"}};
  const speech::PhoneTiming t = timing_from_align(words, lexicon(), 3.0);
  ASSERT_EQ(t.phones.size(), 10u);  // SIL B IH N SIL Z IH R OW SIL
  EXPECT_EQ(t.phones[0].phone, "SIL");
  EXPECT_DOUBLE_EQ(t.phones[0].end, 0.4);
  EXPECT_EQ(t.phones[1].phone, "B");
  EXPECT_DOUBLE_EQ(t.phones[1].start, 0.4);
  EXPECT_NEAR(t.phones[1].end, 0.6, 1e-12);  // 0.6 s of "bin" in three equal parts
  EXPECT_EQ(t.phones[2].phone, "IH");
  EXPECT_EQ(t.phones[2].stress, 1);
  EXPECT_DOUBLE_EQ(t.phones[3].end, 1.0);
  EXPECT_EQ(t.phones[4].phone, "SIL");  // the gap between the words
  EXPECT_DOUBLE_EQ(t.phones[4].start, 1.0);
  EXPECT_DOUBLE_EQ(t.phones[4].end, 1.2);
  EXPECT_EQ(t.phones[8].phone, "OW");
  EXPECT_EQ(t.phones[8].stress, 0);
  EXPECT_EQ(t.phones[9].phone, "SIL");  // the file's silence and the audio after it: one SIL
  EXPECT_DOUBLE_EQ(t.phones[9].start, 2.0);
  EXPECT_DOUBLE_EQ(t.phones[9].end, 3.0);
  EXPECT_DOUBLE_EQ(t.duration, 3.0);
  for (size_t i = 1; i < t.phones.size(); ++i) EXPECT_NEAR(t.phones[i].start, t.phones[i - 1].end, 1e-12);
}

TEST(CorpusTiming, AnUnknownWordIsNamed) {
  const std::vector<capture::AlignedWord> words{{0, 10000, "sil"}, {10000, 25000, "blorf"}};
  ASSERT_ERROR_CONTAINS(timing_from_align(words, lexicon(), 0.0), "blorf");
}

}  // namespace
}  // namespace likeness::eval
