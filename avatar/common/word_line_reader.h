#pragma once
// Reading the project's versioned text files line by line: each non-blank, non-comment line split
// into words, every problem reported as likeness::Error "<source>:<line>: <cause>". Shared by the
// HMM model file and the motion-track file; a format adds its own record helpers on top.
#include <sstream>
#include <string>
#include <vector>

namespace likeness {

class WordLineReader {
 public:
  WordLineReader(const std::string& text, const std::string& source) : in_(text), source_(source) {}

  // The next non-blank, non-comment line split into words; when `key` is not empty it must be the
  // first word. Throws at the end of the text (truncated file).
  const std::vector<std::string>& line(const std::string& key);

  [[noreturn]] void fail(const std::string& why) const;

  // The current line has exactly `count` words (the key and count - 1 values).
  void expect_words(size_t count, const std::string& what) const;
  long long integer(size_t index, long long low, long long high, const std::string& what) const;
  double real(size_t index, const std::string& what) const;  // finite
  // Records numbered 0, 1, ... in order: a gap or a swap means a damaged file.
  void sequence_number(size_t index, long long expected, const std::string& what) const;

  const std::vector<std::string>& words() const { return words_; }
  // True when only blank and comment lines remain.
  bool at_end();

 private:
  std::istringstream in_;
  std::string source_;
  std::vector<std::string> words_;
  int number_ = 0;
};

}  // namespace likeness
