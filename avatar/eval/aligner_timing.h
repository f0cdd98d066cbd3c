#pragma once
// The evaluation's speech path: the clip's recorded audio (audio::load_audio of the video, 16
// kHz mono) through the speech aligner (PocketSphinx) with the align file's words as the
// transcript. The timing covers the audio; the aligner's own word times are compared with the
// align file's (align_word_median_ms). `seconds` is the aligner's wall time (decoding the
// audio file is left out: a kiosk gets its samples from a microphone).
//
// With `recognise` the transcript is not given to the timing: the aligner recognises the words
// first (the speech path for a recording without its text, as the paper runs it), and the clip's
// words are used only to score it (word errors) and, aligned apart and untimed, for the p, b and
// m segments its closures are scored on.
#include "avatar/eval/timing_source.h"
#include "avatar/speech/speech_aligner.h"

namespace likeness::eval {

// One SpeechAligner per source (a PocketSphinx decoder serves one thread). Constructing a
// source throws likeness::Error naming a missing acoustic model or dictionary.
TimingSourceFactory aligner_timing_factory(speech::AlignerOptions options = {}, bool recognise = false);

}  // namespace likeness::eval
