#include "kiosk/app/utterance.h"

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/speech/espeak_synthesizer.h"
#include "avatar/speech/speech_aligner.h"

namespace likeness::app {
namespace {

Utterance from_text(const UtteranceRequest& r) {
  const std::string text = r.text_file.empty() ? r.text : read_file(r.text_file);
  speech::EspeakOptions options;
  options.voice = r.voice;
  options.words_per_minute = r.words_per_minute;
  speech::SynthesizedSpeech said = speech::EspeakSynthesizer(options).synthesize(text);
  if (said.timing.phones.empty()) throw Error("the text has nothing to say (it is empty or only spaces)");
  return {{std::move(said.audio), said.sample_rate}, std::move(said.timing), std::move(said.warnings)};
}

Utterance from_recording(const UtteranceRequest& r) {
  // 16 kHz is what the aligner works at; keeping that rate avoids a second resampling.
  audio::Audio recorded = audio::load_audio(r.audio, 16000);
  speech::AlignerOptions options;
  options.boundary_corrections = r.boundary_corrections;
  const speech::SpeechAligner aligner(options);
  speech::SpeechAlignment aligned = aligner.align(recorded, r.transcript);
  return {std::move(recorded), std::move(aligned.timing), std::move(aligned.warnings)};
}

}  // namespace

Utterance make_utterance(const UtteranceRequest& request) {
  const int given = int(!request.text.empty()) + int(!request.text_file.empty()) + int(!request.audio.empty());
  if (given == 0) throw Error("nothing to say: give --text, --text-file or --audio");
  if (given > 1) throw Error("give only one of --text, --text-file and --audio");
  return request.audio.empty() ? from_text(request) : from_recording(request);
}

}  // namespace likeness::app
