#include "avatar/speech/espeak_text.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace likeness::speech {
namespace {

// Length of the valid UTF-8 sequence at s[i], or 0 when it is not one (RFC 3629, table 3-7 of
// the Unicode standard: the second byte's range depends on the first).
size_t utf8_sequence_length(std::string_view s, size_t i, char32_t& code) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) {
    code = b0;
    return 1;
  }
  size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2;
    code = b0 & 0x1Fu;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3;
    code = b0 & 0x0Fu;
    if (b0 == 0xE0) lo = 0xA0;  // overlong
    if (b0 == 0xED) hi = 0x9F;  // surrogates
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4;
    code = b0 & 0x07u;
    if (b0 == 0xF0) lo = 0x90;  // overlong
    if (b0 == 0xF4) hi = 0x8F;  // past U+10FFFF
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    const unsigned char b = byte(i + k);
    if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return 0;
    code = (code << 6) | (b & 0x3Fu);
  }
  return n;
}

bool is_control(char32_t c) {
  if (c == '\t' || c == '\n' || c == '\r') return false;
  return c < 0x20 || (c >= 0x7F && c <= 0x9F);
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

size_t count_code_points(std::string_view s) {
  return static_cast<size_t>(std::count_if(s.begin(), s.end(), [](char c) { return !is_continuation(c); }));
}

// Byte offset of the code point with index `n` (or s.size()).
size_t offset_of_code_point(std::string_view s, size_t n) {
  size_t seen = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if (is_continuation(s[i])) continue;
    if (seen == n) return i;
    ++seen;
  }
  return s.size();
}

bool is_abbreviation(std::string_view word) {
  static constexpr std::array<std::string_view, 10> kTitles = {"mr", "mrs", "ms", "dr", "st",
                                                               "prof", "sr", "jr", "vs", "mt"};
  if (word.size() == 1) return true;  // an initial: J. Smith, e.g., U.S.
  std::string lower;
  for (char c : word) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return std::find(kTitles.begin(), kTitles.end(), lower) != kTitles.end();
}

// Byte offsets where a new sentence may start.
std::vector<size_t> sentence_starts(std::string_view s) {
  std::vector<size_t> starts;
  static constexpr std::string_view kEllipsis = "\xE2\x80\xA6";
  static constexpr std::array<std::string_view, 4> kClosers = {"\xE2\x80\x9D", "\xE2\x80\x99", "\xC2\xBB", "\xE3\x80\x8D"};
  size_t i = 0;
  while (i < s.size()) {
    const size_t mark = i;
    bool end = false, single_dot = false;
    if (s[i] == '\n') {
      end = true;
    } else if (s[i] == '.' || s[i] == '!' || s[i] == '?' || s.substr(i).starts_with(kEllipsis)) {
      end = true;
      single_dot = s[i] == '.';
      size_t run = 0;
      while (i < s.size() && (s[i] == '.' || s[i] == '!' || s[i] == '?' || s.substr(i).starts_with(kEllipsis))) {
        i += s[i] == '\xE2' ? kEllipsis.size() : 1;
        ++run;
      }
      single_dot = single_dot && run == 1;
      for (bool more = true; more;) {  // closing quotes and brackets stay with the sentence
        more = false;
        if (i < s.size() && (s[i] == '"' || s[i] == '\'' || s[i] == ')' || s[i] == ']')) {
          ++i;
          more = true;
        }
        for (std::string_view closer : kClosers)
          if (s.substr(i).starts_with(closer)) {
            i += closer.size();
            more = true;
          }
      }
      if (i < s.size() && !is_space(s[i])) end = false;  // 3.14, example.com
    }
    if (!end) {
      i = mark + 1;
      continue;
    }
    if (single_dot) {
      size_t w = mark;
      while (w > 0 && std::isalpha(static_cast<unsigned char>(s[w - 1]))) --w;
      if (w < mark && is_abbreviation(s.substr(w, mark - w))) {
        i = std::max(i, mark + 1);
        continue;
      }
    }
    i = std::max(i, mark + 1);
    while (i < s.size() && is_space(s[i])) ++i;
    if (i < s.size()) starts.push_back(i);
  }
  return starts;
}

// Cuts a piece longer than max_characters.
void cut_long(std::string_view piece, size_t max_characters, std::vector<std::string>& out) {
  while (count_code_points(piece) > max_characters) {
    const size_t limit = offset_of_code_point(piece, max_characters);
    size_t cut = 0;
    for (size_t k = limit; k > 1 && cut == 0; --k)
      if ((piece[k - 2] == ',' || piece[k - 2] == ';' || piece[k - 2] == ':') && is_space(piece[k - 1])) cut = k;
    for (size_t k = limit; k > 0 && cut == 0; --k)
      if (is_space(piece[k - 1])) cut = k;
    if (cut == 0) cut = limit;
    out.emplace_back(piece.substr(0, cut));
    piece.remove_prefix(cut);
  }
  if (!piece.empty()) out.emplace_back(piece);
}

}  // namespace

CleanText clean_text(std::string_view raw) {
  CleanText out;
  out.text.reserve(raw.size());
  bool in_invalid = false;
  for (size_t i = 0; i < raw.size();) {
    char32_t code = 0;
    const size_t n = utf8_sequence_length(raw, i, code);
    if (n == 0) {
      if (!in_invalid) {
        out.text += ' ';
        ++out.invalid_sequences;
        ++out.characters;
      }
      in_invalid = true;
      ++i;
      continue;
    }
    in_invalid = false;
    if (is_control(code)) {
      out.text += ' ';
      ++out.control_characters;
    } else {
      out.text.append(raw.substr(i, n));
    }
    ++out.characters;
    i += n;
  }
  return out;
}

bool is_blank(std::string_view text) { return std::all_of(text.begin(), text.end(), is_space); }

std::vector<std::string> split_sentences(std::string_view text, size_t max_characters) {
  std::vector<std::string> pieces;
  if (text.empty()) return pieces;
  max_characters = std::max<size_t>(max_characters, 1);
  std::vector<size_t> bounds = sentence_starts(text);
  bounds.push_back(text.size());
  std::string current;
  size_t current_chars = 0;
  size_t begin = 0;
  for (size_t end : bounds) {
    const std::string_view sentence = text.substr(begin, end - begin);
    begin = end;
    const size_t chars = count_code_points(sentence);
    if (current_chars + chars <= max_characters) {
      current += sentence;
      current_chars += chars;
      continue;
    }
    if (!current.empty()) pieces.push_back(std::move(current));
    current.clear();
    current_chars = 0;
    if (chars <= max_characters) {
      current = sentence;
      current_chars = chars;
    } else {
      cut_long(sentence, max_characters, pieces);
    }
  }
  if (!current.empty()) pieces.push_back(std::move(current));
  return pieces;
}

}  // namespace likeness::speech
