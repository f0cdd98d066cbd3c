#include "kiosk/app/utterance.h"

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/speech/espeak_synthesizer.h"
#include "avatar/speech/speech_aligner.h"

namespace likeness::app {
namespace {

speech::EspeakOptions espeak_options(const UtteranceRequest& r) {
  speech::EspeakOptions options;
  options.voice = r.voice;
  options.words_per_minute = r.words_per_minute;
  return options;
}

Utterance from_text(const UtteranceRequest& r, const speech::EspeakSynthesizer* started) {
  const std::string text = r.text_file.empty() ? r.text : read_file(r.text_file);
  const speech::EspeakOptions options = espeak_options(r);
  const bool usable = started && started->options().voice == options.voice &&
                      started->options().words_per_minute == options.words_per_minute;
  speech::SynthesizedSpeech said =
      usable ? started->synthesize(text) : speech::EspeakSynthesizer(options).synthesize(text);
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
  // The words heard drive the mouth, and recognition misses many (docs/speech-alignment.md: word
  // error rate 0.89-0.90 on GRID's sentences, 0.61 on eSpeak's clear English): the operator
  // sees what was heard and can give the transcript instead.
  if (aligned.recognised)
    aligned.warnings.push_back("no transcript given: recognised '" + aligned.transcript +
                               "' (give --transcript when that is not what the recording says)");
  return {std::move(recorded), std::move(aligned.timing), std::move(aligned.warnings)};
}

}  // namespace

std::optional<speech::EspeakSynthesizer> start_text_speech(const UtteranceRequest& request) {
  if (!request.audio.empty() || (request.text.empty() && request.text_file.empty())) return std::nullopt;
  return std::make_optional<speech::EspeakSynthesizer>(espeak_options(request));
}

Utterance make_utterance(const UtteranceRequest& request, const speech::EspeakSynthesizer* text) {
  const int given = int(!request.text.empty()) + int(!request.text_file.empty()) + int(!request.audio.empty());
  if (given == 0) throw Error("nothing to say: give --text, --text-file or --audio");
  if (given > 1) throw Error("give only one of --text, --text-file and --audio");
  return request.audio.empty() ? from_text(request, text) : from_recording(request);
}

}  // namespace likeness::app
