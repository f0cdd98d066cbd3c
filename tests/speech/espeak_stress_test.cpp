// Stress marks from espeak_TextToPhonemes strings carried onto PHONEME event vowels.
#include <gtest/gtest.h>

#include "avatar/speech/espeak_stress.h"

namespace likeness::speech {
namespace {

std::vector<int> stresses(const std::vector<StressedPhoneme>& ps) {
  std::vector<int> out;
  for (const auto& p : ps) out.push_back(p.stress);
  return out;
}

std::vector<std::string> names(const std::vector<StressedPhoneme>& ps) {
  std::vector<std::string> out;
  for (const auto& p : ps) out.push_back(p.name);
  return out;
}

TEST(EspeakStress, ParsesMarksBeforeVowels) {
  // What eSpeak NG 1.51 en-us gives for "photograph" and "about" with ' ' as separator.
  const auto photograph = parse_espeak_phonemes("f 'oU t# @ g r ,aa f");
  EXPECT_EQ(names(photograph), (std::vector<std::string>{"f", "oU", "t#", "@", "g", "r", "aa", "f"}));
  EXPECT_EQ(stresses(photograph), (std::vector<int>{0, 1, 0, 0, 0, 0, 2, 0}));
  const auto about = parse_espeak_phonemes("a# b 'aU t");
  EXPECT_EQ(stresses(about), (std::vector<int>{0, 0, 1, 0}));
}

TEST(EspeakStress, MarksWaitForTheirVowelAndPausesGo) {
  const auto ps = parse_espeak_phonemes("'  h @ l ,,oU  _:  %w 3: l d  _|  ' b");
  EXPECT_EQ(names(ps), (std::vector<std::string>{"h", "@", "l", "oU", "w", "3:", "l", "d", "b"}));
  // The lone ' is consumed by @ (the next vowel), % (before w) makes 3: unstressed, the last ' has no vowel.
  EXPECT_EQ(stresses(ps), (std::vector<int>{0, 1, 0, 2, 0, 0, 0, 0, 0}));
}

TEST(EspeakStress, AlignsEqualSequences) {
  const std::vector<std::string> events = {"h", "@", "l", "oU", "w", "3:", "l", "d", "_:", "_"};
  const auto a = align_stress(events, parse_espeak_phonemes("h @ l 'oU  w '3: l d"));
  EXPECT_EQ(a.stress, (std::vector<int>{0, 0, 0, 1, 0, 1, 0, 0, 0, 0}));
  EXPECT_EQ(a.unmatched_vowels, 0u);
}

TEST(EspeakStress, ToleratesInsertedDroppedAndChangedVowels) {
  // Events: a vowel TextToPhonemes lacks (the extra @), one it has differently (i vs I), one missing.
  const std::vector<std::string> events = {"f", "oU", "@", "t#", "@", "g", "r", "aa", "f", "i"};
  const auto marked = parse_espeak_phonemes("f 'oU t# @ g r ,aa f 'I 'eI");
  const auto a = align_stress(events, marked);
  EXPECT_EQ(a.stress[1], 1);  // oU
  EXPECT_EQ(a.stress[7], 2);  // aa
  EXPECT_EQ(a.stress[9], 0);  // i matched nothing: unstressed
  EXPECT_EQ(a.unmatched_vowels, 2u);  // the extra @ and the i
}

TEST(EspeakStress, SameCmuVowelCounts) {
  // 0 and A: are both AA: a different allophone in synthesis keeps its stress.
  const auto a = align_stress({"b", "0", "b"}, parse_espeak_phonemes("b 'A: b"));
  EXPECT_EQ(a.stress, (std::vector<int>{0, 1, 0}));
}

TEST(EspeakStress, EmptyInputs) {
  EXPECT_TRUE(parse_espeak_phonemes("").empty());
  EXPECT_TRUE(align_stress({}, {}).stress.empty());
  const auto a = align_stress({"@", "p"}, {});
  EXPECT_EQ(a.stress, (std::vector<int>{0, 0}));
  EXPECT_EQ(a.unmatched_vowels, 1u);
}

}  // namespace
}  // namespace likeness::speech
