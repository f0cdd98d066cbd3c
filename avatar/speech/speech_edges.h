#pragma once
// The utterance's edges from the audio's energy, and the check + repair of the edge phones of an
// alignment against them.
//
// Why: on GRID clips whose leading "silence" is breathy (noise ~10 dB above the quietest clips),
// PocketSphinx's models fit it better with the closure of the first word's first phone (P, B, L)
// than with SIL: the phone then starts at t = 0, up to 0.6 s before the speech (the known defect,
// ~19% of GRID clips with PocketSphinx's default grammar). Grammar costs do not move it (silence
// at the ends with probability 1 was measured to change nothing). The energy onset does: a first
// phone that starts more than kMaxLead before it is cut to start kStopLead (a stop's closure,
// as eSpeak's timing assumes) or kOtherLead before the onset. The last phone is treated the same
// way at the energy offset.
#include <string>
#include <vector>

#include "avatar/audio/audio_file.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::speech {

inline constexpr double kEdgeMaxLead = 0.10;   // s a first phone may start before the onset
inline constexpr double kEdgeStopLead = 0.05;  // a stop's closure before its (loud) release
inline constexpr double kEdgeOtherLead = 0.10;
inline constexpr double kEdgeMaxLag = 0.15;    // s a last phone may end after the offset
inline constexpr double kEdgeMinPhone = 0.03;  // a cut phone keeps 3 frames

struct SpeechExtent {
  bool found = false;
  double onset = 0.0, offset = 0.0;  // seconds
  double floor_db = 0.0, threshold_db = 0.0;
};

// 10 ms frames: the floor is the 10th percentile of their level, speech is 3 frames in a row
// above max(floor + 15 dB, loudest - 45 dB).
SpeechExtent speech_extent(const audio::Audio& audio);

// Moves the first/last non-SIL phone's outer boundary as described above (SIL added or grown),
// keeping the contract (contiguous, covering the duration). Returns a description of each
// repair made, for the alignment's warnings.
std::vector<std::string> repair_edge_phones(PhoneTiming& timing, const SpeechExtent& extent);

}  // namespace likeness::speech
