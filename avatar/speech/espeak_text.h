#pragma once
// Text on its way to eSpeak NG: made valid UTF-8 and split into pieces eSpeak handles well.
// eSpeak itself speaks numbers, abbreviations and symbols, and pauses at punctuation; nothing
// here rewrites words. SSML and [[phoneme]] input stay off (the synthesiser never sets
// espeakSSML or espeakPHONEMES), so '<' and "[[" in the text are just characters.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace likeness::speech {

struct CleanText {
  std::string text;             // valid UTF-8
  size_t characters = 0;        // code points in text
  size_t invalid_sequences = 0; // runs of bytes that were not UTF-8, each now one space
  size_t control_characters = 0;  // C0/C1 controls and DEL (tab, CR, LF kept), each now a space
};

// Decodes by RFC 3629: overlong forms, surrogates and code points past U+10FFFF are invalid.
CleanText clean_text(std::string_view raw);

// True when the text has nothing but whitespace.
bool is_blank(std::string_view text);

// Splits valid UTF-8 into pieces of at most max_characters code points, at sentence ends
// (. ! ? or … then white space, not after Mr. Mrs. Dr. St. and similar, nor after a single
// letter) and at line breaks where it can, packing whole sentences greedily. A longer sentence
// is cut after its last , ; : before the limit, else at its last space, else between two code
// points. Pieces keep every character; concatenated they give the text back.
std::vector<std::string> split_sentences(std::string_view text, size_t max_characters);

}  // namespace likeness::speech
