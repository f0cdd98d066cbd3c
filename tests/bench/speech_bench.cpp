// Recorded-speech benchmarks: SpeechAligner on GRID s1 clips (3 s each), with the transcript
// (word pass, phone pass, free phone loop for the fit check, edge repair) and without it
// (recognition with the en-us language model first). One core: the decoder is single-threaded.
// Run from a release build:
//   build-release/speech_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// `x_realtime` = seconds of audio per second of CPU time.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "avatar/audio/audio_file.h"
#include "avatar/speech/speech_aligner.h"

namespace likeness {
namespace {

const std::filesystem::path kGrid = LIKENESS_GRID_S1_DIR;

struct Clip {
  audio::Audio audio;
  std::string transcript;
};

// The words of a GRID align file ("start end word" lines, sil and sp dropped).
std::string transcript_of(const std::filesystem::path& align) {
  std::ifstream in(align);
  std::string line, out;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    long a = 0, b = 0;
    std::string word;
    if (fields >> a >> b >> word && word != "sil" && word != "sp") out += (out.empty() ? "" : " ") + word;
  }
  return out;
}

const std::vector<Clip>& clips() {
  static const std::vector<Clip> all = [] {
    std::vector<Clip> out;
    for (const char* id : {"bbaf2n", "lgbm2n", "pgbk8p", "swih8p"})
      out.push_back({audio::load_audio(kGrid / "video" / (std::string(id) + ".mp4")),
                     transcript_of(kGrid / "align" / (std::string(id) + ".align"))});
    return out;
  }();
  return all;
}

const speech::SpeechAligner& aligner() {
  static const speech::SpeechAligner a;
  return a;
}

void run(benchmark::State& state, bool with_transcript) {
  const auto& all = clips();
  const auto& a = aligner();
  double audio_seconds = 0;
  size_t k = 0;
  for (auto _ : state) {
    const Clip& c = all[k++ % all.size()];
    benchmark::DoNotOptimize(a.align(c.audio, with_transcript ? c.transcript : std::string()));
    audio_seconds += c.audio.duration();
  }
  state.counters["x_realtime"] = benchmark::Counter(audio_seconds, benchmark::Counter::kIsRate);
}

void BM_AlignWithTranscript(benchmark::State& state) { run(state, true); }
void BM_RecogniseThenAlign(benchmark::State& state) { run(state, false); }

void BM_LoadModels(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(speech::SpeechAligner());
}

BENCHMARK(BM_AlignWithTranscript)->Unit(benchmark::kMillisecond)->Iterations(8);
BENCHMARK(BM_RecogniseThenAlign)->Unit(benchmark::kMillisecond)->Iterations(4);
BENCHMARK(BM_LoadModels)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace likeness

BENCHMARK_MAIN();
