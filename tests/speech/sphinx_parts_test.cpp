// The aligner's decoder-free parts on planted input: transcript words, stress from the lexicon,
// segments to phone timing, and the energy check + repair of the edge phones.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "avatar/common/error.h"
#include "avatar/speech/speech_edges.h"
#include "avatar/speech/sphinx_stress.h"
#include "avatar/speech/sphinx_timing.h"
#include "avatar/speech/sphinx_transcript.h"

namespace likeness::speech {
namespace {

using Words = std::vector<std::string>;

TEST(SphinxTranscript, WordsAreLowerCaseAndSplitAtAnythingElse) {
  EXPECT_EQ(transcript_words("Bin BLUE at F2, now!"), (Words{"bin", "blue", "at", "f2", "now"}));
  EXPECT_EQ(transcript_words("don't 'quote' it's"), (Words{"don't", "quote", "it's"}));
  EXPECT_EQ(transcript_words("tab\there\nnew\x01line\x7f"), (Words{"tab", "here", "new", "line"}));
  EXPECT_EQ(transcript_words("caf\xc3\xa9 ok"), (Words{"caf\xc3\xa9", "ok"}));  // UTF-8 kept
  EXPECT_EQ(transcript_words("bad\xff\xc3 bytes"), (Words{"bad", "bytes"}));      // invalid bytes split
  EXPECT_TRUE(transcript_words("  \t\n ... !! ").empty());
  EXPECT_TRUE(transcript_words(std::string_view("\0\0", 2)).empty());
  EXPECT_EQ(base_word("read(2)"), "read");
  EXPECT_EQ(base_word("read"), "read");
  EXPECT_EQ(base_word("(2)"), "(2)");
}

Pronunciation units(const Words& u) { return Pronunciation{u}; }

TEST(SphinxStress, ExactMatchThenVowelCountThenFallbackThenGuess) {
  // "record": noun REH1 K ER0 D, verb R IH0 K AO1 R D.
  const std::vector<Pronunciation> record{units({"R", "EH1", "K", "ER0", "D"}), units({"R", "IH0", "K", "AO1", "R", "D"})};
  auto s = stress_pronunciation({"R", "IH", "K", "AO", "R", "D"}, record);
  EXPECT_EQ(s.stress, (std::vector<int>{0, 0, 0, 1, 0, 0}));  // the verb's, matched exactly
  EXPECT_FALSE(s.guessed);
  s = stress_pronunciation({"R", "EH", "K", "ER", "D"}, record);
  EXPECT_EQ(s.stress, (std::vector<int>{0, 1, 0, 0, 0}));
  // A different vowel quality, same syllable count: the first entry's vowel stresses.
  s = stress_pronunciation({"R", "AH", "K", "AO", "R", "D"}, record);
  EXPECT_EQ(s.stress, (std::vector<int>{0, 1, 0, 0, 0, 0}));
  // Not in the lexicon: eSpeak's vowel stresses when their count fits, else a guess.
  s = stress_pronunciation({"B", "AH", "N", "AE", "N", "AH"}, {}, {0, 1, 0});
  EXPECT_EQ(s.stress, (std::vector<int>{0, 0, 0, 1, 0, 0}));
  EXPECT_FALSE(s.guessed);
  s = stress_pronunciation({"B", "AH", "N", "AE", "N", "AH"}, {}, {1});
  EXPECT_EQ(s.stress, (std::vector<int>{0, 1, 0, 0, 0, 0}));
  EXPECT_TRUE(s.guessed);
  // Vowels without stress variants carry no digit in the lexicon: stressed when alone.
  s = stress_pronunciation({"N", "AW"}, {units({"N", "AW"})});
  EXPECT_EQ(s.stress, (std::vector<int>{0, 1}));
  s = stress_pronunciation({"AH", "B", "AW", "T"}, {units({"AH0", "B", "AW", "T"})});
  EXPECT_EQ(s.stress, (std::vector<int>{0, 0, 1, 0}));
  s = stress_pronunciation({"B", "OY", "K", "AA", "T"}, {units({"B", "OY", "K", "AA1", "T"})});
  EXPECT_EQ(s.stress, (std::vector<int>{0, 0, 0, 1, 0}));
  // No vowel at all ("hmm"): nothing to stress, nothing guessed.
  s = stress_pronunciation({"HH", "M"}, {});
  EXPECT_EQ(s.stress, (std::vector<int>{0, 0}));
  EXPECT_FALSE(s.guessed);
}

SphinxSegment seg(const std::string& w, int a, int b) { return SphinxSegment{w, a, b, 0}; }

TEST(SphinxTiming, SegmentsBecomeContiguousPhonesWithMergedSilence) {
  const std::vector<ExpectedPhone> expected{{"B", 0, 0}, {"IH", 1, 0}, {"N", 0, 0}, {"AE", 1, 1}, {"T", 0, 1}};
  const std::vector<SphinxSegment> segs{seg("<sil>", 0, 40),   seg("<sil>", 41, 49), seg("ph_B", 50, 55),
                                        seg("ph_IH", 56, 63),  seg("ph_N", 64, 70),  seg("[NOISE]", 71, 74),
                                        seg("ph_AE", 75, 84),  seg("ph_T", 85, 90),  seg("<sil>", 91, 119)};
  const TimedWords t = timing_from_phone_segments(segs, expected, 2, 1.1953);
  const auto& ph = t.timing.phones;
  ASSERT_EQ(ph.size(), 8u);
  EXPECT_EQ(ph[0].phone, "SIL");
  EXPECT_DOUBLE_EQ(ph[0].end, 0.50);  // two <sil> segments, one SIL
  EXPECT_EQ(ph[1].phone, "B");
  EXPECT_DOUBLE_EQ(ph[1].end, 0.56);  // last frame 55 inclusive
  EXPECT_EQ(ph[2].stress, 1);
  EXPECT_EQ(ph[4].phone, "SIL");      // noise between words is SIL
  EXPECT_DOUBLE_EQ(ph.back().end, 1.1953);  // the audio's end, not the frames'
  EXPECT_DOUBLE_EQ(t.word_spans[0].first, 0.50);
  EXPECT_DOUBLE_EQ(t.word_spans[0].second, 0.71);
  EXPECT_DOUBLE_EQ(t.word_spans[1].first, 0.75);
  EXPECT_DOUBLE_EQ(t.word_spans[1].second, 0.91);
  for (size_t k = 1; k < ph.size(); ++k) EXPECT_EQ(ph[k].start, ph[k - 1].end);
}

TEST(SphinxTiming, PhonesOverTheEndAreClippedAndAMissingLeadIsSil) {
  const std::vector<ExpectedPhone> expected{{"AA", 1, 0}};
  // Starts after frame 0 (no silence segment) and ends past the audio.
  const TimedWords t = timing_from_phone_segments({seg("ph_AA", 10, 30)}, expected, 1, 0.25);
  ASSERT_EQ(t.timing.phones.size(), 2u);
  EXPECT_EQ(t.timing.phones[0].phone, "SIL");
  EXPECT_DOUBLE_EQ(t.timing.phones[0].end, 0.10);
  EXPECT_DOUBLE_EQ(t.timing.phones[1].end, 0.25);
}

TEST(SphinxTiming, ASegmentOutOfStepWithTheGrammarIsAnError) {
  const std::vector<ExpectedPhone> expected{{"B", 0, 0}, {"IH", 1, 0}};
  EXPECT_THROW(timing_from_phone_segments({seg("ph_B", 0, 5), seg("ph_AA", 6, 9)}, expected, 1, 0.1), Error);
  EXPECT_THROW(timing_from_phone_segments({seg("ph_B", 0, 5)}, expected, 1, 0.1), Error);  // one missing
}

// 16 kHz: noise at `floor` amplitude everywhere, a loud tone in [from, to).
audio::Audio planted_speech(double from, double to, double seconds = 2.0) {
  audio::Audio a{std::vector<int16_t>(static_cast<size_t>(seconds * 16000)), 16000};
  uint32_t state = 12345;
  for (size_t k = 0; k < a.samples.size(); ++k) {
    state = state * 1664525u + 1013904223u;
    const double noise = (double(state >> 16) / 65536.0 - 0.5) * 100;
    const double t = double(k) / 16000;
    const double tone = t >= from && t < to ? 8000 * std::sin(2 * std::numbers::pi * 200 * t) : 0;
    a.samples[k] = static_cast<int16_t>(std::lround(noise + tone));
  }
  return a;
}

TEST(SpeechEdges, OnsetAndOffsetFromEnergy) {
  const SpeechExtent e = speech_extent(planted_speech(0.62, 1.48));
  ASSERT_TRUE(e.found);
  EXPECT_NEAR(e.onset, 0.62, 0.011);
  EXPECT_NEAR(e.offset, 1.48, 0.011);
  EXPECT_FALSE(speech_extent(audio::Audio{std::vector<int16_t>(32000, 0), 16000}).found);  // digital silence
}

TEST(SpeechEdges, AFirstPhoneBeforeTheOnsetIsCut) {
  const SpeechExtent e = speech_extent(planted_speech(0.62, 1.48));
  // The defect: P from t = 0 into the speech. Repaired: SIL, then P from its closure (50 ms).
  PhoneTiming t{{{"P", 0, 0.0, 0.66}, {"L", 0, 0.66, 0.70}, {"EY", 1, 0.70, 1.50}, {"SIL", 0, 1.50, 2.0}}, 2.0};
  const auto repairs = repair_edge_phones(t, e);
  ASSERT_EQ(repairs.size(), 1u);
  ASSERT_EQ(t.phones.size(), 5u);
  EXPECT_EQ(t.phones[0].phone, "SIL");
  EXPECT_EQ(t.phones[1].phone, "P");
  EXPECT_NEAR(t.phones[1].start, e.onset - kEdgeStopLead, 1e-9);
  EXPECT_EQ(t.phones[0].end, t.phones[1].start);
  // The same phone after a SIL that ends too early: the SIL grows.
  PhoneTiming u{{{"SIL", 0, 0.0, 0.2}, {"L", 0, 0.2, 0.70}, {"EY", 1, 0.70, 1.50}, {"SIL", 0, 1.50, 2.0}}, 2.0};
  ASSERT_EQ(repair_edge_phones(u, e).size(), 1u);
  EXPECT_EQ(u.phones.size(), 4u);
  EXPECT_NEAR(u.phones[1].start, e.onset - kEdgeOtherLead, 1e-9);
  EXPECT_EQ(u.phones[0].end, u.phones[1].start);
  // Negative control: a first phone within kEdgeMaxLead of the onset is left as it is.
  PhoneTiming ok{{{"SIL", 0, 0.0, 0.55}, {"L", 0, 0.55, 0.70}, {"EY", 1, 0.70, 1.50}, {"SIL", 0, 1.50, 2.0}}, 2.0};
  EXPECT_TRUE(repair_edge_phones(ok, e).empty());
  EXPECT_DOUBLE_EQ(ok.phones[1].start, 0.55);
}

TEST(SpeechEdges, ALastPhonePastTheOffsetIsCut) {
  const SpeechExtent e = speech_extent(planted_speech(0.62, 1.2));
  PhoneTiming t{{{"SIL", 0, 0.0, 0.6}, {"N", 0, 0.6, 0.8}, {"AW", 1, 0.8, 2.0}}, 2.0};
  ASSERT_EQ(repair_edge_phones(t, e).size(), 1u);
  ASSERT_EQ(t.phones.size(), 4u);
  EXPECT_NEAR(t.phones[2].end, e.offset + kEdgeMaxLead, 1e-9);
  EXPECT_EQ(t.phones[3].phone, "SIL");
  EXPECT_DOUBLE_EQ(t.phones[3].end, 2.0);
}

}  // namespace
}  // namespace likeness::speech
