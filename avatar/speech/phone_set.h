#pragma once
// The paper's visual speech units (section 3.1): the 39 CMU phones plus SIL, with stressed and
// unstressed variants of AA AE AH AO AY EH ER EY IH IY OW UW ("AA1" / "AA0"); the other vowels
// and all consonants are stress-independent. 39 - 12 + 24 + SIL = 52 units.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace likeness::speech {

inline constexpr std::string_view kSilence = "SIL";

// The 39 CMU phones, upper case, no stress digits.
const std::vector<std::string>& cmu_phones();
bool is_cmu_phone(std::string_view phone);
bool is_vowel(std::string_view phone);
// True for the 12 vowels the paper models separately when stressed and unstressed.
bool has_stress_variants(std::string_view phone);

// The model unit for a phone with lexical stress (0 unstressed, 1 primary, 2 secondary which the
// paper's binary split counts as stressed): "AA" + 1 -> "AA1", "AW" + 1 -> "AW", "B" -> "B".
std::string unit_name(std::string_view phone, int stress);
// Every unit name (52), SIL last.
const std::vector<std::string>& all_units();
// The CMU phone a unit stands for ("AA1" -> "AA", "SIL" -> "SIL").
std::string base_phone(std::string_view unit);

}  // namespace likeness::speech
