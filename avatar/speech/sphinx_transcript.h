#pragma once
// A transcript as the words PocketSphinx's dictionary spells: lower case, split at anything that
// is not a letter, a digit, an apostrophe inside a word or a UTF-8 multi-byte character (kept for
// the eSpeak fallback). Control characters, punctuation and invalid bytes separate words.
#include <string>
#include <string_view>
#include <vector>

namespace likeness::speech {

std::vector<std::string> transcript_words(std::string_view text);

// "read(2)" -> "read": PocketSphinx marks alternative pronunciations with "(n)".
std::string base_word(std::string_view dictionary_word);

}  // namespace likeness::speech
