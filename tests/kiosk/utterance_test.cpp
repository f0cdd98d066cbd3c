// The text front end can be started before the large loads and is then the one that speaks.
#include <gtest/gtest.h>

#include "kiosk/app/utterance.h"
#include "tests/support/expect_error.h"

namespace likeness::app {
namespace {

using namespace std::chrono_literals;

UtteranceRequest text_request() {
  UtteranceRequest r;
  r.text = "Hello world.";
  return r;
}

TEST(Utterance, TextSpeechStartsOnlyForText) {
  EXPECT_TRUE(start_text_speech(text_request()).has_value());
  UtteranceRequest from_file;
  from_file.text_file = "/nonexistent.txt";  // read later, by make_utterance
  EXPECT_TRUE(start_text_speech(from_file).has_value());
  UtteranceRequest recording;
  recording.audio = "talk.flac";
  EXPECT_FALSE(start_text_speech(recording).has_value());
  EXPECT_FALSE(start_text_speech(UtteranceRequest{}).has_value());
  UtteranceRequest bad_voice = text_request();
  bad_voice.voice = "no-such-voice";
  EXPECT_ERROR_CONTAINS(start_text_speech(bad_voice), "no voice 'no-such-voice'");
}

TEST(Utterance, TheStartedSynthesizerIsTheOneThatSpeaks) {
  const UtteranceRequest request = text_request();
  const Utterance fresh = make_utterance(request);
  const std::optional<speech::EspeakSynthesizer> started = start_text_speech(request);
  ASSERT_TRUE(started.has_value());
  const Utterance early = make_utterance(request, &*started);
  EXPECT_EQ(early.audio.samples, fresh.audio.samples);
  EXPECT_EQ(early.timing.phones.size(), fresh.timing.phones.size());

  // Planted: a synthesizer for the request's voice and rate whose calls cannot finish is used
  // (its error comes back); one for another voice is not (a fresh one speaks).
  speech::EspeakOptions hopeless;
  hopeless.timeout = 1ms;
  const speech::EspeakSynthesizer too_slow(hopeless);
  EXPECT_ERROR_CONTAINS(make_utterance(request, &too_slow), "did not finish within 1 ms");
  speech::EspeakOptions other_voice;
  other_voice.voice = "en";
  other_voice.timeout = 1ms;
  const speech::EspeakSynthesizer other(other_voice);
  EXPECT_EQ(make_utterance(request, &other).audio.samples, fresh.audio.samples);
}

}  // namespace
}  // namespace likeness::app
