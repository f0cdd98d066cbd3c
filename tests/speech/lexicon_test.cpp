#include <gtest/gtest.h>

#include "avatar/speech/lexicon.h"
#include "avatar/speech/phone_set.h"
#include "tests/support/expect_error.h"

namespace likeness::speech {
namespace {

std::string joined(const Pronunciation& p) {
  std::string s;
  for (const auto& u : p.units) s += (s.empty() ? "" : " ") + u;
  return s;
}

TEST(PhoneSet, HasThePapersFiftyTwoUnits) {
  EXPECT_EQ(cmu_phones().size(), 39u);
  EXPECT_EQ(all_units().size(), 52u);
  EXPECT_EQ(unit_name("AA", 1), "AA1");
  EXPECT_EQ(unit_name("AA", 2), "AA1");  // secondary stress counts as stressed
  EXPECT_EQ(unit_name("AW", 1), "AW");   // not one of the twelve
  EXPECT_EQ(unit_name("B", 0), "B");
  EXPECT_EQ(base_phone("IY0"), "IY");
}

TEST(Lexicon, ReadsFestivalEntriesWithStress) {
  const std::string text =
      "MNCL\n"
      "(\"zero\" nil (((z ih) 1) ((r ow) 0)))\n"
      "(\"again\" nil (((ax) 0) ((g eh n) 1)))\n"
      "(\"a\" dt (((ax) 0)))\n"
      "(\"a\" n (((ey) 1)))\n";
  const Lexicon lex = Lexicon::parse(text, "planted");
  ASSERT_EQ(lex.lookup("zero").size(), 1u);
  EXPECT_EQ(joined(lex.lookup("ZERO")[0]), "Z IH1 R OW0");
  EXPECT_EQ(joined(lex.lookup("again")[0]), "AH0 G EH1 N");
  ASSERT_EQ(lex.lookup("a").size(), 2u);
  EXPECT_EQ(joined(lex.lookup("a")[0]), "AH0");
  EXPECT_EQ(joined(lex.lookup("a")[1]), "EY1");
  EXPECT_TRUE(lex.lookup("unknown").empty());
}

TEST(Lexicon, MalformedEntriesNameTheLine) {
  ASSERT_ERROR_CONTAINS(Lexicon::parse("(\"ok\" nil (((ow) 1)))\n(\"bad\" nil (((q x) 1)))\n", "planted"), "planted:2");
}

TEST(Lexicon, CoversTheGridVocabularyFromFestlexCmu) {
  const std::vector<std::string> words = {"bin", "lay", "place", "set", "blue", "green", "red", "white", "at", "by",
                                          "in", "with", "zero", "one", "two", "three", "four", "five", "six", "seven",
                                          "eight", "nine", "again", "now", "please", "soon"};
  const Lexicon lex = Lexicon::load(Lexicon::default_path(), words);
  for (const auto& w : words) EXPECT_FALSE(lex.lookup(w).empty()) << w;
  EXPECT_EQ(joined(lex.lookup("please")[0]), "P L IY1 Z");
}

}  // namespace
}  // namespace likeness::speech
