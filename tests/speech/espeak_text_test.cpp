// Text on its way to eSpeak: UTF-8 repair and sentence splitting.
#include <gtest/gtest.h>

#include "avatar/speech/espeak_text.h"

namespace likeness::speech {
namespace {

std::string join(const std::vector<std::string>& pieces) {
  std::string out;
  for (const auto& p : pieces) out += p;
  return out;
}

size_t code_points(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n;
}

TEST(EspeakText, ValidUtf8PassesUnchanged) {
  const std::string text = "Caf\xC3\xA9 na\xC3\xAFve \xE2\x82\xAC" "5, \xF0\x9F\x98\x80 ok.\n\tNext";
  const CleanText c = clean_text(text);
  EXPECT_EQ(c.text, text);
  EXPECT_EQ(c.invalid_sequences, 0u);
  EXPECT_EQ(c.control_characters, 0u);
  EXPECT_EQ(c.characters, code_points(text));
}

TEST(EspeakText, InvalidUtf8BecomesOneSpacePerRun) {
  struct Case {
    std::string raw, clean;
    size_t invalid;
  };
  const Case cases[] = {
      {"a\xFF" "b", "a b", 1},
      {"a\xFF\xFE\xFD" "b", "a b", 1},          // one run
      {"\xC3", " ", 1},                         // truncated at the end
      {"\xC0\xAF", " ", 1},                     // overlong '/'
      {"\xE0\x80\xAF", " ", 1},                 // overlong, three bytes
      {"\xED\xA0\x80", " ", 1},                 // a surrogate
      {"\xF4\x90\x80\x80", " ", 1},             // past U+10FFFF
      {"x\x80y\x80z", "x y z", 2},              // stray continuation bytes
      {"\xE2\x82" "A", " A", 1},                // sequence cut short by an ASCII letter
  };
  for (const Case& c : cases) {
    const CleanText out = clean_text(c.raw);
    EXPECT_EQ(out.text, c.clean);
    EXPECT_EQ(out.invalid_sequences, c.invalid);
    EXPECT_EQ(out.characters, code_points(out.text));
  }
}

TEST(EspeakText, ControlCharactersBecomeSpacesButLineBreaksStay) {
  static constexpr char kRaw[] = "a\0b\x1B" "c\x7F" "d\xC2\x85" "e\r\n\tf";
  const CleanText c = clean_text(std::string(kRaw, sizeof kRaw - 1));
  EXPECT_EQ(c.text, "a b c d e\r\n\tf");
  EXPECT_EQ(c.control_characters, 4u);
}

TEST(EspeakText, Blank) {
  EXPECT_TRUE(is_blank(""));
  EXPECT_TRUE(is_blank(" \n\t "));
  EXPECT_FALSE(is_blank(".."));
}

TEST(EspeakText, ShortTextIsOnePiece) {
  EXPECT_EQ(split_sentences("Hello world. How are you?", 500), std::vector<std::string>{"Hello world. How are you?"});
  EXPECT_TRUE(split_sentences("", 500).empty());
}

TEST(EspeakText, SplitsAtSentenceEndsNotAtAbbreviationsOrNumbers) {
  const std::string first = "Mr. Smith met Dr. J. Jones at 3.15 pm. ";  // 39 characters
  const std::string second = "They spoke at length! ";
  const std::string third = "Did they agree on it? Yes\xE2\x80\xA6 maybe so.";
  const auto pieces = split_sentences(first + second + third, 40);
  EXPECT_EQ(pieces, (std::vector<std::string>{first, second, third}));
  // An ellipsis ends a sentence, a dot inside a word does not.
  EXPECT_EQ(split_sentences("Yes\xE2\x80\xA6 maybe.", 6), (std::vector<std::string>{"Yes\xE2\x80\xA6 ", "maybe."}));
  EXPECT_EQ(split_sentences("See example.com now", 12).front(), "See ");
}

TEST(EspeakText, LongSentencesAreCutAtClausesThenSpaces) {
  const std::string text = "one two three, four five six seven eight nine ten eleven";
  const auto pieces = split_sentences(text, 20);
  EXPECT_EQ(join(pieces), text);
  EXPECT_EQ(pieces.front(), "one two three, ");
  for (const auto& p : pieces) EXPECT_LE(code_points(p), 20u) << p;
  const std::string unbroken(45, 'x');
  const auto cut = split_sentences(unbroken, 20);
  EXPECT_EQ(cut, (std::vector<std::string>{std::string(20, 'x'), std::string(20, 'x'), std::string(5, 'x')}));
}

TEST(EspeakText, CutsNeverSplitACodePoint) {
  std::string text;
  for (int k = 0; k < 30; ++k) text += "\xC3\xA9";  // é
  const auto pieces = split_sentences(text, 7);
  EXPECT_EQ(join(pieces), text);
  for (const auto& p : pieces) {
    EXPECT_LE(code_points(p), 7u);
    EXPECT_EQ(clean_text(p).invalid_sequences, 0u);
  }
}

TEST(EspeakText, ManySentencesPackIntoFewPieces) {
  std::string text;
  for (int k = 0; k < 100; ++k) text += "This is sentence number " + std::to_string(k) + ". ";
  const auto pieces = split_sentences(text, 500);
  EXPECT_EQ(join(pieces), text);
  EXPECT_LE(pieces.size(), code_points(text) / 400 + 1);
  for (const auto& p : pieces) {
    EXPECT_LE(code_points(p), 500u);
    EXPECT_EQ(p.substr(p.size() - 2), ". ");  // ends at a sentence end
  }
}

}  // namespace
}  // namespace likeness::speech
