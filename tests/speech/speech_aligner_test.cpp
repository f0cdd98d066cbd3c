// SpeechAligner on audio whose phone times are known: eSpeak NG's own speech, whose PHONEME
// events are the planted truth, and the bad input a user can hand in.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>

#include "avatar/common/error.h"
#include "avatar/speech/espeak_synthesizer.h"
#include "avatar/speech/speech_aligner.h"
#include "avatar/speech/sphinx_transcript.h"
#include "tests/speech/alignment_checks.h"
#include "tests/support/expect_error.h"

namespace likeness::speech {
namespace {

const SpeechAligner& aligner() {
  static const SpeechAligner a;  // the models load once for the whole executable
  return a;
}

// eSpeak with its raw event times: every phone starts at its PHONEME event, stops at their
// release (closure_lead 0), so the truth is what eSpeak itself reported.
const EspeakSynthesizer& raw_espeak() {
  static const EspeakSynthesizer s([] {
    EspeakOptions o;
    o.timing.closure_lead = 0.0;
    return o;
  }());
  return s;
}

audio::Audio to_audio(const SynthesizedSpeech& s) { return audio::Audio{s.audio, s.sample_rate}; }

bool is_stop(const std::string& p) { return p == "P" || p == "B" || p == "T" || p == "D" || p == "K" || p == "G"; }

// Phone-boundary errors (aligned - eSpeak) where the two phone sequences agree on both sides of
// a boundary (a longest common subsequence pairs them: the dictionaries differ in places).
// Boundaries into a stop are kept apart: eSpeak marks the release, the acoustic model's stop
// includes its closure, so those start earlier by the closure's length by design.
struct BoundaryErrors {
  std::vector<double> plain, into_stop;
};

BoundaryErrors boundary_errors(const PhoneTiming& truth, const PhoneTiming& aligned) {
  const auto& a = truth.phones;
  const auto& b = aligned.phones;
  std::vector<std::vector<int>> lcs(a.size() + 1, std::vector<int>(b.size() + 1, 0));
  for (size_t i = a.size(); i-- > 0;)
    for (size_t j = b.size(); j-- > 0;)
      lcs[i][j] = a[i].phone == b[j].phone ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  std::vector<std::pair<size_t, size_t>> pairs;
  for (size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    if (a[i].phone == b[j].phone) {
      pairs.emplace_back(i++, j++);
    } else if (lcs[i + 1][j] >= lcs[i][j + 1]) {
      ++i;
    } else {
      ++j;
    }
  }
  BoundaryErrors out;
  for (size_t k = 1; k < pairs.size(); ++k) {
    const auto [i, j] = pairs[k];
    if (pairs[k - 1].first + 1 != i || pairs[k - 1].second + 1 != j) continue;  // not the same boundary
    (is_stop(a[i].phone) ? out.into_stop : out.plain).push_back(b[j].start - a[i].start);
  }
  return out;
}

TEST(SpeechAligner, RecoversEspeakPhoneTimes) {
  const std::vector<std::string> sentences{
      "the quick brown fox jumps over the lazy dog",
      "she sells sea shells by the sea shore every morning",
      "please call stella and ask her to bring these things with her from the store",
      "my father moved to a big city when he was young"};
  std::vector<double> plain, into_stop;
  for (const auto& text : sentences) {
    const SynthesizedSpeech s = raw_espeak().synthesize(text);
    const SpeechAlignment r = aligner().align(to_audio(s), text);
    test::expect_contract(r, s.timing.duration);
    EXPECT_EQ(r.transcript, text);
    ASSERT_EQ(r.words.size(), transcript_words(text).size());
    const BoundaryErrors e = boundary_errors(s.timing, r.timing);
    plain.insert(plain.end(), e.plain.begin(), e.plain.end());
    into_stop.insert(into_stop.end(), e.into_stop.begin(), e.into_stop.end());
  }
  std::vector<double> abs_plain;
  for (const double e : plain) abs_plain.push_back(std::abs(e));
  const double median = test::quantile(abs_plain, 0.5), p90 = test::quantile(abs_plain, 0.9);
  const double stop_median = test::quantile(into_stop, 0.5);
  std::cout << "eSpeak boundaries: " << plain.size() << " compared, |error| median " << median * 1000 << " ms, p90 "
            << p90 * 1000 << " ms; into stops (closure vs release) " << into_stop.size() << ", signed median "
            << stop_median * 1000 << " ms\n";
  ASSERT_GT(plain.size(), 80u);  // most boundaries were comparable
  EXPECT_LE(median, 0.030);      // the target for eSpeak's own speech: 30 ms median
  EXPECT_LE(p90, 0.060);
  // Stops start at their closure: before eSpeak's release, by less than a long closure.
  EXPECT_LT(stop_median, -0.005);
  EXPECT_GT(stop_median, -0.120);
}

TEST(SpeechAligner, TheSameSpeechUnderAnotherTranscriptIsRefused) {
  const SynthesizedSpeech s = raw_espeak().synthesize("the quick brown fox jumps over the lazy dog");
  EXPECT_NO_THROW(aligner().align(to_audio(s), "the quick brown fox jumps over the lazy dog"));  // control
  for (const char* wrong : {"please give me a cup of tea with milk", "seven", "one two three four five six seven eight nine"}) {
    EXPECT_ERROR_CONTAINS(aligner().align(to_audio(s), wrong), "does not fit") << wrong;
  }
}

TEST(SpeechAligner, SilentAudioIsAnError) {
  const audio::Audio zeros{std::vector<int16_t>(32000, 0), 16000};
  EXPECT_ERROR_CONTAINS(aligner().align(zeros, "hello world"), "silent");
  EXPECT_ERROR_CONTAINS(aligner().align(zeros, ""), "silent");
  audio::Audio hiss{std::vector<int16_t>(32000), 16000};
  for (size_t k = 0; k < hiss.samples.size(); ++k) hiss.samples[k] = static_cast<int16_t>((k * 7919) % 61 - 30);
  EXPECT_ERROR_CONTAINS(aligner().align(hiss, "hello world"), "silent");
}

TEST(SpeechAligner, NoTranscriptAndNothingRecognisedIsAnError) {
  // Loud, but not speech: a steady 1 kHz tone and white noise. Recognition hears no words.
  audio::Audio tone{std::vector<int16_t>(32000), 16000}, noise{std::vector<int16_t>(32000), 16000};
  uint32_t state = 1;
  for (size_t k = 0; k < tone.samples.size(); ++k) {
    tone.samples[k] = static_cast<int16_t>(std::lround(8000 * std::sin(2 * 3.14159265358979 * 1000 * double(k) / 16000)));
    state = state * 1664525u + 1013904223u;
    noise.samples[k] = static_cast<int16_t>((static_cast<int>(state >> 20) - 2048) / 8);
  }
  for (const audio::Audio* a : {&tone, &noise}) {
    EXPECT_ERROR_CONTAINS(aligner().align(*a, " \t\n "), "found no words");
  }
}

TEST(SpeechAligner, AudioTooShortForItsTranscriptIsAnError) {
  const SynthesizedSpeech s = raw_espeak().synthesize("hello");
  EXPECT_ERROR_CONTAINS(
      aligner().align(to_audio(s), "hello this is a far longer sentence than the audio could ever hold in it"),
      "too short");
  EXPECT_ERROR_CONTAINS(aligner().align(audio::Audio{std::vector<int16_t>(800, 1000), 16000}, "hi"), "too short");
  EXPECT_ERROR_CONTAINS(aligner().align(audio::Audio{{1, 2, 3}, 0}, "hi"), "sample rate");
}

TEST(SpeechAligner, UnknownWordsArePronouncedByEspeakWithAWarning) {
  const std::string text = "the glorptastic fox jumps";
  const SynthesizedSpeech s = raw_espeak().synthesize(text);
  const SpeechAlignment r = aligner().align(to_audio(s), text);
  test::expect_contract(r, s.timing.duration);
  ASSERT_EQ(r.words.size(), 4u);
  EXPECT_EQ(r.words[1].word, "glorptastic");
  bool warned = false;
  for (const auto& w : r.warnings) warned = warned || (w.find("glorptastic") != std::string::npos && w.find("eSpeak") != std::string::npos);
  EXPECT_TRUE(warned);
  // Its span is where eSpeak said the word was: between "the" and "fox".
  EXPECT_GT(r.words[1].end - r.words[1].start, 0.3);
}

TEST(SpeechAligner, ControlCharactersAndPunctuationSeparateWords) {
  const std::string text = "the quick brown fox";
  const SynthesizedSpeech s = raw_espeak().synthesize(text);
  const SpeechAlignment clean = aligner().align(to_audio(s), text);
  const SpeechAlignment messy = aligner().align(to_audio(s), "The\x01quick,\tBROWN\x7f\x1b fox!\n");
  EXPECT_EQ(messy.transcript, clean.transcript);
  ASSERT_EQ(messy.timing.phones.size(), clean.timing.phones.size());
  for (size_t k = 0; k < clean.timing.phones.size(); ++k) EXPECT_EQ(messy.timing.phones[k].start, clean.timing.phones[k].start);
}

TEST(SpeechAligner, StressComesFromTheLexicon) {
  const std::string text = "a banana for the record";
  const SynthesizedSpeech s = raw_espeak().synthesize(text);
  const SpeechAlignment r = aligner().align(to_audio(s), text);
  std::string vowels;
  for (const auto& p : r.timing.phones)
    if (is_vowel(p.phone)) vowels += p.phone + std::to_string(p.stress) + " ";
  // banana: AH0 N AE1 N AH0 (festlex-cmu); record: noun or verb, either has one stressed vowel.
  EXPECT_NE(vowels.find("AH0 AE1 AH0"), std::string::npos) << vowels;
}

}  // namespace
}  // namespace likeness::speech
