#pragma once
// Reading the GRID audiovisual corpus (Cooke, Barker, Cunningham, Shao, JASA 120(5), 2006;
// CC BY 4.0) as laid out in ../shared/data/grid-s1: video/<id>.mp4 and align/<id>.align.
//
// An align file has one word per line, "start end word", times in 1/25000 s (1000 units = one
// frame at 25 fps); "sil" and "sp" mark silence and short pauses. The sentence is also coded in
// the clip id, six characters: command, colour, preposition, letter, digit, adverb
// ("bbaf2n" = "bin blue at f two now").
//
// A bad file is an expected outcome in a dataset run: read_corpus() lists it with its reason and
// goes on; the single-file functions throw likeness::Error naming the file, the line and the cause.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace likeness::capture {

inline constexpr int32_t kAlignUnitsPerSecond = 25000;

struct AlignedWord {
  int32_t start = 0;  // 1/25000 s
  int32_t end = 0;    // 1/25000 s, > start
  std::string word;   // lower case as in the file; "sil" / "sp" for silence

  bool is_silence() const { return word == "sil" || word == "sp"; }
  double start_seconds() const { return start / double(kAlignUnitsPerSecond); }
  double end_seconds() const { return end / double(kAlignUnitsPerSecond); }
};

// Parses an align file's text. Blank lines are skipped. Throws likeness::Error
// "<source_name>:<line>: <cause>" for a line that is not "start end word" with integer times,
// a word that is not lower-case letters, end <= start, a word that starts before the previous one
// ends (non-monotonic), or a file without words.
std::vector<AlignedWord> parse_align(std::string_view text, const std::string& source_name);
std::vector<AlignedWord> load_align(const std::filesystem::path& path);

// The six words coded by a GRID clip id; throws likeness::Error naming the id and the bad
// position when it is not a valid id (length 6, letter 'w' is not used, digit 'z' = zero).
std::vector<std::string> decode_sentence(std::string_view clip_id);
std::string decode_sentence_text(std::string_view clip_id);  // words joined by single spaces

// The non-silence words of an alignment, in order.
std::vector<std::string> spoken_words(const std::vector<AlignedWord>& words);

// Throws likeness::Error naming the clip when the alignment's spoken words differ from the
// sentence its id codes.
void check_alignment_matches_id(std::string_view clip_id, const std::vector<AlignedWord>& words);

// Frame index (0-based) of a time in align units, at the given frame rate.
int align_units_to_frame(int32_t units, double fps);

struct CorpusClip {
  std::string id;
  std::filesystem::path video;
  std::filesystem::path align;
  std::vector<AlignedWord> words;
};

struct CorpusFileError {
  std::filesystem::path path;
  std::string reason;
};

struct Corpus {
  std::vector<CorpusClip> clips;         // good clips, sorted by id
  std::vector<CorpusFileError> errors;   // one entry per bad or unpaired file
};

// Lists the clips of a GRID speaker folder (video/ and align/ under data_dir). A clip is good when
// both files exist, the align file parses and its words match the id. Every other id (a video
// without an align file or the reverse, a bad align file, a mismatched sentence, an id that does
// not decode) goes to errors with its reason. Throws likeness::Error only when data_dir or one of
// its two subfolders cannot be listed at all.
Corpus read_corpus(const std::filesystem::path& data_dir);

}  // namespace likeness::capture
