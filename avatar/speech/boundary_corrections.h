#pragma once
// Word-boundary corrections for the speech aligner: where PocketSphinx's generic acoustic models
// put a word boundary and where the reference labelling of the training corpus puts it differ
// systematically, by the phones on either side (on GRID s1 a word ending in a vowel before a
// pause ends 20 ms early, a stop's closure is counted to the word before...). The table holds the
// median offset per boundary kind and phone pair, learned from the training clips' aligned words
// against their align files; applying it moves each word boundary of an alignment by its entry.
// Measured on the dev clips (docs/speech-alignment.md): word boundaries median / p90 20 / 60 ms
// before, 10 / 40 after.
//
// The file: "likeness-boundary-corrections 1", "entries N", then N lines
// "KIND LEFT RIGHT SHIFT_MS COUNT" (LEFT / RIGHT a CMU phone, SIL or * for any).
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "avatar/speech/phone_timing.h"

namespace likeness::speech {

struct TimeSpan {
  double start = 0.0, end = 0.0;  // seconds
};

// Where a word boundary sits: the first word's start after leading silence (onset), the last
// word's end before trailing silence (offset), a word ending into a pause (pause_in), a word
// starting after one (pause_out), or two words meeting with no pause (junction).
enum class BoundaryKind { kOnset, kOffset, kPauseIn, kPauseOut, kJunction };
const char* boundary_kind_name(BoundaryKind kind);

struct WordBoundary {
  BoundaryKind kind;
  size_t phone;  // the boundary is the start of timing.phones[phone] (and the end of the one before)
  double time;   // seconds, as aligned
  // Indices into the words: the word this boundary starts and/or ends (-1 for none).
  int starts_word = -1, ends_word = -1;
};

// The word boundaries of an alignment whose `words` spans start and end on phone boundaries of
// `timing` (as the aligner's do). A word edge at the very start or end of the audio has no phone
// on its outer side and is left out. Throws likeness::Error when a word edge is not a phone boundary.
std::vector<WordBoundary> word_boundaries(const PhoneTiming& timing, const std::vector<TimeSpan>& words);

// One training clip: the aligner's timing and words, and the reference word spans (same words).
struct BoundaryExample {
  PhoneTiming timing;
  std::vector<TimeSpan> words;
  std::vector<TimeSpan> truth;
};

class BoundaryCorrections {
 public:
  // An entry needs this many boundaries behind it; rarer phone pairs fall back to the kind and
  // the phone on the word's side, then to the kind alone.
  static constexpr int kMinCount = 3;
  // A moved boundary leaves each phone next to it at least 3 aligner frames, as PocketSphinx's
  // 3-state phones do (and the HMM stage's 3-state phones need 3 frames at 100 fps), and SIL 6
  // (the HMM stage's 5-state SIL, plus a frame for boundaries that fall between frames).
  static constexpr double kMinPhone = 0.030;
  static constexpr double kMinSilence = 0.060;
  // A larger median offset is left out of the table (and refused by load()): a damaged
  // reference, not a convention.
  static constexpr double kMaxShift = 0.500;

  BoundaryCorrections() = default;
  // Examples whose word count differs from the truth's, or whose words are not on phone
  // boundaries, are skipped (counted in `skipped`).
  static BoundaryCorrections fit(const std::vector<BoundaryExample>& examples, int* skipped = nullptr);

  // The shift (seconds, + later) for a boundary between `left` and `right`; 0 when no entry applies.
  double shift(BoundaryKind kind, const std::string& left, const std::string& right) const;
  // Moves every word boundary of `timing` and `words` by its shift, clamped so the phones on
  // either side keep kMinPhone (kMinSilence for SIL); a boundary the clamp would move against
  // its shift (a neighbour already short) stays. The contract holds afterwards. Returns how many
  // moved.
  int apply(PhoneTiming& timing, std::vector<TimeSpan>& words) const;

  bool empty() const { return table_.empty(); }
  size_t size() const { return table_.size(); }

  // Written to a temporary file and renamed. load() throws likeness::Error "<file>:<line>: <cause>".
  void save(const std::filesystem::path& path) const;
  static BoundaryCorrections load(const std::filesystem::path& path);

 private:
  struct Entry {
    double shift = 0.0;  // seconds
    int count = 0;
  };
  using Key = std::tuple<BoundaryKind, std::string, std::string>;  // "*" for any phone
  std::map<Key, Entry> table_;
};

}  // namespace likeness::speech
