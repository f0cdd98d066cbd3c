#pragma once
// The evaluation's speech path: the clip's recorded audio (audio::load_audio of the video, 16
// kHz mono) through the speech aligner (PocketSphinx) with the align file's words as the
// transcript. The timing covers the audio; the aligner's own word times are compared with the
// align file's (align_word_median_ms). `seconds` is the aligner's wall time (decoding the
// audio file is left out: a kiosk gets its samples from a microphone).
#include "avatar/eval/timing_source.h"
#include "avatar/speech/speech_aligner.h"

namespace likeness::eval {

// One SpeechAligner per source (a PocketSphinx decoder serves one thread). Constructing a
// source throws likeness::Error naming a missing acoustic model or dictionary.
TimingSourceFactory aligner_timing_factory(speech::AlignerOptions options = {});

}  // namespace likeness::eval
