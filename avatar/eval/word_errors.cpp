#include "avatar/eval/word_errors.h"

#include <algorithm>
#include <cctype>
#include <numeric>
#include <sstream>

namespace likeness::eval {

int word_edit_distance(std::span<const std::string> reference, std::span<const std::string> hypothesis) {
  // One row of the dynamic programme at a time: row[j] = distance of reference[0..i) to
  // hypothesis[0..j).
  std::vector<int> row(hypothesis.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (size_t i = 1; i <= reference.size(); ++i) {
    int diagonal = row[0];
    row[0] = int(i);
    for (size_t j = 1; j <= hypothesis.size(); ++j) {
      const int substitution = diagonal + (reference[i - 1] == hypothesis[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({substitution, row[j] + 1, row[j - 1] + 1});
    }
  }
  return row.back();
}

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) {
    std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    words.push_back(w);
  }
  return words;
}

}  // namespace likeness::eval
