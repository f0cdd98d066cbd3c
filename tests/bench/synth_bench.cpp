// Motion synthesis speed: phones -> tied states -> MLPG trajectories -> blinks and gaze, for a
// sentence eSpeak NG timed once before the loop, with the committed GRID s1 models. The issue's
// target: the text path's motion synthesis at >= 1000x real time. Reported as counters:
// rtf = seconds of speech per second of synthesis.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "avatar/hmm/model_file.h"
#include "avatar/speech/espeak_synthesizer.h"
#include "avatar/synth/synthesize.h"
#include "avatar/train/model_dir.h"

namespace {

using namespace likeness;

constexpr const char* kKioskSentence = "Welcome to the museum. The exhibition on the second floor opens at ten o'clock.";
// A GRID sentence, as `likeness eval` times the text path (1.91 s of speech).
constexpr const char* kGridSentence = "place green by d seven soon";

const speech::PhoneTiming& sentence_timing(const char* text) {
  static std::map<std::string, speech::PhoneTiming> timings;
  auto it = timings.find(text);
  if (it == timings.end()) it = timings.emplace(text, speech::EspeakSynthesizer().synthesize(text).timing).first;
  return it->second;
}

void motion_synthesis(benchmark::State& state, const char* set_name, double fps, const char* text = kKioskSentence) {
  const train::ModelDir dir{train::default_model_dir()};
  const hmm::ModelSet set = hmm::load_model_set(std::string(set_name) == "tied" ? dir.tied() : dir.monophones());
  const speech::PhoneTiming& timing = sentence_timing(text);
  synth::SynthesisOptions options;
  options.fps = fps;
  for (auto _ : state) {
    synth::MotionTrack track = synth::synthesize_motion(set, timing, options);
    benchmark::DoNotOptimize(track.alphas.data());
  }
  state.counters["rtf"] = benchmark::Counter(timing.duration * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["speech_s"] = timing.duration;
}

void text_to_speech(benchmark::State& state) {
  const speech::EspeakSynthesizer espeak;
  double seconds = 0.0;
  for (auto _ : state) {
    speech::SynthesizedSpeech said = espeak.synthesize("Welcome to the museum. The exhibition on the second floor opens at ten o'clock.");
    seconds += said.timing.duration;
    benchmark::DoNotOptimize(said.audio.data());
  }
  state.counters["rtf"] = benchmark::Counter(seconds, benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(motion_synthesis, tied_25fps, "tied", 25.0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(motion_synthesis, tied_60fps, "tied", 60.0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(motion_synthesis, tied_25fps_grid_sentence, "tied", 25.0, kGridSentence)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(motion_synthesis, monophone_25fps, "monophone", 25.0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(text_to_speech)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
