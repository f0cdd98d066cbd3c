#pragma once
// Where a clip's phone timing comes from. The evaluation's speech path is the recorded audio
// through the speech aligner with the align file's words as transcript, or without them, heard
// by recognition first (aligner_timing.h); the corpus timing (corpus_timing.h) is the diagnostic without an aligner. A source is made
// once per worker thread (an aligner holds a decoder that one thread at a time may use).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "avatar/common/error.h"
#include "avatar/eval/eval_data.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::eval {

struct WordSpan {
  std::string word;
  double start = 0.0, end = 0.0;  // seconds
};

struct ClipSpeech {
  speech::PhoneTiming timing;
  std::vector<WordSpan> words;  // the source's own word times (empty: it has none to compare)
  double audio_seconds = 0.0;   // length of the audio aligned (0: no audio was read)
  double seconds = 0.0;         // wall time from audio samples to the timing
  double cpu_seconds = 0.0;     // the same span in the calling thread's CPU time
  std::vector<std::string> warnings;
  // Heard without the transcript (aligner_timing_factory's `recognise`): the words recognised,
  // and the phones of the transcript's own alignment, on which the bilabial closures are scored
  // so that both runs count the same p, b and m segments (not timed).
  std::optional<std::string> recognised;
  std::optional<speech::PhoneTiming> scoring_timing;
};

// A timing source that hears the words itself (recognition) throws this when it hears none or
// its hypothesis does not align: the clip is skipped, and its words count as recognition errors
// (all deleted) in the word error rate.
class RecognitionFailed : public Error {
 public:
  using Error::Error;
};

class TimingSource {
 public:
  virtual ~TimingSource() = default;
  // Throws likeness::Error naming the clip and the cause (unreadable audio, a transcript that
  // does not fit, an unknown word): the clip is skipped with that reason.
  virtual ClipSpeech timing(const EvalClip& clip, double track_seconds) = 0;
};

using TimingSourceFactory = std::function<std::unique_ptr<TimingSource>()>;

// The corpus timing; the first source made loads the lexicon (festlex-cmu) for all of them and
// throws likeness::Error when it is missing. Make the sources on one thread.
TimingSourceFactory corpus_timing_factory();

}  // namespace likeness::eval
