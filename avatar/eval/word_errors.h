#pragma once
// How far a recognised word sequence is from the spoken one: the word-level edit distance
// (substitutions + deletions + insertions, each 1), the numerator of the word error rate that
// speech recognition is reported by. Used by `likeness eval --timing recognised`, where the
// speech path hears the clip without its transcript.
#include <span>
#include <string>
#include <vector>

namespace likeness::eval {

int word_edit_distance(std::span<const std::string> reference, std::span<const std::string> hypothesis);

// Whitespace-separated words, lower case (the align files' and the aligner's spelling).
std::vector<std::string> split_words(const std::string& text);

}  // namespace likeness::eval
