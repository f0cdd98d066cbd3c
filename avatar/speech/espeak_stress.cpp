#include "avatar/speech/espeak_stress.h"

#include <algorithm>
#include <cstdint>

#include "avatar/speech/espeak_phones.h"

namespace likeness::speech {
namespace {

// Beyond this many cells the quadratic match is skipped (a piece of text is a few hundred
// vowels; this only guards pathological input) and vowels pair up in order when the counts agree.
constexpr size_t kMaxAlignmentCells = size_t{1} << 24;

bool same_vowel(std::string_view a, std::string_view b) {
  return a == b || map_espeak_phone(a).cmu[0] == map_espeak_phone(b).cmu[0];
}

}  // namespace

std::vector<StressedPhoneme> parse_espeak_phonemes(std::string_view text) {
  std::vector<StressedPhoneme> out;
  int pending = -1;  // a mark waiting for its vowel
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    size_t j = i;
    while (j < text.size() && text[j] != ' ') ++j;
    std::string_view token = text.substr(i, j - i);
    i = j;
    while (!token.empty()) {
      const char c = token.front();
      if (c == '\'') pending = 1;
      else if (c == ',') pending = 2;
      else if (c == '%') pending = 0;
      else if (c != '=') break;
      token.remove_prefix(1);
    }
    if (token.empty()) continue;
    const EspeakPhone phone = map_espeak_phone(token);
    if (phone.kind != EspeakPhoneKind::kSound) continue;
    StressedPhoneme p{std::string(token), 0};
    if (is_espeak_vowel(token)) {
      p.stress = std::max(pending, 0);
      pending = -1;
    }
    out.push_back(std::move(p));
  }
  return out;
}

StressAlignment align_stress(const std::vector<std::string>& event_names, const std::vector<StressedPhoneme>& marked) {
  StressAlignment result;
  result.stress.assign(event_names.size(), 0);
  std::vector<size_t> a;  // event indices of vowels
  for (size_t k = 0; k < event_names.size(); ++k)
    if (is_espeak_vowel(event_names[k])) a.push_back(k);
  std::vector<size_t> b;  // indices into marked of vowels
  for (size_t k = 0; k < marked.size(); ++k)
    if (is_espeak_vowel(marked[k].name)) b.push_back(k);
  const size_t n = a.size(), m = b.size();
  if (n == 0) return result;

  if ((n + 1) * (m + 1) > kMaxAlignmentCells) {
    if (n == m) {
      for (size_t k = 0; k < n; ++k) result.stress[a[k]] = marked[b[k]].stress;
    } else {
      result.unmatched_vowels = n;
    }
    return result;
  }
  // lcs[i][j]: longest common subsequence of a[i..] and b[j..].
  const size_t w = m + 1;
  std::vector<uint32_t> lcs((n + 1) * w, 0);
  for (size_t i = n; i-- > 0;)
    for (size_t j = m; j-- > 0;)
      lcs[i * w + j] = same_vowel(event_names[a[i]], marked[b[j]].name)
                           ? lcs[(i + 1) * w + j + 1] + 1
                           : std::max(lcs[(i + 1) * w + j], lcs[i * w + j + 1]);
  size_t i = 0, j = 0, matched = 0;
  while (i < n && j < m) {
    if (same_vowel(event_names[a[i]], marked[b[j]].name) && lcs[i * w + j] == lcs[(i + 1) * w + j + 1] + 1) {
      result.stress[a[i]] = marked[b[j]].stress;
      ++matched;
      ++i;
      ++j;
    } else if (lcs[(i + 1) * w + j] >= lcs[i * w + j + 1]) {
      ++i;
    } else {
      ++j;
    }
  }
  result.unmatched_vowels = n - matched;
  return result;
}

}  // namespace likeness::speech
