#include "avatar/hmm/questions.h"

#include "avatar/hmm/phones.h"

namespace likeness::hmm {

std::vector<PhoneClass> default_english_classes() {
  std::vector<PhoneClass> classes = {
      {"Bilabial", {"P", "B", "M"}},
      {"Labiodental", {"F", "V"}},
      {"Dental", {"TH", "DH"}},
      {"Alveolar", {"T", "D", "S", "Z", "N", "L"}},
      {"Postalveolar", {"SH", "ZH", "CH", "JH", "R"}},
      {"Palatal", {"Y"}},
      {"Velar", {"K", "G", "NG", "W"}},  // W: labio-velar
      {"Glottal", {"HH"}},
      {"Labial", {"P", "B", "M", "F", "V", "W"}},
      {"Rounded", {"UW", "UH", "OW", "AO", "OY", "W"}},
      // Lips pushed forward: the English postalveolars and R share it with the rounded vowels.
      {"Protruded", {"SH", "ZH", "CH", "JH", "R", "ER", "W", "UW", "UH", "OW", "OY"}},
      {"Stop", {"P", "B", "T", "D", "K", "G"}},
      {"Fricative", {"F", "V", "TH", "DH", "S", "Z", "SH", "ZH", "HH"}},
      {"Affricate", {"CH", "JH"}},
      {"Sibilant", {"S", "Z", "SH", "ZH", "CH", "JH"}},
      {"Nasal", {"M", "N", "NG"}},
      {"Liquid", {"L", "R"}},
      {"Glide", {"W", "Y"}},
      {"Voiced", {"B", "D", "G", "V", "DH", "Z", "ZH", "JH", "M", "N", "NG", "L", "R", "W", "Y"}},
      {"Unvoiced", {"P", "T", "K", "F", "TH", "S", "SH", "CH", "HH"}},
      {"VowelFront", {"IY", "IH", "EY", "EH", "AE"}},
      {"VowelCentral", {"AH", "ER"}},
      {"VowelBack", {"UW", "UH", "OW", "AO", "AA"}},
      {"High", {"IY", "IH", "UH", "UW"}},
      {"Mid", {"EY", "EH", "AH", "ER", "OW", "OY"}},
      {"Low", {"AE", "AA", "AO", "AY", "AW"}},
      {"Diphthong", {"AY", "AW", "OY", "EY", "OW"}},
      {"Silence", {std::string(kSilence)}},
  };
  PhoneClass consonants{"Consonant", {}}, vowels{"Vowel", {}};
  for (const std::string_view p : cmu_phones()) (is_vowel(p) ? vowels : consonants).phones.emplace_back(p);
  classes.push_back(std::move(consonants));
  classes.push_back(std::move(vowels));
  // Single-phone questions, except where a class already asks the same (Glottal = HH,
  // Palatal = Y, Silence = SIL): a duplicate question can never win a split.
  for (const std::string_view p : cmu_phones()) {
    bool asked = false;
    for (const PhoneClass& c : classes) asked = asked || (c.phones.size() == 1 && c.phones[0] == p);
    if (!asked) classes.push_back({std::string(p), {std::string(p)}});
  }
  return classes;
}

namespace {

std::vector<std::string> written_forms(std::span<const std::string> phones) {
  std::vector<std::string> out;
  for (const std::string& p : phones) {
    out.push_back(p);
    if (is_vowel(p))
      for (const char* digit : {"0", "1", "2"}) out.push_back(p + digit);
  }
  return out;
}

void add_both_sides(std::vector<Question>& out, const std::string& name, const std::vector<std::string>& phones,
                    int width) {
  out.push_back({"L_" + name, Context::Left, phones});
  out.push_back({"R_" + name, Context::Right, phones});
  if (width < 2) return;
  out.push_back({"LL_" + name, Context::LeftLeft, phones});
  out.push_back({"RR_" + name, Context::RightRight, phones});
}

}  // namespace

std::vector<Question> questions_from_classes(std::span<const PhoneClass> classes, int width) {
  std::vector<Question> out;
  for (const PhoneClass& c : classes) add_both_sides(out, c.name, written_forms(c.phones), width);
  return out;
}

std::vector<Question> default_english_questions(int width) {
  const std::vector<PhoneClass> classes = default_english_classes();
  std::vector<Question> out = questions_from_classes(classes, width);
  std::vector<std::string> stressed, unstressed;
  for (const std::string_view p : cmu_phones()) {
    if (!has_stress_variants(p)) continue;
    stressed.push_back(std::string(p) + "1");
    stressed.push_back(std::string(p) + "2");
    unstressed.push_back(std::string(p) + "0");
  }
  add_both_sides(out, "StressedVowel", stressed, width);
  add_both_sides(out, "UnstressedVowel", unstressed, width);
  return out;
}

}  // namespace likeness::hmm
