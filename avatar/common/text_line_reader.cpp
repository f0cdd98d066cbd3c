#include "avatar/common/text_line_reader.h"

#include <optional>

#include "avatar/common/error.h"

namespace likeness {
namespace {

// The line without a trailing '\r', or nothing for a line to skip.
std::optional<std::string> content(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t") == std::string::npos) return std::nullopt;
  return line;
}

}  // namespace

TextLineReader::TextLineReader(const std::string& text, std::string source) : in_(text), source_(std::move(source)) {}

std::string TextLineReader::next(const std::string& expecting) {
  for (std::string line; std::getline(in_, line);) {
    ++number_;
    if (auto kept = content(std::move(line))) return *kept;
  }
  fail("file ends early (truncated?) while expecting " + expecting);
}

void TextLineReader::fail(const std::string& why) const {
  throw Error(source_ + ":" + std::to_string(number_) + ": " + why);
}

void TextLineReader::line_ends(std::istringstream& line, const std::string& what) const {
  std::string extra;
  if (line >> extra) fail("unexpected '" + extra + "' after " + what);
}

void TextLineReader::expect_end(const std::string& last) {
  for (std::string line; std::getline(in_, line);) {
    ++number_;
    if (content(std::move(line)))
      fail("unexpected line after " + last + " (the header's counts say the file ends there)");
  }
}

}  // namespace likeness
