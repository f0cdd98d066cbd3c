// The word edit distance behind eval's recognition word error rate, on planted sequences.
#include "avatar/eval/word_errors.h"

#include <gtest/gtest.h>

namespace likeness::eval {
namespace {

int distance(const std::string& reference, const std::string& hypothesis) {
  const auto r = split_words(reference), h = split_words(hypothesis);
  return word_edit_distance(r, h);
}

TEST(WordErrors, CountsSubstitutionsDeletionsAndInsertions) {
  EXPECT_EQ(distance("bin blue at f two now", "bin blue at f two now"), 0);
  EXPECT_EQ(distance("bin blue at f two now", "bin blue at s two now"), 1);     // one substituted
  EXPECT_EQ(distance("bin blue at f two now", "bin blue f two now"), 1);        // one deleted
  EXPECT_EQ(distance("bin blue at f two now", "bin blue at at f two now"), 1);  // one inserted
  EXPECT_EQ(distance("bin blue at f two now", "and it has a full now"), 5);
  EXPECT_EQ(distance("bin blue at f two now", ""), 6);
  EXPECT_EQ(distance("", "a b"), 2);
  // Order counts: the same words shuffled are not a match.
  EXPECT_EQ(distance("a b c", "c b a"), 2);
}

TEST(WordErrors, SplitsOnAnyWhitespaceAndLowersCase) {
  const std::vector<std::string> expected = {"set", "red", "by", "q", "nine", "soon"};
  EXPECT_EQ(split_words("  SET red\tby\nQ nine  soon "), expected);
  EXPECT_TRUE(split_words(" \t\n").empty());
}

}  // namespace
}  // namespace likeness::eval
