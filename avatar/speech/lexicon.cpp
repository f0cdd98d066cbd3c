#include "avatar/speech/lexicon.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/speech/phone_set.h"

namespace likeness::speech {
namespace {

std::string to_lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}
std::string to_upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

// Parses the part after the word and the part-of-speech: (((z ih) 1) ((r ow) 0))
bool parse_syllables(const std::string& body, Pronunciation& out) {
  size_t i = 0;
  const auto skip = [&] {
    while (i < body.size() && body[i] == ' ') ++i;
  };
  skip();
  if (i >= body.size() || body[i] != '(') return false;
  ++i;
  while (true) {
    skip();
    if (i < body.size() && body[i] == ')') return !out.units.empty();
    if (body.compare(i, 2, "((") != 0) return false;
    i += 2;
    const size_t close = body.find(')', i);
    if (close == std::string::npos) return false;
    std::istringstream phones(body.substr(i, close - i));
    i = close + 1;
    skip();
    if (i >= body.size() || !std::isdigit(static_cast<unsigned char>(body[i]))) return false;
    const int stress = body[i] - '0';
    ++i;
    skip();
    if (i >= body.size() || body[i] != ')') return false;
    ++i;
    std::string phone;
    while (phones >> phone) {
      std::string cmu = phone == "ax" ? "AH" : to_upper(phone);
      if (!is_cmu_phone(cmu)) return false;
      out.units.push_back(unit_name(cmu, phone == "ax" ? 0 : (is_vowel(cmu) ? stress : 0)));
    }
  }
}

}  // namespace

std::filesystem::path Lexicon::default_path() { return "/usr/share/festival/dicts/cmu/cmudict-0.4.out"; }

Lexicon Lexicon::load(const std::filesystem::path& path, const std::vector<std::string>& only_words) {
  if (!std::filesystem::exists(path))
    throw Error("pronunciation dictionary '" + path.string() + "' not found (Debian package festlex-cmu)");
  return parse(read_file(path), path.string(), only_words);
}

Lexicon Lexicon::parse(const std::string& text, const std::string& source, const std::vector<std::string>& only_words) {
  std::set<std::string> wanted;
  for (const auto& w : only_words) wanted.insert(to_lower(w));
  Lexicon lexicon;
  std::istringstream in(text);
  std::string line;
  int number = 0, entries = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] != '(') continue;  // comments and the MNCL header
    const size_t end_word = line.find('"', 2);
    if (line.size() < 3 || line[1] != '"' || end_word == std::string::npos)
      throw Error(source + ":" + std::to_string(number) + ": malformed entry");
    const std::string word = to_lower(line.substr(2, end_word - 2));
    if (!wanted.empty() && !wanted.count(word)) continue;
    const size_t body = line.find('(', end_word);
    Pronunciation p;
    if (body == std::string::npos || !parse_syllables(line.substr(body, line.rfind(')') - body), p))
      throw Error(source + ":" + std::to_string(number) + ": cannot read the pronunciation of '" + word + "'");
    auto& list = lexicon.entries_[word];
    if (std::none_of(list.begin(), list.end(), [&](const Pronunciation& q) { return q.units == p.units; }))
      list.push_back(std::move(p));
    ++entries;
  }
  if (entries == 0 && wanted.empty()) throw Error(source + ": no dictionary entries found");
  return lexicon;
}

const std::vector<Pronunciation>& Lexicon::lookup(const std::string& word) const {
  static const std::vector<Pronunciation> none;
  const auto it = entries_.find(to_lower(word));
  return it == entries_.end() ? none : it->second;
}

}  // namespace likeness::speech
