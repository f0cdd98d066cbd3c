// A recording through make_utterance: PocketSphinx's models load in seconds, so this is not in
// the unit (sanitizer) run.
#include <gtest/gtest.h>

#include <filesystem>

#include "avatar/audio/audio_file.h"
#include "kiosk/app/utterance.h"

namespace likeness::app {
namespace {

// A recording without its transcript is recognised first, and what was heard is said: the
// operator can tell a misheard recording from a badly animated one. eSpeak's "Hello world." is
// recognised as said (checked with the en-us models).
TEST(Utterance, ARecordingWithoutTranscriptSaysWhatWasHeard) {
  const Utterance said = make_utterance(UtteranceRequest{.text = "Hello world."});
  const auto wav = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "utterance" / "hello.wav";
  std::filesystem::create_directories(wav.parent_path());
  audio::save_wav(said.audio, wav);
  UtteranceRequest recording;
  recording.audio = wav;
  const Utterance heard = make_utterance(recording);
  ASSERT_FALSE(heard.warnings.empty());
  EXPECT_EQ(heard.warnings.back(),
            "no transcript given: recognised 'hello world' (give --transcript when that is not what the recording says)");
  recording.transcript = "...";  // no words in it: recognised too
  EXPECT_EQ(make_utterance(recording).warnings.back().rfind("no transcript given: recognised 'hello world'", 0), 0u);
  recording.transcript = "hello world";
  for (const auto& w : make_utterance(recording).warnings) EXPECT_EQ(w.find("no transcript"), std::string::npos) << w;
}

}  // namespace
}  // namespace likeness::app
