#pragma once
// Lexical stress for the vowels of eSpeak's PHONEME events. The events carry no stress; the
// espeak_TextToPhonemes string of the same text does ("f 'oU t# @ g r ,aa f": ' primary before its
// vowel, , secondary, % unstressed). Both come from the same translation, so their vowel
// sequences agree but for a few allophones; a longest-common-subsequence match of the two vowel
// sequences carries the marks over, and a vowel left unmatched is unstressed (and counted).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace likeness::speech {

struct StressedPhoneme {
  std::string name;
  int stress = 0;  // 0 unstressed, 1 primary, 2 secondary
};

// Parses a TextToPhonemes string whose names are separated by spaces (phoneme mode ' ' << 8).
// Marks apply to the next vowel (is_espeak_vowel), so a mark written before a consonant is not
// lost. Pauses and markers are dropped.
std::vector<StressedPhoneme> parse_espeak_phonemes(std::string_view text);

struct StressAlignment {
  std::vector<int> stress;  // one per event name: the vowel's stress, 0 for everything else
  size_t unmatched_vowels = 0;
};

// Event names in order (pauses and consonants included; only vowels take part in the match).
// Two vowels match when their names are equal or they map to the same first CMU phone.
StressAlignment align_stress(const std::vector<std::string>& event_names, const std::vector<StressedPhoneme>& marked);

}  // namespace likeness::speech
