// eSpeak NG end to end: audio and phones agree, stress and bilabials land where they should,
// and awkward input never takes the test process down.
#include <gtest/gtest.h>

#include <future>
#include <latch>
#include <random>

#include "avatar/common/error.h"
#include "avatar/speech/espeak_synthesizer.h"
#include "avatar/speech/phone_set.h"
#include "tests/support/expect_error.h"

namespace likeness::speech {
namespace {

const EspeakSynthesizer& synthesizer() {
  static const EspeakSynthesizer s;  // en-us, 175 words per minute
  return s;
}

std::vector<std::string> phones_of(const SynthesizedSpeech& s) {
  std::vector<std::string> out;
  for (const auto& p : s.timing.phones) out.push_back(p.phone);
  return out;
}

std::string labels(const SynthesizedSpeech& s) {
  std::string out;
  for (const auto& p : s.timing.phones) {
    if (!out.empty()) out += ' ';
    out += p.phone;
    if (is_vowel(p.phone)) out += std::to_string(p.stress);
  }
  return out;
}

// The stresses of the vowels, in order, skipping nothing.
std::vector<int> vowel_stress(const SynthesizedSpeech& s) {
  std::vector<int> out;
  for (const auto& p : s.timing.phones)
    if (is_vowel(p.phone)) out.push_back(p.stress);
  return out;
}

void expect_consistent(const SynthesizedSpeech& s) {
  EXPECT_EQ(s.sample_rate, 22050);
  ASSERT_FALSE(s.timing.phones.empty());
  EXPECT_DOUBLE_EQ(s.timing.duration, static_cast<double>(s.audio.size()) / s.sample_rate);
  EXPECT_EQ(s.timing.phones.front().start, 0.0);
  EXPECT_DOUBLE_EQ(s.timing.phones.back().end, s.timing.duration);  // audio length = last phone end
  EXPECT_EQ(s.timing.phones.front().phone, "SIL");
  EXPECT_EQ(s.timing.phones.back().phone, "SIL");
  for (size_t k = 0; k < s.timing.phones.size(); ++k) {
    const TimedPhone& p = s.timing.phones[k];
    EXPECT_GT(p.end, p.start) << k << " " << p.phone;
    if (k > 0) {
      EXPECT_EQ(p.start, s.timing.phones[k - 1].end) << k;  // contiguous
    }
    EXPECT_TRUE(p.phone == "SIL" || is_cmu_phone(p.phone)) << p.phone;
    EXPECT_TRUE(p.stress >= 0 && p.stress <= 2);
    if (!is_vowel(p.phone)) {
      EXPECT_EQ(p.stress, 0) << p.phone;
    }
  }
}

TEST(EspeakSynthesizer, HelloWorld) {
  const SynthesizedSpeech s = synthesizer().synthesize("Hello world");
  expect_consistent(s);
  EXPECT_EQ(labels(s), "SIL HH AH0 L OW1 W ER1 L D SIL");
  EXPECT_GT(s.timing.duration, 0.6);
  EXPECT_LT(s.timing.duration, 2.5);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  // Speech between the silences: the audio is not all zeros there.
  const auto& hh = s.timing.phones[1];
  int peak = 0;
  for (size_t i = static_cast<size_t>(hh.start * s.sample_rate); i < s.audio.size(); ++i)
    peak = std::max(peak, std::abs(int{s.audio[i]}));
  EXPECT_GT(peak, 1000);
}

TEST(EspeakSynthesizer, BilabialsAndTheirClosures) {
  const SynthesizedSpeech s = synthesizer().synthesize("Bob bought a map, maybe a pump.");
  expect_consistent(s);
  const auto phones = phones_of(s);
  EXPECT_EQ(std::count(phones.begin(), phones.end(), "B"), 4);  // Bob bought maybe
  EXPECT_EQ(std::count(phones.begin(), phones.end(), "M"), 3);  // map maybe pump
  EXPECT_EQ(std::count(phones.begin(), phones.end(), "P"), 3);  // map pump
  EXPECT_EQ(phones[1], "B");
  // "pump": P AH1 M P, and every P and B starts at least kStopClosureLead before the next phone
  // unless the phone before it had to keep its minimum.
  const std::string text = labels(s);
  EXPECT_NE(text.find("P AH1 M P"), std::string::npos) << text;
  for (size_t k = 1; k < s.timing.phones.size(); ++k) {
    const auto& p = s.timing.phones[k];
    if (p.phone != "P" && p.phone != "B") continue;
    const auto& prev = s.timing.phones[k - 1];
    EXPECT_TRUE(p.end - p.start > kStopClosureLead - 1e-3 || prev.end - prev.start < kMinPhoneDuration + 1e-3)
        << k << " " << p.phone << " " << p.end - p.start;
  }
  // Before the first P's release (in "map") its closure is silent audio (eSpeak measured: 35 ms),
  // inside the kStopClosureLead the P now starts with.
  for (size_t k = 1; k < s.timing.phones.size(); ++k) {
    if (s.timing.phones[k].phone != "P") continue;
    const double release = s.timing.phones[k].start + kStopClosureLead;
    int peak = 0;
    for (auto i = static_cast<size_t>((release - 0.030) * s.sample_rate); i < static_cast<size_t>((release - 0.005) * s.sample_rate); ++i)
      peak = std::max(peak, std::abs(int{s.audio[i]}));
    EXPECT_LT(peak, 100) << "closure before the release of P at " << release;
    break;
  }
}

TEST(EspeakSynthesizer, LexicalStress) {
  const SynthesizedSpeech about = synthesizer().synthesize("about");
  expect_consistent(about);
  EXPECT_EQ(labels(about), "SIL AH0 B AW1 T SIL");
  const SynthesizedSpeech photograph = synthesizer().synthesize("photograph");
  EXPECT_EQ(labels(photograph), "SIL F OW1 T AH0 G R AE2 F SIL");
  const SynthesizedSpeech photography = synthesizer().synthesize("photography");
  EXPECT_EQ(vowel_stress(photography), (std::vector<int>{0, 1, 0, 0}));  // pho-TO-gra-phy
  const SynthesizedSpeech banana = synthesizer().synthesize("banana");
  EXPECT_EQ(vowel_stress(banana), (std::vector<int>{0, 1, 0}));
  for (const auto* s : {&about, &photograph, &photography, &banana}) EXPECT_TRUE(s->warnings.empty());
}

TEST(EspeakSynthesizer, RColouredAndSyllabic) {
  const SynthesizedSpeech s = synthesizer().synthesize("our fire car button");
  expect_consistent(s);
  std::string phones;
  for (const auto& p : phones_of(s)) phones += p + " ";
  // eSpeak's ,aU 3 r- / f 'aI3 r- / k 'A@ / b 'V ? n-: each r- merges into the ER before it.
  EXPECT_EQ(phones, "SIL AW ER F AY ER K AA R B AH T AH N SIL ");
  const std::string text = labels(s);
  EXPECT_NE(text.find("F AY1 ER0"), std::string::npos) << text;
  EXPECT_NE(text.find("K AA1 R"), std::string::npos) << text;
  EXPECT_NE(text.find("B AH1 T AH0 N"), std::string::npos) << text;
}

TEST(EspeakSynthesizer, RateChangesTheLength) {
  const EspeakSynthesizer slow(EspeakOptions{.voice = "en-us", .words_per_minute = 100});
  const EspeakSynthesizer fast(EspeakOptions{.voice = "en-us", .words_per_minute = 300});
  const double a = slow.synthesize("The quick brown fox jumps over the lazy dog.").timing.duration;
  const double b = fast.synthesize("The quick brown fox jumps over the lazy dog.").timing.duration;
  EXPECT_GT(a, 1.8 * b) << a << " " << b;
}

TEST(EspeakSynthesizer, OtherVoiceAndBadOptions) {
  const EspeakSynthesizer british(EspeakOptions{.voice = "en"});
  const SynthesizedSpeech s = british.synthesize("Hello world");
  expect_consistent(s);
  EXPECT_TRUE(s.warnings.empty());
  const auto construct = [](EspeakOptions o) { EspeakSynthesizer{std::move(o)}; };
  // eSpeak's TextToPhonemes crashes without a voice; the voice is checked first.
  EXPECT_ERROR_CONTAINS(construct({.voice = "no-such-voice"}), "has no voice 'no-such-voice'");
  EXPECT_ERROR_CONTAINS(construct({.voice = "en gb"}), "not a voice name");
  EXPECT_ERROR_CONTAINS(construct({.voice = "en-us", .words_per_minute = 20}), "outside 80 to 450");
}

TEST(EspeakSynthesizer, AwkwardInputNeverCrashes) {
  // eSpeak issues #1277/#1271 (text ending in ".."), abbreviations, numbers, symbols, SSML-ish and
  // phoneme-ish text (both off), invalid bytes, controls.
  const std::vector<std::string> inputs = {
      "..", "Hello world..", "Mr.. Smith..", "...", "?!", "e.g. 3.14 and 1,000,000 and $5.99 on 12/25/2024",
      "<speak>not SSML</speak> [[h@l'oU]]", "a\xFF\xFEz \xC0\xAF \xED\xA0\x80", std::string("x\0y\x1B", 4), "\xE2\x80\xA6",
      "I.B.M. U.S.A. Dr.Who St.Paul", "ok."};
  for (const std::string& text : inputs) {
    SynthesizedSpeech s;
    EXPECT_NO_THROW(s = synthesizer().synthesize(text)) << text;
    if (!s.timing.phones.empty()) expect_consistent(s);
  }
  const SynthesizedSpeech invalid = synthesizer().synthesize("a\xFF\xFEz");
  ASSERT_FALSE(invalid.warnings.empty());
  EXPECT_NE(invalid.warnings.front().find("1 invalid UTF-8 sequence replaced"), std::string::npos);
}

TEST(EspeakSynthesizer, BlankTextIsEmptySpeech) {
  for (const char* text : {"", " ", "\n\t"}) {
    const SynthesizedSpeech s = synthesizer().synthesize(text);
    EXPECT_TRUE(s.audio.empty());
    EXPECT_TRUE(s.timing.phones.empty());
    EXPECT_EQ(s.timing.duration, 0.0);
  }
}

std::string random_printable(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> c(0x20, 0x7E);
  std::string out;
  for (size_t k = 0; k < n; ++k) out += static_cast<char>(c(rng));
  return out;
}

TEST(EspeakSynthesizer, TooLongIsAClearError) {
  ASSERT_ERROR_CONTAINS(synthesizer().synthesize(random_printable(3000, 1)),
                        "has 3000 characters; EspeakSynthesizer takes at most 2000 per call")
      << "3000 characters were accepted";
}

TEST(EspeakSynthesizer, RandomPrintableTextSplitIntoPieces) {
  // Over kPieceCharacters, so it goes to eSpeak in pieces; symbols are spoken as words.
  const SynthesizedSpeech s = synthesizer().synthesize(random_printable(700, 2));
  expect_consistent(s);
  EXPECT_GT(s.timing.duration, 10.0);
  for (const auto& w : s.warnings) ADD_FAILURE() << w;
}

TEST(EspeakSynthesizer, LongTextAcrossPieces) {
  std::string text;
  for (int k = 0; text.size() < 1900; ++k) text += "Sentence " + std::to_string(k) + " is about a photograph. ";
  const SynthesizedSpeech s = synthesizer().synthesize(text);
  expect_consistent(s);
  const auto phones = phones_of(s);
  EXPECT_GT(std::count(phones.begin(), phones.end(), "F"), 2 * 40);  // every "photograph" said
}

// Eight calls at once on a synthesizer with at most `max_workers` worker processes: each must say
// what a serial call says, and no more workers may have been alive at once than the bound.
void expect_concurrent_calls_agree(int max_workers) {
  const std::vector<std::string> texts = {"Hello world.", "Peter picked a pepper.", "About a photograph.",
                                          "Bob bought a big blue balloon."};
  // The serial answers first, so that no synthesizer starts (forks) while the threads run.
  std::vector<SynthesizedSpeech> serial;
  for (const auto& t : texts) serial.push_back(synthesizer().synthesize(t));
  const EspeakSynthesizer bounded(EspeakOptions{.max_workers = max_workers});
  std::vector<std::future<SynthesizedSpeech>> running;
  for (int round = 0; round < 2; ++round)
    for (const auto& t : texts)
      running.push_back(std::async(std::launch::async, [&bounded, &t] { return bounded.synthesize(t); }));
  for (size_t k = 0; k < running.size(); ++k) {
    const SynthesizedSpeech parallel = running[k].get();
    EXPECT_EQ(parallel.audio, serial[k % texts.size()].audio) << k;
    EXPECT_EQ(labels(parallel), labels(serial[k % texts.size()])) << k;
  }
  EXPECT_LE(bounded.peak_workers(), max_workers);
  EXPECT_GE(bounded.peak_workers(), 1);
}

TEST(EspeakSynthesizer, ConcurrentCallsOnOneWorkerAgreeWithSerialOnes) {
  // Every call waits for the one worker: the queue, and no fork while the other threads run, so
  // this one runs under AddressSanitizer too.
  expect_concurrent_calls_agree(1);
}

TEST(EspeakSynthesizer, ConcurrentCallsAgreeWithSerialOnesAndKeepTheBound) {
#if defined(__SANITIZE_ADDRESS__)
  // Calls that find no idle worker fork a new one from this threaded process; under
  // AddressSanitizer a fork while another thread is inside the sanitizer's allocator can leave the
  // child waiting on a lock forever (seen in CI when every call forked: the child was killed at
  // the 30 s timeout). The plain build runs this test; the one-worker test above runs in both.
  GTEST_SKIP() << "fork from concurrent threads is not reliable under AddressSanitizer";
#endif
  expect_concurrent_calls_agree(2);
  // With room for all eight the same burst starts more than two workers, so the check above
  // fails without the bound (a negative control).
  // The calls start together (a latch) and each says a few sentences, so that they overlap
  // even on a loaded machine.
  const EspeakSynthesizer wide(EspeakOptions{.max_workers = 8});
  std::string text;
  for (int k = 0; k < 6; ++k) text += "Peter picked a peck of pickled peppers. ";
  std::latch start(8);
  std::vector<std::future<SynthesizedSpeech>> running;
  for (int k = 0; k < 8; ++k)
    running.push_back(std::async(std::launch::async, [&] {
      start.arrive_and_wait();
      return wide.synthesize(text);
    }));
  for (auto& r : running) r.get();
  EXPECT_GT(wide.peak_workers(), 2);
}

TEST(EspeakSynthesizer, MaxWorkersMustBePositive) {
  EXPECT_ERROR_CONTAINS(EspeakSynthesizer(EspeakOptions{.max_workers = 0}), "max workers must be at least 1");
}

}  // namespace
}  // namespace likeness::speech
