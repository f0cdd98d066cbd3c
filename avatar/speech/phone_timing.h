#pragma once
// The one phone-timing contract that both speech paths produce (text through eSpeak NG, recorded
// speech through PocketSphinx alignment) and synthesis consumes.
#include <string>
#include <vector>

namespace likeness::speech {

struct TimedPhone {
  std::string phone;  // a CMU phone without stress digit ("AA", "B") or "SIL"
  int stress = 0;     // lexical stress for vowels: 0 unstressed, 1 primary, 2 secondary
  double start = 0.0; // seconds from the start of the audio
  double end = 0.0;   // seconds, > start; phones are contiguous and ordered
};

struct PhoneTiming {
  std::vector<TimedPhone> phones;
  double duration = 0.0;  // seconds of audio
};

}  // namespace likeness::speech
