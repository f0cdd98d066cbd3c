#include "avatar/eval/aligner_timing.h"

#include <chrono>

#include "avatar/audio/audio_file.h"
#include "avatar/common/error.h"
#include "avatar/eval/thread_cpu_clock.h"

namespace likeness::eval {
namespace {

class AlignerTiming final : public TimingSource {
 public:
  AlignerTiming(const speech::AlignerOptions& options, bool recognise) : aligner_(options), recognise_(recognise) {}

  ClipSpeech timing(const EvalClip& clip, double) override {
    ClipSpeech out;
    const audio::Audio audio = audio::load_audio(clip.video, 16000);
    out.audio_seconds = audio.duration();
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_seconds();
    speech::SpeechAlignment alignment;
    try {
      alignment = aligner_.align(audio, recognise_ ? std::string() : clip.transcript());
    } catch (const Error& e) {
      if (recognise_) throw RecognitionFailed("clip '" + clip.id + "': speech recognition failed: " + e.what());
      throw Error("clip '" + clip.id + "': speech alignment failed: " + e.what());
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.cpu_seconds = thread_cpu_seconds() - cpu_start;
    if (recognise_) {
      out.recognised = alignment.transcript;
      try {
        out.scoring_timing = aligner_.align(audio, clip.transcript()).timing;
      } catch (const Error& e) {
        throw Error("clip '" + clip.id + "': speech alignment of the transcript (for scoring) failed: " + e.what());
      }
    }
    out.timing = std::move(alignment.timing);
    for (const auto& w : alignment.words) out.words.push_back({w.word, w.start, w.end});
    out.warnings = std::move(alignment.warnings);
    return out;
  }

 private:
  speech::SpeechAligner aligner_;
  bool recognise_ = false;
};

}  // namespace

TimingSourceFactory aligner_timing_factory(speech::AlignerOptions options, bool recognise) {
  return [options, recognise] { return std::make_unique<AlignerTiming>(options, recognise); };
}

}  // namespace likeness::eval
