#include "avatar/common/word_line_reader.h"

#include <charconv>
#include <cmath>

#include "avatar/common/error.h"

namespace likeness {

const std::vector<std::string>& WordLineReader::line(const std::string& key) {
  std::string text;
  while (std::getline(in_, text)) {
    ++number_;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::istringstream words(text);
    words_.clear();
    for (std::string w; words >> w;) words_.push_back(std::move(w));
    if (words_.empty() || words_[0][0] == '#') continue;
    if (!key.empty() && words_[0] != key) fail("expected '" + key + "', found '" + words_[0] + "'");
    return words_;
  }
  fail("file ends early (truncated?) while expecting '" + key + "'");
}

void WordLineReader::fail(const std::string& why) const {
  throw Error(source_ + ":" + std::to_string(number_) + ": " + why);
}

void WordLineReader::expect_words(size_t count, const std::string& what) const {
  if (words_.size() != count)
    fail(what + ": expected " + std::to_string(count - 1) + " values, found " + std::to_string(words_.size() - 1));
}

long long WordLineReader::integer(size_t index, long long low, long long high, const std::string& what) const {
  const std::string& w = words_.at(index);
  long long value = 0;
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
  if (ec != std::errc() || end != w.data() + w.size()) fail(what + ": '" + w + "' is not an integer");
  if (value < low || value > high)
    fail(what + " " + w + " is out of range [" + std::to_string(low) + ", " + std::to_string(high) + "]");
  return value;
}

double WordLineReader::real(size_t index, const std::string& what) const {
  const std::string& w = words_.at(index);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
  if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(value))
    fail(what + ": '" + w + "' is not a finite number");
  return value;
}

void WordLineReader::sequence_number(size_t index, long long expected, const std::string& what) const {
  if (words_.at(index) != std::to_string(expected))
    fail("expected " + what + " " + std::to_string(expected) + ", found " + words_.at(index));
}

bool WordLineReader::at_end() {
  for (std::string text; std::getline(in_, text);) {
    ++number_;
    const size_t first = text.find_first_not_of(" \t\r");
    if (first != std::string::npos && text[first] != '#') return false;
  }
  return true;
}

}  // namespace likeness
