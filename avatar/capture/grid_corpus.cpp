#include "avatar/capture/grid_corpus.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <system_error>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"

namespace likeness::capture {
namespace {

struct CodeWord {
  char code;
  const char* word;
};

// Positions of a GRID id: command, colour, preposition, letter, digit, adverb.
constexpr CodeWord kCommands[] = {{'b', "bin"}, {'l', "lay"}, {'p', "place"}, {'s', "set"}};
constexpr CodeWord kColours[] = {{'b', "blue"}, {'g', "green"}, {'r', "red"}, {'w', "white"}};
constexpr CodeWord kPrepositions[] = {{'a', "at"}, {'b', "by"}, {'i', "in"}, {'w', "with"}};
constexpr CodeWord kDigits[] = {{'z', "zero"}, {'1', "one"}, {'2', "two"},   {'3', "three"},
                                {'4', "four"}, {'5', "five"}, {'6', "six"}, {'7', "seven"},
                                {'8', "eight"}, {'9', "nine"}};
constexpr CodeWord kAdverbs[] = {{'a', "again"}, {'n', "now"}, {'p', "please"}, {'s', "soon"}};

template <size_t N>
const char* lookup(const CodeWord (&table)[N], char code) {
  for (const CodeWord& entry : table)
    if (entry.code == code) return entry.word;
  return nullptr;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > begin) fields.push_back(line.substr(begin, i - begin));
  }
  return fields;
}

bool parse_int(std::string_view field, int32_t& value) {
  const char* first = field.data();
  const char* last = field.data() + field.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && end == last;
}

bool is_lower_word(std::string_view word) {
  return !word.empty() &&
         std::all_of(word.begin(), word.end(), [](char c) { return c >= 'a' && c <= 'z'; });
}

std::string at_line(const std::string& source_name, size_t line_number) {
  return source_name + ":" + std::to_string(line_number) + ": ";
}

}  // namespace

std::vector<AlignedWord> parse_align(std::string_view text, const std::string& source_name) {
  std::vector<AlignedWord> words;
  size_t line_number = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::vector<std::string_view> fields = split_fields(line);
    if (fields.empty()) continue;
    const std::string where = at_line(source_name, line_number);
    if (fields.size() != 3)
      throw Error(where + "expected 'start end word', found " + std::to_string(fields.size()) +
                  " fields in '" + std::string(line) + "'");
    AlignedWord word;
    if (!parse_int(fields[0], word.start) || word.start < 0)
      throw Error(where + "start time '" + std::string(fields[0]) +
                  "' is not a non-negative integer (units of 1/25000 s)");
    if (!parse_int(fields[1], word.end) || word.end < 0)
      throw Error(where + "end time '" + std::string(fields[1]) +
                  "' is not a non-negative integer (units of 1/25000 s)");
    if (!is_lower_word(fields[2]))
      throw Error(where + "word '" + std::string(fields[2]) + "' is not lower-case letters");
    word.word = std::string(fields[2]);
    if (word.end <= word.start)
      throw Error(where + "end " + std::to_string(word.end) + " is not after start " +
                  std::to_string(word.start));
    if (!words.empty() && word.start < words.back().end)
      throw Error(where + "times are not monotonic: '" + word.word + "' starts at " +
                  std::to_string(word.start) + ", before '" + words.back().word + "' ends at " +
                  std::to_string(words.back().end));
    words.push_back(std::move(word));
  }
  if (words.empty()) throw Error(source_name + ": no words (empty align file)");
  return words;
}

std::vector<AlignedWord> load_align(const std::filesystem::path& path) {
  return parse_align(read_file(path), path.string());
}

