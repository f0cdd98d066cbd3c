#include "avatar/speech/phone_set.h"

#include <algorithm>

namespace likeness::speech {
namespace {

const std::vector<std::string> kPhones = {"AA", "AE", "AH", "AO", "AW", "AY", "B",  "CH", "D",  "DH",
                                          "EH", "ER", "EY", "F",  "G",  "HH", "IH", "IY", "JH", "K",
                                          "L",  "M",  "N",  "NG", "OW", "OY", "P",  "R",  "S",  "SH",
                                          "T",  "TH", "UH", "UW", "V",  "W",  "Y",  "Z",  "ZH"};
const std::vector<std::string> kStressed = {"AA", "AE", "AH", "AO", "AY", "EH", "ER", "EY", "IH", "IY", "OW", "UW"};
const std::vector<std::string> kVowels = {"AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER",
                                          "EY", "IH", "IY", "OW", "OY", "UH", "UW"};

bool contains(const std::vector<std::string>& list, std::string_view s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

}  // namespace

const std::vector<std::string>& cmu_phones() { return kPhones; }
bool is_cmu_phone(std::string_view phone) { return contains(kPhones, phone); }
bool is_vowel(std::string_view phone) { return contains(kVowels, phone); }
bool has_stress_variants(std::string_view phone) { return contains(kStressed, phone); }

std::string unit_name(std::string_view phone, int stress) {
  std::string unit(phone);
  if (has_stress_variants(phone)) unit += stress > 0 ? '1' : '0';
  return unit;
}

const std::vector<std::string>& all_units() {
  static const std::vector<std::string> units = [] {
    std::vector<std::string> u;
    for (const auto& p : kPhones) {
      if (has_stress_variants(p)) {
        u.push_back(p + "0");
        u.push_back(p + "1");
      } else {
        u.push_back(p);
      }
    }
    u.emplace_back(kSilence);
    return u;
  }();
  return units;
}

std::string base_phone(std::string_view unit) {
  std::string p(unit);
  if (!p.empty() && (p.back() == '0' || p.back() == '1' || p.back() == '2')) p.pop_back();
  return p;
}

}  // namespace likeness::speech
