#pragma once
// "The good file with one thing changed": the text with the first occurrence of `from` replaced
// by `to`, for the bad-file tests of every text format. A `from` that is not there fails the
// calling test (the planted damage would silently not be planted) and returns the text unchanged.
#include <gtest/gtest.h>

#include <string>

namespace likeness::test {

inline std::string replaced_once(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "not in the text: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace likeness::test
