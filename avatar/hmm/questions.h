#pragma once
// Decision-tree questions (HTK's QS): sets of phones asked of the left or right neighbour. The
// tree builder takes them as data; default_english_questions() is a set over the CMU phones for
// visual speech: place of articulation (what the lips, teeth and jaw show), manner, vowel
// height/backness/rounding, stress, silence, and one question per single phone.
#include <span>
#include <string>
#include <vector>

#include "avatar/hmm/model_set.h"

namespace likeness::hmm {

// A named phone class over base phones (no stress digits), e.g. {"Bilabial", {"P", "B", "M"}}.
struct PhoneClass {
  std::string name;
  std::vector<std::string> phones;
};

// The default classes: Bilabial Labiodental Dental Alveolar Postalveolar Palatal Velar Glottal
// Labial Rounded Protruded Stop Fricative Affricate Sibilant Nasal Liquid Glide Voiced Unvoiced
// Consonant Vowel VowelFront VowelCentral VowelBack High Mid Low Diphthong Silence, then every
// single phone (AA ... ZH, SIL).
std::vector<PhoneClass> default_english_classes();

// An L_<name> and an R_<name> question per class (width 2: also LL_<name> and RR_<name> about
// the phones two away, for quinphone names). A vowel in a class stands for all its written
// forms (AA, AA0, AA1, AA2), so stress variants answer as their base phone does.
std::vector<Question> questions_from_classes(std::span<const PhoneClass> classes, int width = 1);

// questions_from_classes(default_english_classes(), width) plus L_/R_StressedVowel (X1, X2) and
// L_/R_UnstressedVowel (X0) over the twelve vowels with stress variants (and LL_/RR_ ones).
std::vector<Question> default_english_questions(int width = 1);

}  // namespace likeness::hmm
