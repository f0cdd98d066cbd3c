#include "avatar/speech/boundary_corrections.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/common/order_statistics.h"
#include "avatar/common/word_line_reader.h"
#include "avatar/speech/phone_set.h"

namespace likeness::speech {
namespace {

constexpr const char* kMagic = "likeness-boundary-corrections";
constexpr int kVersion = 1;
constexpr const char* kAny = "*";
constexpr double kSameTime = 1e-6;  // word edges are copies of phone times

constexpr BoundaryKind kKinds[] = {BoundaryKind::kOnset, BoundaryKind::kOffset, BoundaryKind::kPauseIn,
                                   BoundaryKind::kPauseOut, BoundaryKind::kJunction};

// The phone that belongs to the word whose edge this is: the right one where a word starts after
// silence, else the left one (a junction keys on the word that ends).
bool word_on_right(BoundaryKind kind) { return kind == BoundaryKind::kOnset || kind == BoundaryKind::kPauseOut; }

size_t phone_starting_at(const PhoneTiming& timing, double t, size_t from) {
  for (size_t i = from; i < timing.phones.size(); ++i)
    if (std::abs(timing.phones[i].start - t) < kSameTime) return i;
  throw Error("word boundaries: a word edge at " + std::to_string(t) + " s is not a phone boundary");
}

}  // namespace

const char* boundary_kind_name(BoundaryKind kind) {
  switch (kind) {
    case BoundaryKind::kOnset: return "onset";
    case BoundaryKind::kOffset: return "offset";
    case BoundaryKind::kPauseIn: return "pause_in";
    case BoundaryKind::kPauseOut: return "pause_out";
    case BoundaryKind::kJunction: return "junction";
  }
  return "?";
}

std::vector<WordBoundary> word_boundaries(const PhoneTiming& timing, const std::vector<TimeSpan>& words) {
  std::vector<WordBoundary> out;
  const size_t n = timing.phones.size();
  const int word_count = static_cast<int>(words.size());
  std::vector<size_t> first(words.size()), after(words.size());  // phone index of start, of end
  size_t from = 0;
  for (int k = 0; k < word_count; ++k) {
    first[k] = phone_starting_at(timing, words[k].start, from);
    const bool at_audio_end = std::abs(words[k].end - timing.phones.back().end) < kSameTime;
    after[k] = at_audio_end ? n : phone_starting_at(timing, words[k].end, first[k] + 1);
    from = after[k];
  }
  for (int k = 0; k < word_count; ++k) {
    if (first[k] > 0) {
      if (k > 0 && after[k - 1] == first[k])
        out.push_back({BoundaryKind::kJunction, first[k], words[k].start, k, k - 1});
      else
        out.push_back({k == 0 ? BoundaryKind::kOnset : BoundaryKind::kPauseOut, first[k], words[k].start, k, -1});
    }
    const bool junction_next = k + 1 < word_count && first[k + 1] == after[k];
    if (after[k] < n && !junction_next)
      out.push_back({k == word_count - 1 ? BoundaryKind::kOffset : BoundaryKind::kPauseIn, after[k], words[k].end, -1, k});
  }
  return out;
}

BoundaryCorrections BoundaryCorrections::fit(const std::vector<BoundaryExample>& examples, int* skipped) {
  std::map<Key, std::vector<double>> offsets;
  int left_out = 0;
  for (const auto& e : examples) {
    if (e.words.size() != e.truth.size() || e.words.empty()) {
      ++left_out;
      continue;
    }
    std::vector<WordBoundary> boundaries;
    try {
      boundaries = word_boundaries(e.timing, e.words);
    } catch (const Error&) {
      ++left_out;
      continue;
    }
    for (const WordBoundary& b : boundaries) {
      double truth = 0.0;
      if (b.starts_word >= 0 && b.ends_word >= 0)
        truth = 0.5 * (e.truth[b.starts_word].start + e.truth[b.ends_word].end);
      else
        truth = b.starts_word >= 0 ? e.truth[b.starts_word].start : e.truth[b.ends_word].end;
      const std::string& left = e.timing.phones[b.phone - 1].phone;
      const std::string& right = e.timing.phones[b.phone].phone;
      const double offset = truth - b.time;
      offsets[{b.kind, left, right}].push_back(offset);
      offsets[word_on_right(b.kind) ? Key{b.kind, kAny, right} : Key{b.kind, left, kAny}].push_back(offset);
      offsets[{b.kind, kAny, kAny}].push_back(offset);
    }
  }
  if (skipped) *skipped = left_out;
  BoundaryCorrections out;
  for (auto& [key, values] : offsets) {
    if (static_cast<int>(values.size()) < kMinCount) continue;
    const double shift = median(values);
    if (std::abs(shift) <= kMaxShift) out.table_[key] = {shift, static_cast<int>(values.size())};
  }
  return out;
}

double BoundaryCorrections::shift(BoundaryKind kind, const std::string& left, const std::string& right) const {
  const Key keys[] = {{kind, left, right},
                      word_on_right(kind) ? Key{kind, kAny, right} : Key{kind, left, kAny},
                      {kind, kAny, kAny}};
  for (const Key& k : keys)
    if (const auto it = table_.find(k); it != table_.end()) return it->second.shift;
  return 0.0;
}

int BoundaryCorrections::apply(PhoneTiming& timing, std::vector<TimeSpan>& words) const {
  if (table_.empty() || words.empty() || timing.phones.empty()) return 0;
  int moved = 0;
  for (const WordBoundary& b : word_boundaries(timing, words)) {
    TimedPhone& before = timing.phones[b.phone - 1];
    TimedPhone& after = timing.phones[b.phone];
    const auto shortest = [](const TimedPhone& p) { return p.phone == kSilence ? kMinSilence : kMinPhone; };
    const double low = before.start + shortest(before), high = after.end - shortest(after);
    const double wanted = shift(b.kind, before.phone, after.phone);
    if (wanted == 0.0 || low > high) continue;  // nothing to do, or both neighbours at their shortest
    const double t = std::clamp(b.time + wanted, low, high);
    if ((t - b.time) * wanted <= 0.0) continue;  // the clamp would move it the other way, or not at all
    before.end = after.start = t;
    if (b.starts_word >= 0) words[b.starts_word].start = t;
    if (b.ends_word >= 0) words[b.ends_word].end = t;
    ++moved;
  }
  return moved;
}

void BoundaryCorrections::save(const std::filesystem::path& path) const {
  write_file_atomically(path, [&](std::ostream& out) {
    out << kMagic << ' ' << kVersion << '\n' << "entries " << table_.size() << '\n';
    char line[200];
    for (const auto& [key, entry] : table_) {
      const auto& [kind, left, right] = key;
      std::snprintf(line, sizeof line, "%s %s %s %.3f %d\n", boundary_kind_name(kind), left.c_str(), right.c_str(),
                    1000.0 * entry.shift, entry.count);
      out << line;
    }
  });
}

BoundaryCorrections BoundaryCorrections::load(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw Error("boundary corrections '" + path.string() + "' is not a file");
  WordLineReader r(read_file(path), path.string());
  const auto& head = r.line("");
  if (head[0] != kMagic) r.fail("not a boundary-corrections file (bad magic '" + head[0] + "')");
  if (head.size() != 2 || head[1] != std::to_string(kVersion)) r.fail("unsupported boundary-corrections version");
  r.line("entries");
  r.expect_words(2, "'entries <count>'");
  const long long count = r.integer(1, 0, 100000, "entry count");
  BoundaryCorrections out;
  const auto phone_or_any = [&](const std::string& p) {
    if (p != kAny && p != kSilence && !is_cmu_phone(p)) r.fail("'" + p + "' is not a CMU phone, SIL or *");
  };
  for (long long i = 0; i < count; ++i) {
    r.line("");
    r.expect_words(5, "'KIND LEFT RIGHT SHIFT_MS COUNT'");
    const auto& w = r.words();
    const auto kind = std::find_if(std::begin(kKinds), std::end(kKinds),
                                   [&](BoundaryKind k) { return w[0] == boundary_kind_name(k); });
    if (kind == std::end(kKinds)) r.fail("unknown boundary kind '" + w[0] + "'");
    phone_or_any(w[1]);
    phone_or_any(w[2]);
    const double shift_ms = r.real(3, "shift");
    if (std::abs(shift_ms) > 1000.0 * kMaxShift) r.fail("a shift of " + w[3] + " ms is beyond +-500 ms");
    const int n = static_cast<int>(r.integer(4, 1, 100000000, "count"));
    if (!out.table_.emplace(Key{*kind, w[1], w[2]}, Entry{shift_ms / 1000.0, n}).second)
      r.fail("a second entry for " + w[0] + " " + w[1] + " " + w[2]);
  }
  if (!r.at_end()) r.fail("unexpected content after the last entry");
  return out;
}

}  // namespace likeness::speech
