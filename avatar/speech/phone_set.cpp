#include "avatar/speech/phone_set.h"

#include "avatar/hmm/phones.h"

// The inventory itself is defined once, in avatar/hmm/phones.h (the model names the HMMs use);
// this is the speech side's view of it.
namespace likeness::speech {

const std::vector<std::string>& cmu_phones() {
  static const std::vector<std::string> phones = [] {
    std::vector<std::string> out;
    for (const auto p : hmm::cmu_phones()) out.emplace_back(p);
    return out;
  }();
  return phones;
}

bool is_cmu_phone(std::string_view phone) {
  for (const auto p : hmm::cmu_phones())
    if (p == phone) return true;
  return false;
}

bool is_vowel(std::string_view phone) { return hmm::is_vowel(phone); }
bool has_stress_variants(std::string_view phone) { return hmm::has_stress_variants(phone); }

std::string unit_name(std::string_view phone, int stress) {
  std::string unit(phone);
  if (has_stress_variants(phone)) unit += stress > 0 ? '1' : '0';
  return unit;
}

const std::vector<std::string>& all_units() {
  static const std::vector<std::string> units = hmm::model_phones();
  return units;
}

std::string base_phone(std::string_view unit) { return hmm::base_phone(unit); }

}  // namespace likeness::speech