std::vector<std::string> decode_sentence(std::string_view clip_id) {
  const std::string quoted = "clip id '" + std::string(clip_id) + "'";
  if (clip_id.size() != 6)
    throw Error(quoted + " is not a GRID id: expected 6 characters, found " +
                std::to_string(clip_id.size()));
  struct Slot {
    const char* name;
    const char* word;
  };
  const char letter = clip_id[3];
  const bool letter_ok = letter >= 'a' && letter <= 'z' && letter != 'w';
  const std::string letter_word(1, letter);
  const Slot slots[6] = {
      {"a command (b/l/p/s)", lookup(kCommands, clip_id[0])},
      {"a colour (b/g/r/w)", lookup(kColours, clip_id[1])},
      {"a preposition (a/b/i/w)", lookup(kPrepositions, clip_id[2])},
      {"a letter (a..z without w)", letter_ok ? letter_word.c_str() : nullptr},
      {"a digit (z, 1..9)", lookup(kDigits, clip_id[4])},
      {"an adverb (a/n/p/s)", lookup(kAdverbs, clip_id[5])},
  };
  std::vector<std::string> words;
  for (size_t i = 0; i < 6; ++i) {
    if (slots[i].word == nullptr)
      throw Error(quoted + " is not a GRID id: '" + std::string(1, clip_id[i]) + "' at position " +
                  std::to_string(i + 1) + " is not " + std::string(slots[i].name) + " code");
    words.emplace_back(slots[i].word);
  }
  return words;
}

std::string decode_sentence_text(std::string_view clip_id) {
  std::string text;
  for (const std::string& word : decode_sentence(clip_id)) {
    if (!text.empty()) text += ' ';
    text += word;
  }
  return text;
}

std::vector<std::string> spoken_words(const std::vector<AlignedWord>& words) {
  std::vector<std::string> spoken;
  for (const AlignedWord& word : words)
    if (!word.is_silence()) spoken.push_back(word.word);
  return spoken;
}

void check_alignment_matches_id(std::string_view clip_id, const std::vector<AlignedWord>& words) {
  const std::vector<std::string> expected = decode_sentence(clip_id);
  const std::vector<std::string> found = spoken_words(words);
  if (found == expected) return;
  auto join = [](const std::vector<std::string>& list) {
    std::string text;
    for (const std::string& word : list) text += (text.empty() ? "" : " ") + word;
    return text;
  };
  throw Error("clip '" + std::string(clip_id) + "': align words '" + join(found) +
              "' differ from the sentence its id codes, '" + join(expected) + "'");
}

int align_units_to_frame(int32_t units, double fps) {
  return static_cast<int>(std::floor(units * fps / kAlignUnitsPerSecond + 1e-9));
}

Corpus read_corpus(const std::filesystem::path& data_dir) {
  namespace fs = std::filesystem;
  const fs::path video_dir = data_dir / "video";
  const fs::path align_dir = data_dir / "align";
  // id -> (video path, align path); an empty path means that file is missing.
  std::map<std::string, std::pair<fs::path, fs::path>> pairs;
  auto scan = [&](const fs::path& dir, const char* extension, bool is_video) {
    std::error_code ec;
    fs::directory_iterator it(dir, ec);
    if (ec) throw Error("cannot list GRID folder '" + dir.string() + "': " + ec.message());
    for (const fs::directory_entry& entry : it) {
      if (!entry.is_regular_file(ec) || entry.path().extension() != extension) continue;
      auto& slot = pairs[entry.path().stem().string()];
      (is_video ? slot.first : slot.second) = entry.path();
    }
  };
  scan(video_dir, ".mp4", true);
  scan(align_dir, ".align", false);

  Corpus corpus;
  for (const auto& [id, paths] : pairs) {
    const auto& [video, align] = paths;
    if (align.empty()) {
      corpus.errors.push_back({video, "no align file " + (align_dir / (id + ".align")).string()});
      continue;
    }
    if (video.empty()) {
      corpus.errors.push_back({align, "no video file " + (video_dir / (id + ".mp4")).string()});
      continue;
    }
    try {
      CorpusClip clip{id, video, align, load_align(align)};
      check_alignment_matches_id(id, clip.words);
      corpus.clips.push_back(std::move(clip));
    } catch (const Error& error) {
      corpus.errors.push_back({align, error.what()});
    }
  }
  return corpus;
}

}  // namespace likeness::capture
