#include "kiosk/cli/utterance_options.h"

namespace likeness::cli {

void add_utterance_options(CLI::App& cmd, app::UtteranceRequest& r) {
  auto* text = cmd.add_option("--text", r.text, "Text to speak (UTF-8), through eSpeak NG");
  auto* text_file = cmd.add_option("--text-file", r.text_file, "Read the text from a file")->check(CLI::ExistingFile);
  auto* audio = cmd.add_option("--audio", r.audio, "Recorded speech (WAV, FLAC, MP4, MKV, ...)")->check(CLI::ExistingFile);
  cmd.add_option("--transcript", r.transcript, "What the recording says; without it the speech is recognised first")
      ->needs(audio);
  text->excludes(text_file)->excludes(audio);
  text_file->excludes(audio);
  cmd.add_option("--voice", r.voice, "eSpeak NG voice (text only)")->capture_default_str();
  cmd.add_option("--rate", r.words_per_minute, "eSpeak NG words per minute (text only)")->capture_default_str()
      ->check(CLI::Range(80, 450));
}

}  // namespace likeness::cli
