#include "avatar/hmm/phones.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

#include "avatar/common/error.h"

namespace likeness::hmm {
namespace {

constexpr std::array<std::string_view, 39> kPhones = {
    "AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER", "EY", "IH", "IY", "OW", "OY", "UH", "UW",
    "B",  "CH", "D",  "DH", "F",  "G",  "HH", "JH", "K",  "L",  "M",  "N",  "NG", "P",  "R",
    "S",  "SH", "T",  "TH", "V",  "W",  "Y",  "Z",  "ZH"};
constexpr size_t kVowelCount = 15;
constexpr std::array<std::string_view, 12> kStressed = {"AA", "AE", "AH", "AO", "AY", "EH",
                                                         "ER", "EY", "IH", "IY", "OW", "UW"};

// Nearest phone by what the face does (visemes), used when a centre has no trained model. Pairs
// within a viseme class come first (SH ZH CH JH protrude the lips alike; NG G K look the same
// from outside; P B M close the lips), then the next class towards a neutral mouth; every chain
// ends at AH0 (a neutral, slightly open mouth) or SIL (closed, at rest).
//   HH: its mouth is the next vowel's; with no context at hand, the neutral vowel AH0 (the tree
//       walk still sees the right context, so the next vowel shapes the state).
//   ER: r-coloured, lip-rounded like R.   OY: starts as AO.   UH: a short UW.
constexpr std::array<std::pair<std::string_view, std::string_view>, 40> kBackoff = {{
    {"AA1", "AH1"}, {"AE1", "EH1"}, {"AH1", "AH0"}, {"AH0", "SIL"}, {"AO1", "AA1"},
    {"AW", "AA1"},  {"AY1", "AA1"}, {"EH1", "AH1"}, {"ER1", "R"},   {"EY1", "EH1"},
    {"IH1", "EH1"}, {"IY1", "IH1"}, {"OW1", "AO1"}, {"OY", "AO1"},  {"UH", "UW1"},
    {"UW1", "OW1"}, {"B", "M"},     {"P", "B"},     {"M", "SIL"},   {"F", "B"},
    {"V", "F"},     {"DH", "TH"},   {"TH", "T"},    {"D", "T"},     {"T", "SIL"},
    {"Z", "S"},     {"S", "T"},     {"L", "N"},     {"N", "T"},     {"R", "W"},
    {"W", "UW1"},   {"Y", "IY1"},   {"SH", "CH"},   {"ZH", "JH"},   {"JH", "CH"},
    {"CH", "S"},    {"NG", "G"},    {"G", "K"},     {"K", "T"},     {"HH", "AH0"},
}};

bool known_base(std::string_view base) { return std::find(kPhones.begin(), kPhones.end(), base) != kPhones.end(); }

}  // namespace

std::span<const std::string_view> cmu_phones() { return kPhones; }

bool is_vowel(std::string_view base) {
  return std::find(kPhones.begin(), kPhones.begin() + kVowelCount, base) != kPhones.begin() + kVowelCount;
}

bool has_stress_variants(std::string_view base) {
  return std::find(kStressed.begin(), kStressed.end(), base) != kStressed.end();
}

std::string base_phone(std::string_view phone) {
  if (!phone.empty() && std::isdigit(static_cast<unsigned char>(phone.back()))) phone.remove_suffix(1);
  return std::string(phone);
}

std::vector<std::string> model_phones() {
  std::vector<std::string> out;
  for (const std::string_view p : kPhones) {
    if (has_stress_variants(p)) {
      out.push_back(std::string(p) + "0");
      out.push_back(std::string(p) + "1");
    } else {
      out.emplace_back(p);
    }
  }
  out.emplace_back(kSilence);
  return out;
}

std::optional<std::string> backoff_centre(std::string_view phone) {
  if (phone == kSilence) return std::nullopt;
  const std::string base = base_phone(phone);
  const bool digit = base.size() != phone.size();
  const char stress = digit ? phone.back() : '\0';
  if (!known_base(base) || (digit && !is_vowel(base)) || (digit && stress > '2'))
    throw Error("'" + std::string(phone) + "' is not a CMU phone");
  if (has_stress_variants(base)) {
    // Unmarked or secondary stress is read as stressed; unstressed backs off to stressed first
    // (the same vowel, less reduced), except AH0, the neutral end of the vowel chains.
    if (!digit || stress == '2') return base + "1";
    if (stress == '0' && base != "AH") return base + "1";
  } else if (digit) {
    return base;  // AW1 -> AW: no stress variants
  }
  const std::string key = has_stress_variants(base) ? base + stress : base;
  for (const auto& [from, to] : kBackoff)
    if (from == key) return std::string(to);
  throw Error("no backoff for phone '" + std::string(phone) + "'");  // a gap in the table: a bug
}


std::vector<std::string> backoff_chain(std::string_view phone) {
  std::vector<std::string> chain = {std::string(phone)};
  // The table's chains are at most 10 long (ER1 ... SIL); the bound guards an edit into a loop.
  while (chain.size() < 16)
    if (std::optional<std::string> next = backoff_centre(chain.back()); next)
      chain.push_back(std::move(*next));
    else
      break;
  return chain;
}

}  // namespace likeness::hmm
