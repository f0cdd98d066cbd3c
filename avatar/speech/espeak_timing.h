#pragma once
// eSpeak's pieces (audio, PHONEME events, TextToPhonemes strings) turned into one audio track and
// its PhoneTiming (phone_timing.h). No eSpeak calls here: this runs in the parent on the child's
// answer, and tests feed it planted events.
//
// 1. Each event starts a segment that lasts until the next event (the last one until the end of
//    its piece's audio); audio before a piece's first event is a pause. Pieces are concatenated.
// 2. Stress comes from the piece's TextToPhonemes string (espeak_stress.h).
// 3. Markers add their time to the phone before; zero-length segments go; neighbouring pauses
//    merge into one SIL; eSpeak's r- after a sound ending in ER merges into it ("our": AW ER).
// 4. The audio is padded with zeros so it starts and ends with at least edge_silence of SIL (the
//    face needs a moment of rest to move from and to; eSpeak leaves ~12 ms before speech), also
//    when the first sound is a stop whose closure (step 5) reaches into that SIL.
// 5. Lip closure: eSpeak reports a stop at its release, its closure (silent for p t k, voiced for
//    b d g) lies in the segment before, about 50 ms (measured on the en-us voice: 30-50 ms of
//    silence before p t k b). Each stop (espeak_phones.h: closure_before_release; not the flap
//    t#) starts closure_lead earlier, shortening the phone before it, which keeps at least
//    min_phone. Order and contiguity are kept.
// 6. Names that are two CMU phones (A@ -> AA R) split their segment: the first phone takes
//    first_share of it (kSyllabicShare for the schwa of a syllabic consonant). Unknown names
//    become kUnknownEspeakPhoneFallback and are counted.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "avatar/speech/espeak_engine.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::speech {

inline constexpr double kStopClosureLead = 0.050;  // seconds a stop's closure precedes its release
inline constexpr double kMinPhoneDuration = 0.010; // a phone shortened by a closure keeps this
inline constexpr double kEdgeSilence = 0.100;      // SIL at least this long at both ends
inline constexpr double kPairFirstShare = 0.6;     // vowel of A@ -> AA R, aI3 -> AY ER, i@ -> IY AH
inline constexpr double kSyllabicShare = 0.3;      // schwa of n- -> AH N, @L -> AH L

struct EspeakTimingOptions {
  double closure_lead = kStopClosureLead;
  double min_phone = kMinPhoneDuration;
  double edge_silence = kEdgeSilence;
};

struct TimedAudio {
  std::vector<int16_t> audio;  // kEspeakSampleRate, mono; pieces concatenated, padded
  PhoneTiming timing;          // covers [0, duration]; SIL first and last when there is audio
  std::map<std::string, size_t> unknown_phonemes;  // eSpeak names not in the table: count
  size_t unstressed_fallbacks = 0;                 // vowels without a TextToPhonemes match
};

// No audio at all gives an empty TimedAudio (no phones, duration 0).
TimedAudio build_timed_audio(const std::vector<EspeakPiece>& pieces, const EspeakTimingOptions& options = {});

}  // namespace likeness::speech
