#pragma once
// Pronunciations with lexical stress, from the CMU dictionary as Debian's festlex-cmu ships it
// (/usr/share/festival/dicts/cmu/cmudict-0.4.out: Festival entries such as
// ("zero" nil (((z ih) 1) ((r ow) 0))) — syllables with stress 0/1). Festival's "ax" is the CMU
// AH, unstressed. Entries that repeat a word (different parts of speech) are alternative
// pronunciations, kept in file order; the first is the most frequent.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace likeness::speech {

struct Pronunciation {
  std::vector<std::string> units;  // model units (phone_set.h), e.g. Z IH1 R OW0
};

class Lexicon {
 public:
  static std::filesystem::path default_path();  // the festlex-cmu file

  // Loads the whole lexicon, or only `only_words` when given (lower case). Throws
  // likeness::Error naming the file when it is missing (install festlex-cmu) or malformed.
  static Lexicon load(const std::filesystem::path& path, const std::vector<std::string>& only_words = {});
  static Lexicon parse(const std::string& text, const std::string& source_name,
                       const std::vector<std::string>& only_words = {});

  // Pronunciations of a word (any case); empty when the word is unknown.
  const std::vector<Pronunciation>& lookup(const std::string& word) const;
  size_t size() const { return entries_.size(); }

 private:
  std::map<std::string, std::vector<Pronunciation>> entries_;
};

}  // namespace likeness::speech
