#include "avatar/speech/sphinx_transcript.h"

namespace likeness::speech {
namespace {

bool is_word_byte(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

// Length of a valid UTF-8 sequence of two to four bytes at text[at], or 0.
size_t utf8_length(std::string_view text, size_t at) {
  const auto c = static_cast<unsigned char>(text[at]);
  const size_t n = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
  if (n == 0 || at + n > text.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(text[at + k]) & 0xC0) != 0x80) return 0;
  return n;
}

}  // namespace

std::vector<std::string> transcript_words(std::string_view text) {
  std::vector<std::string> words;
  std::string word;
  const auto finish = [&] {
    while (!word.empty() && word.back() == '\'') word.pop_back();
    if (!word.empty()) words.push_back(word);
    word.clear();
  };
  for (size_t at = 0; at < text.size();) {
    const auto c = static_cast<unsigned char>(text[at]);
    if (is_word_byte(c)) {
      word += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
      ++at;
    } else if (c == '\'' && !word.empty()) {
      word += '\'';  // "don't"; a leading or trailing quote is punctuation
      ++at;
    } else if (const size_t n = c >= 0x80 ? utf8_length(text, at) : 0; n > 0) {
      word.append(text.substr(at, n));
      at += n;
    } else {
      finish();
      ++at;
    }
  }
  finish();
  return words;
}

std::string base_word(std::string_view w) {
  const size_t open = w.rfind('(');
  if (open != std::string_view::npos && open > 0 && w.back() == ')') return std::string(w.substr(0, open));
  return std::string(w);
}

}  // namespace likeness::speech
