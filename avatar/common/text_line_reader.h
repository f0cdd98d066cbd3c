#pragma once
// Reading the project's numeric text files (landmark model, alphas, rest offset, motion basis)
// one line at a time: blank, whitespace-only and '#' comment lines skipped, a trailing '\r'
// dropped, every problem a likeness::Error "<source>:<line>: <cause>". A line must hold exactly
// what its format says and nothing may follow the last record: more is a damaged or different
// file (a mode more than the header counts), never something to skip. The formats add their own
// record helpers on top. (WordLineReader splits every line into words, for the word-keyed files.)
#include <sstream>
#include <string>

namespace likeness {

class TextLineReader {
 public:
  TextLineReader(const std::string& text, std::string source);

  // The next line that holds something; at the end of the text, an error naming `expecting`.
  std::string next(const std::string& expecting);
  std::istringstream line(const std::string& expecting) { return std::istringstream(next(expecting)); }

  [[noreturn]] void fail(const std::string& why) const;
  // Anything left on `line` after its values: "unexpected 'x' after <what>".
  void line_ends(std::istringstream& line, const std::string& what) const;
  // Only skipped lines remain after `last` (the last record the header counts).
  void expect_end(const std::string& last);

 private:
  std::istringstream in_;
  std::string source_;
  int number_ = 0;
};

}  // namespace likeness
