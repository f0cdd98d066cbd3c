// Every eSpeak name maps: the names the en-us and en voices emitted, and every name in their
// phoneme tables.
#include <gtest/gtest.h>

#include "avatar/speech/espeak_phones.h"
#include "avatar/speech/phone_set.h"

namespace likeness::speech {
namespace {

// PHONEME event names seen while synthesising the 105,901 words of festlex-cmu's cmudict-0.4 (one
// sentence each) with en-us, and a varied text (numbers, dates, money, abbreviations, symbols,
// foreign names, r-coloured vowels, syllabic consonants) with en-us and en. eSpeak NG 1.51.
const char* const kEmittedNames[] = {
    "0", "3", "3:", ";", "?", "@", "@-", "@2", "@L", "A:", "A@", "A~", "D", "E", "I", "I#", "I2",
    "N", "O", "O2", "O:", "O@", "OI", "O~", "S", "T", "U", "U@", "V", "Z", "_", "_!", "_:", "_|",
    "a", "a#", "aI", "aI3", "aI@", "aU", "aa", "b", "d", "dZ", "e@", "eI", "f", "g", "h", "i",
    "i:", "i@", "i@3", "j", "k", "l", "l#", "m", "n", "n-", "o@", "oU", "p", "r", "r-", "s", "t",
    "t#", "t2", "tS", "u:", "v", "w", "x", "z"
};

// Every phoneme mnemonic in the tables of the English voices (en-us, en, en-rp, en-sc, en-n, en-wi,
// en-wm, en-us-nyc with base and base1 beneath them), read from eSpeak NG 1.51's phontab.
const char* const kTableNames[] = {
    "", "%", "%%", ",", ",,", "'", "''", "=", "_:", "_", "_!", ":", "@", "@-", "||", "*", "1",
    "#X1", "?", "-", "_^_", "_X1", "_|", "_::", "t#", "'!", "_;_", "#@", "#a", "#e", "#i", "#o",
    "#u", "r", "a", "e", "i", ";", "o", "u", "m-", "n-", "N-", "r-", "l-", "r/", "t", "p", "k",
    "n", "R", "R2", "R3", "r\"", "l", "l/", "j", "w", "l/2", "l/3", "l^", "l.", "L/", "L", "h",
    "m", "n.", "n^", "N", "**", "r.", "b", "d", "d[", "t[", "dZ", "tS", "dZ;", "tS;", "J", "c",
    "g", "B", "f", "v", "v#", "D", "T", "z", "s", "Z", "S", "z.", "s.", "z;", "s;", "Z;", "S;",
    "J^", "C", "Q", "x", "Q^", "Q\"", "q", "l#", "X", "t2", "d#", "z#", "3", "z/2", "I2", "w#",
    "@2", "@5", "U", "@L", "a#", "a2", "aa", "A:", "E", "E#", "E2", "I", "I#", "I2#", "0", "0#",
    "02", "O2", "V", "A@", "A#", "3:", "i:", "O:", "O", "O@", "o@", "u:", "aU", "oU", "oU#", "aI",
    "eI", "OI", "e@", "i@", "i@3", "U@", "aI@", "aI3", "aU@", "IR", "VR", "o:", "A~", "O~", "e:",
    "e#", "a#2", "@#", "a/", "aI2"
};

void expect_maps(std::string_view name) {
  const EspeakPhone p = map_espeak_phone(name);
  EXPECT_TRUE(p.known) << "'" << name << "'";
  if (p.kind != EspeakPhoneKind::kSound) return;
  EXPECT_TRUE(is_cmu_phone(p.cmu[0])) << "'" << name << "' -> " << p.cmu[0];
  if (p.size() == 2) {
    EXPECT_TRUE(is_cmu_phone(p.cmu[1])) << "'" << name << "' -> " << p.cmu[1];
  }
}

TEST(EspeakPhones, EveryEmittedNameMapsToCmuPhones) {
  for (const char* name : kEmittedNames) expect_maps(name);
}

TEST(EspeakPhones, EveryTableNameMapsToCmuPhones) {
  for (const char* name : kTableNames) expect_maps(name);
  EXPECT_EQ(known_espeak_phones().size(), std::size(kTableNames));  // no more, no fewer
}

TEST(EspeakPhones, EmittedNamesThatSoundAreNotPauses) {
  for (const char* name : kEmittedNames) {
    const EspeakPhone p = map_espeak_phone(name);
    EXPECT_EQ(p.kind == EspeakPhoneKind::kPause, name[0] == '_') << name;
  }
}

std::string cmu(std::string_view name) {
  const EspeakPhone p = map_espeak_phone(name);
  if (p.kind == EspeakPhoneKind::kPause) return "SIL";
  if (p.kind == EspeakPhoneKind::kMarker) return "-";
  std::string out(p.cmu[0]);  // appended piecewise: GCC 12 -O2 warns falsely (-Wrestrict) on a + chain
  if (p.size() == 2) {
    out += ' ';
    out += p.cmu[1];
  }
  return out;
}

TEST(EspeakPhones, VowelsDiphthongsAndRColouring) {
  EXPECT_EQ(cmu("@"), "AH");
  EXPECT_EQ(cmu("a#"), "AH");
  EXPECT_EQ(cmu("V"), "AH");
  EXPECT_EQ(cmu("3:"), "ER");
  EXPECT_EQ(cmu("3"), "ER");
  EXPECT_EQ(cmu("r-"), "ER");
  EXPECT_EQ(cmu("aI"), "AY");
  EXPECT_EQ(cmu("aU"), "AW");
  EXPECT_EQ(cmu("OI"), "OY");
  EXPECT_EQ(cmu("eI"), "EY");
  EXPECT_EQ(cmu("oU"), "OW");
  EXPECT_EQ(cmu("i:"), "IY");
  EXPECT_EQ(cmu("I"), "IH");
  EXPECT_EQ(cmu("0"), "AA");
  EXPECT_EQ(cmu("aa"), "AE");
  EXPECT_EQ(cmu("A@"), "AA R");
  EXPECT_EQ(cmu("e@"), "EH R");
  EXPECT_EQ(cmu("i@3"), "IH R");
  EXPECT_EQ(cmu("o@"), "AO R");
  EXPECT_EQ(cmu("aI3"), "AY ER");
  EXPECT_EQ(cmu("i@"), "IY AH");
  EXPECT_EQ(cmu("@L"), "AH L");
  EXPECT_EQ(cmu("n-"), "AH N");
}

TEST(EspeakPhones, ConsonantsPausesAndMarkers) {
  EXPECT_EQ(cmu("t#"), "T");
  EXPECT_EQ(cmu("?"), "T");
  EXPECT_EQ(cmu("tS"), "CH");
  EXPECT_EQ(cmu("dZ"), "JH");
  EXPECT_EQ(cmu("D"), "DH");
  EXPECT_EQ(cmu("T"), "TH");
  EXPECT_EQ(cmu("N"), "NG");
  EXPECT_EQ(cmu("j"), "Y");
  EXPECT_EQ(cmu("x"), "K");
  EXPECT_EQ(cmu("_:"), "SIL");
  EXPECT_EQ(cmu("_"), "SIL");
  EXPECT_EQ(cmu("'"), "-");
  EXPECT_EQ(cmu(","), "-");
}

TEST(EspeakPhones, StopsCloseBeforeTheirReleaseButFlapsDoNot) {
  for (const char* name : {"p", "b", "t", "d", "k", "g", "tS", "dZ", "t2"})
    EXPECT_TRUE(map_espeak_phone(name).closure_before_release) << name;
  for (const char* name : {"t#", "m", "f", "s", "@", "_:"})
    EXPECT_FALSE(map_espeak_phone(name).closure_before_release) << name;
}

TEST(EspeakPhones, VowelsCarryStress) {
  for (const char* name : {"@", "a#", "aI", "3:", "A@", "n-", "@L"}) EXPECT_TRUE(is_espeak_vowel(name)) << name;
  for (const char* name : {"p", "r-", "r", "_:", "'", "zz"}) EXPECT_FALSE(is_espeak_vowel(name)) << name;
}

TEST(EspeakPhones, UnknownNamesFallBackWithoutThrowing) {
  const EspeakPhone p = map_espeak_phone("Xq9");
  EXPECT_FALSE(p.known);
  EXPECT_EQ(p.kind, EspeakPhoneKind::kSound);
  EXPECT_EQ(p.cmu[0], kUnknownEspeakPhoneFallback);
  EXPECT_TRUE(is_cmu_phone(p.cmu[0]));
  const EspeakPhone pause = map_espeak_phone("_\x01");
  EXPECT_FALSE(pause.known);
  EXPECT_EQ(pause.kind, EspeakPhoneKind::kPause);
  EXPECT_EQ(map_espeak_phone(std::string(8, '\xff')).cmu[0], kUnknownEspeakPhoneFallback);
}

}  // namespace
}  // namespace likeness::speech
