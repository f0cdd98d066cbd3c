// PhoneTiming from planted eSpeak events: segments, pauses, stress, closures, splits, padding.
#include <gtest/gtest.h>

#include <cmath>

#include "avatar/speech/espeak_timing.h"
#include "avatar/speech/phone_set.h"

namespace likeness::speech {
namespace {

constexpr double kSample = 1.0 / kEspeakSampleRate;
const int64_t kEdge = std::llround(kEdgeSilence * kEspeakSampleRate);

EspeakPiece piece(size_t samples, std::vector<EspeakEvent> events, std::string phonemes = "") {
  EspeakPiece p;
  p.audio.assign(samples, int16_t{100});
  p.events = std::move(events);
  p.phonemes = std::move(phonemes);
  return p;
}

std::string labels(const PhoneTiming& t) {
  std::string out;
  for (const auto& p : t.phones) {
    if (!out.empty()) out += ' ';
    out += p.phone;
    if (is_vowel(p.phone)) out += std::to_string(p.stress);
  }
  return out;
}

void expect_well_formed(const TimedAudio& t) {
  ASSERT_FALSE(t.timing.phones.empty());
  EXPECT_DOUBLE_EQ(t.timing.duration, static_cast<double>(t.audio.size()) / kEspeakSampleRate);
  EXPECT_EQ(t.timing.phones.front().start, 0.0);
  EXPECT_EQ(t.timing.phones.back().end, t.timing.duration);
  EXPECT_EQ(t.timing.phones.front().phone, "SIL");
  EXPECT_EQ(t.timing.phones.back().phone, "SIL");
  EXPECT_GE(t.timing.phones.front().end, kEdgeSilence - kSample);
  EXPECT_GE(t.timing.phones.back().end - t.timing.phones.back().start, kEdgeSilence - kSample);
  for (size_t k = 0; k < t.timing.phones.size(); ++k) {
    const TimedPhone& p = t.timing.phones[k];
    EXPECT_GT(p.end, p.start) << k;
    EXPECT_TRUE(p.phone == "SIL" || is_cmu_phone(p.phone)) << p.phone;
    if (!is_vowel(p.phone)) {
      EXPECT_EQ(p.stress, 0) << p.phone;
    }
    if (k > 0) {
      EXPECT_EQ(p.start, t.timing.phones[k - 1].end) << k;
    }
    if (k > 0) {
      EXPECT_FALSE(p.phone == "SIL" && t.timing.phones[k - 1].phone == "SIL") << k;
    }
  }
}

const TimedPhone& find(const PhoneTiming& t, std::string_view phone, int nth = 0) {
  static const TimedPhone none{};
  for (const auto& p : t.phones)
    if (p.phone == phone && nth-- == 0) return p;
  ADD_FAILURE() << "no " << phone;
  return none;
}

double at(int64_t samples) { return static_cast<double>(samples) / kEspeakSampleRate; }

TEST(EspeakTiming, HelloBecomesSilencePhonesSilence) {
  // The shape of eSpeak's "Hello": speech from sample 264, a clause pause, a zero-length "_".
  const auto t = build_timed_audio({piece(8000, {{"h", 264}, {"@", 1384}, {"l", 2472}, {"oU", 4072}, {"_:", 6000}, {"_", 8000}},
                                          "h @ l 'oU")});
  expect_well_formed(t);
  EXPECT_EQ(labels(t.timing), "SIL HH AH0 L OW1 SIL");
  const int64_t front = kEdge - 264;  // padding so the leading SIL lasts kEdgeSilence
  EXPECT_DOUBLE_EQ(find(t.timing, "HH").start, kEdgeSilence);
  EXPECT_DOUBLE_EQ(find(t.timing, "AH").start, at(1384 + front));
  EXPECT_DOUBLE_EQ(find(t.timing, "OW").end, at(6000 + front));
  EXPECT_EQ(t.audio.size(), static_cast<size_t>(8000 + front + (kEdge - 2000)));
  EXPECT_EQ(t.audio.front(), 0);  // the padding is silence
  EXPECT_EQ(t.audio[static_cast<size_t>(front)], 100);
  EXPECT_EQ(t.unstressed_fallbacks, 0u);
  EXPECT_TRUE(t.unknown_phonemes.empty());
}

TEST(EspeakTiming, StopsStartAtTheirClosure) {
  // a# p @ t# @ b: p and b move kStopClosureLead earlier, the flap t# does not.
  const auto t = build_timed_audio({piece(30000, {{"_", 0}, {"a#", 3000}, {"p", 9000}, {"@", 12000}, {"t#", 15000},
                                                 {"@", 16000}, {"b", 22000}, {"_:", 26000}})});
  expect_well_formed(t);
  EXPECT_EQ(labels(t.timing), "SIL AH0 P AH0 T AH0 B SIL");
  const double shift = kEdge > 3000 ? at(kEdge - 3000) : 0.0;
  EXPECT_NEAR(find(t.timing, "P").start, at(9000) + shift - kStopClosureLead, kSample);
  EXPECT_NEAR(find(t.timing, "B").start, at(22000) + shift - kStopClosureLead, kSample);
  EXPECT_NEAR(find(t.timing, "T").start, at(15000) + shift, 1e-12);
  EXPECT_DOUBLE_EQ(find(t.timing, "AH", 0).end, find(t.timing, "P").start);  // the vowel before gave way
  EXPECT_NEAR(find(t.timing, "P").end, at(12000) + shift, 1e-12);             // the release stays
}

TEST(EspeakTiming, ClosureLeavesTheShortPhoneBeforeItsMinimum) {
  // s then t 300 samples (14 ms) later: t's closure may only take s down to kMinPhoneDuration.
  const auto t = build_timed_audio({piece(40000, {{"_", 0}, {"a", 5000}, {"s", 14000}, {"t", 14300}, {"@", 16000}, {"_:", 30000}})});
  expect_well_formed(t);
  const TimedPhone& s = find(t.timing, "S");
  EXPECT_NEAR(s.end - s.start, kMinPhoneDuration, kSample);
  EXPECT_DOUBLE_EQ(s.start, at(14000));
  EXPECT_DOUBLE_EQ(s.end, find(t.timing, "T").start);
}

TEST(EspeakTiming, StopRightAfterTheStartHasRoomInThePadding) {
  // "Peter": p is the first event, 1080 samples in. The padding leaves kEdgeSilence of SIL before
  // the closure.
  const auto t = build_timed_audio({piece(9000, {{"p", 1080}, {"i:", 1800}, {"t#", 3976}, {"3", 4872}, {"_:", 7000}},
                                          "p 'i: t# 3")});
  expect_well_formed(t);
  EXPECT_EQ(labels(t.timing), "SIL P IY1 T ER0 SIL");
  EXPECT_NEAR(find(t.timing, "P").start, kEdgeSilence, kSample);
  EXPECT_NEAR(find(t.timing, "IY").start - find(t.timing, "P").start, kStopClosureLead + at(720), kSample);
}

TEST(EspeakTiming, TwoPhoneNamesSplitTheirSegment) {
  const auto t = build_timed_audio({piece(40000, {{"_", 0}, {"k", 3000}, {"A@", 5000}, {"b", 15000}, {"V", 16000},
                                                 {"?", 18000}, {"n-", 20000}, {"_:", 30000}},
                                          "k 'A@ b 'V ? n-")});
  expect_well_formed(t);
  EXPECT_EQ(labels(t.timing), "SIL K AA1 R B AH1 T AH0 N SIL");
  const TimedPhone& aa = find(t.timing, "AA");
  const TimedPhone& r = find(t.timing, "R");
  EXPECT_NEAR((aa.end - aa.start) / (r.end - aa.start), kPairFirstShare, 1e-9);
  const TimedPhone& schwa = find(t.timing, "AH", 1);
  const TimedPhone& n = find(t.timing, "N");
  EXPECT_NEAR((schwa.end - schwa.start) / (n.end - schwa.start), kSyllabicShare, 1e-9);
}

TEST(EspeakTiming, SyllabicRMergesIntoTheErBeforeIt) {
  // eSpeak's "our": ,aU 3 r- ; and "fire": f 'aI3 r-.
  const auto our = build_timed_audio({piece(20000, {{"aU", 2000}, {"3", 6000}, {"r-", 8000}, {"_:", 12000}}, ",aU 3")});
  expect_well_formed(our);
  EXPECT_EQ(labels(our.timing), "SIL AW2 ER0 SIL");
  EXPECT_DOUBLE_EQ(find(our.timing, "ER").end, find(our.timing, "SIL", 1).start);
  const auto fire = build_timed_audio({piece(20000, {{"f", 2000}, {"aI3", 4000}, {"r-", 9000}, {"_:", 12000}}, "f 'aI3")});
  EXPECT_EQ(labels(fire.timing), "SIL F AY1 ER0 SIL");
  // Alone, r- is ER: eSpeak's "acreage" 'eI k 3 r- I dZ has it after 3, "administering" after t.
  const auto alone = build_timed_audio({piece(20000, {{"t", 2000}, {"r-", 4000}, {"I", 6000}, {"_:", 12000}})});
  EXPECT_EQ(labels(alone.timing), "SIL T ER0 IH0 SIL");
}

TEST(EspeakTiming, PiecesConcatenateAndPausesMerge) {
  const auto t = build_timed_audio({piece(10000, {{"h", 264}, {"aI", 1500}, {"_:", 6000}, {"_", 10000}}, "h 'aI"),
                                    piece(10000, {{"b", 264}, {"aI", 1500}, {"_:", 6000}, {"_", 10000}}, "b 'aI")});
  expect_well_formed(t);
  EXPECT_EQ(labels(t.timing), "SIL HH AY1 SIL B AY1 SIL");
  const int64_t front = kEdge - 264;
  EXPECT_DOUBLE_EQ(find(t.timing, "AY", 1).start, at(10000 + 1500 + front));
  EXPECT_DOUBLE_EQ(find(t.timing, "SIL", 1).start, at(6000 + front));
}

TEST(EspeakTiming, MarkersUnknownNamesAndDisorderDoNotBreakIt) {
  const auto t = build_timed_audio({piece(12000, {{"s", 9000}, {"'", 3000}, {"Zz9", 5000}, {"E", 2000}, {"_:", 99999},
                                                 {"d", -5}})});
  expect_well_formed(t);
  // Sorted: d (clamped to 0) E ' Zz9 s _: (clamped to the end, zero length).
  EXPECT_EQ(labels(t.timing), "SIL D EH0 AH0 S SIL");
  EXPECT_EQ(t.unknown_phonemes.at("Zz9"), 1u);
  EXPECT_DOUBLE_EQ(find(t.timing, "EH").end, find(t.timing, "AH").start);  // the marker's time went to E
  EXPECT_EQ(t.unstressed_fallbacks, 1u);  // no TextToPhonemes string for E
}

TEST(EspeakTiming, NoAudioIsEmpty) {
  EXPECT_TRUE(build_timed_audio({}).timing.phones.empty());
  const auto t = build_timed_audio({piece(0, {{"h", 0}})});
  EXPECT_TRUE(t.timing.phones.empty());
  EXPECT_EQ(t.timing.duration, 0.0);
  EXPECT_TRUE(t.audio.empty());
}

TEST(EspeakTiming, OnlyPausesIsOneSilence) {
  const auto t = build_timed_audio({piece(5000, {{"_:", 0}, {"_", 5000}})});
  EXPECT_EQ(labels(t.timing), "SIL");
  EXPECT_EQ(t.timing.phones.front().end, t.timing.duration);
}

}  // namespace
}  // namespace likeness::speech
