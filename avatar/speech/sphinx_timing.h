#pragma once
// PocketSphinx segments (10 ms frames) of a phone-level alignment turned into the phone-timing
// contract (phone_timing.h): phones contiguous from 0 to the audio's duration, SIL for silence
// and noise fillers (neighbouring ones merged), and each word's span from its phones. No
// decoder here, so tests can plant segments.
#include <string>
#include <vector>

#include "avatar/speech/phone_timing.h"
#include "avatar/speech/sphinx_decoder.h"

namespace likeness::speech {

// The phone-level grammar's words are "ph_" + CMU phone (ph_AA ...): each phone is a word.
inline constexpr const char* kPhoneWordPrefix = "ph_";

struct ExpectedPhone {
  std::string phone;  // CMU phone, no stress
  int stress = 0;
  int word = 0;       // index of the transcript word it belongs to
};

struct TimedWords {
  PhoneTiming timing;
  std::vector<std::pair<double, double>> word_spans;  // per transcript word: start, end (s)
};

// Segment k's frames [first, last] become [first, last + 1] * 10 ms. Throws likeness::Error when
// the phone segments do not spell `expected` in order (a decoder result that is not the grammar).
TimedWords timing_from_phone_segments(const std::vector<SphinxSegment>& segments,
                                      const std::vector<ExpectedPhone>& expected, int word_count,
                                      double duration);

}  // namespace likeness::speech
