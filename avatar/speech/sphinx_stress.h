#pragma once
// Lexical stress for a pronunciation PocketSphinx chose (its dictionary has no stress marks),
// taken from the project lexicon (lexicon.h, festlex-cmu), in this order:
//   1. a lexicon pronunciation with the same phones: its stresses;
//   2. else one with the same number of vowels: its vowel stresses in order (the dictionaries
//      differ in a vowel quality more often than in syllable count);
//   3. else `fallback` when it has the right number of vowels (eSpeak's stress for the word);
//   4. else the first vowel primary, the rest unstressed, and `guessed` is set.
// Lexicon units of the vowels without stress variants (AW OY UH ...) carry no digit: such a
// vowel counts as stressed when no other vowel of the word is.
#include <string>
#include <vector>

#include "avatar/speech/lexicon.h"

namespace likeness::speech {

struct StressedPhones {
  std::vector<std::string> phones;  // CMU phones without stress, as given
  std::vector<int> stress;          // per phone: 0 1 2 for vowels, 0 for consonants
  bool guessed = false;             // rule 4 was used
};

StressedPhones stress_pronunciation(const std::vector<std::string>& phones,
                                    const std::vector<Pronunciation>& lexicon_entries,
                                    const std::vector<int>& fallback_vowel_stress = {});

}  // namespace likeness::speech
