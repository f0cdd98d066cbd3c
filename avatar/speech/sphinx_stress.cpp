#include "avatar/speech/sphinx_stress.h"

#include <algorithm>

#include "avatar/speech/phone_set.h"

namespace likeness::speech {
namespace {

// Vowel stresses of a lexicon pronunciation (units such as "IH1", "AW").
std::vector<int> vowel_stresses(const Pronunciation& p) {
  std::vector<int> out;
  bool any_digit_stressed = false;
  for (const auto& u : p.units) {
    const std::string base = base_phone(u);
    if (!is_vowel(base)) continue;
    const bool has_digit = !u.empty() && u.back() >= '0' && u.back() <= '9';
    out.push_back(has_digit ? u.back() - '0' : -1);  // -1: no stress in the unit
    any_digit_stressed = any_digit_stressed || (has_digit && u.back() != '0');
  }
  for (int& s : out)
    if (s < 0) s = any_digit_stressed ? 0 : 1;
  return out;
}

std::vector<std::string> base_phones(const Pronunciation& p) {
  std::vector<std::string> out;
  for (const auto& u : p.units) out.push_back(base_phone(u));
  return out;
}

}  // namespace

StressedPhones stress_pronunciation(const std::vector<std::string>& phones,
                                    const std::vector<Pronunciation>& entries,
                                    const std::vector<int>& fallback) {
  StressedPhones out;
  out.phones = phones;
  out.stress.assign(phones.size(), 0);
  const size_t vowels =
      static_cast<size_t>(std::count_if(phones.begin(), phones.end(), [](const std::string& p) { return is_vowel(p); }));
  std::vector<int> chosen;
  for (const auto& e : entries)
    if (base_phones(e) == phones) {
      chosen = vowel_stresses(e);
      break;
    }
  if (chosen.empty())
    for (const auto& e : entries)
      if (const auto v = vowel_stresses(e); v.size() == vowels) {
        chosen = v;
        break;
      }
  if (chosen.empty() && fallback.size() == vowels) chosen = fallback;
  if (chosen.size() != vowels) {
    chosen.assign(vowels, 0);
    if (vowels > 0) chosen[0] = 1;
    out.guessed = vowels > 0;
  }
  size_t v = 0;
  for (size_t k = 0; k < phones.size(); ++k)
    if (is_vowel(phones[k])) out.stress[k] = chosen[v++];
  return out;
}

}  // namespace likeness::speech
