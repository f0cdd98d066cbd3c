#pragma once
// A diagnostic phone timing that needs no acoustic aligner: the align file's word times with
// each word's phones (first pronunciation of the lexicon) sharing the word's interval equally,
// SIL for the file's silences and for any gap. The word boundaries are the corpus' own (its
// align files came from a forced alignment of the audio), so comparing a method driven by this
// timing with the same method driven by the speech aligner separates what the aligner's word
// and phone boundaries cost from what the model costs. The equal split inside a word is crude:
// it is a reference point, not a speech path.
#include <vector>

#include "avatar/capture/grid_corpus.h"
#include "avatar/speech/lexicon.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::eval {

// `duration` (s) extends the timing with SIL to the end of the audio (0: end at the last word).
// Throws likeness::Error naming the word that the lexicon does not know.
speech::PhoneTiming timing_from_align(const std::vector<capture::AlignedWord>& words, const speech::Lexicon& lexicon,
                                      double duration);

}  // namespace likeness::eval
