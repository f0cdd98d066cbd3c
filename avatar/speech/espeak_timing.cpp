#include "avatar/speech/espeak_timing.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "avatar/speech/espeak_phones.h"
#include "avatar/speech/espeak_stress.h"
#include "avatar/speech/phone_set.h"

namespace likeness::speech {
namespace {

struct Segment {
  std::string name;
  EspeakPhone phone;
  int64_t start = 0;  // samples in the whole track
  int64_t end = 0;
  int stress = 0;

  bool is_pause() const { return phone.kind == EspeakPhoneKind::kPause; }
  std::string_view last_cmu() const { return phone.size() == 2 ? phone.cmu[1] : phone.cmu[0]; }
};

Segment pause_segment(int64_t start, int64_t end) {
  return {"_", map_espeak_phone("_"), start, end, 0};
}

int64_t to_samples(double seconds) { return static_cast<int64_t>(std::llround(seconds * kEspeakSampleRate)); }
double to_seconds(int64_t samples) { return static_cast<double>(samples) / kEspeakSampleRate; }

// Step 1 and 2: one piece's events as segments starting at `offset`.
void add_piece(const EspeakPiece& piece, int64_t offset, std::vector<Segment>& out, TimedAudio& result) {
  const auto length = static_cast<int64_t>(piece.audio.size());
  if (length == 0) return;
  std::vector<EspeakEvent> events = piece.events;
  for (EspeakEvent& e : events) e.sample = std::clamp<int64_t>(e.sample, 0, length);
  std::stable_sort(events.begin(), events.end(), [](const EspeakEvent& a, const EspeakEvent& b) { return a.sample < b.sample; });

  std::vector<std::string> names;
  for (const EspeakEvent& e : events) names.push_back(e.name);
  const StressAlignment stress = align_stress(names, parse_espeak_phonemes(piece.phonemes));
  result.unstressed_fallbacks += stress.unmatched_vowels;

  const int64_t first = events.empty() ? length : events.front().sample;
  if (first > 0) out.push_back(pause_segment(offset, offset + first));
  for (size_t k = 0; k < events.size(); ++k) {
    Segment s{events[k].name, map_espeak_phone(events[k].name), offset + events[k].sample,
              offset + (k + 1 < events.size() ? events[k + 1].sample : length), stress.stress[k]};
    if (!s.phone.known) ++result.unknown_phonemes[s.name];
    out.push_back(std::move(s));
  }
}

// Step 3.
std::vector<Segment> merge(const std::vector<Segment>& segments) {
  std::vector<Segment> out;
  for (const Segment& s : segments) {
    if (s.end <= s.start) continue;
    if (!out.empty()) {
      Segment& prev = out.back();
      const bool absorbed = s.phone.kind == EspeakPhoneKind::kMarker || (s.is_pause() && prev.is_pause()) ||
                            (s.name == "r-" && !prev.is_pause() && prev.last_cmu() == "ER");
      if (absorbed) {
        prev.end = s.end;
        continue;
      }
    }
    if (s.phone.kind == EspeakPhoneKind::kMarker) {
      out.push_back(pause_segment(s.start, s.end));  // a marker with nothing before it
      continue;
    }
    out.push_back(s);
  }
  return out;
}

// Step 4. A stop as the first sound will take its closure out of the leading SIL (step 5), so
// that SIL gets the closure's time on top.
void pad_edges(std::vector<Segment>& segments, int64_t edge, int64_t closure, std::vector<int16_t>& audio) {
  const auto lead = segments.front().is_pause() ? segments.front().end - segments.front().start : 0;
  const size_t first_sound = segments.front().is_pause() ? 1 : 0;
  const bool stop_first = first_sound < segments.size() && segments[first_sound].phone.closure_before_release;
  const int64_t front = std::max<int64_t>(edge + (stop_first ? closure : 0) - lead, 0);
  if (front > 0) {
    audio.insert(audio.begin(), static_cast<size_t>(front), int16_t{0});
    for (Segment& s : segments) {
      s.start += front;
      s.end += front;
    }
    if (segments.front().is_pause()) segments.front().start = 0;
    else segments.insert(segments.begin(), pause_segment(0, front));
  }
  const auto tail = segments.back().is_pause() ? segments.back().end - segments.back().start : 0;
  const int64_t back = std::max<int64_t>(edge - tail, 0);
  if (back > 0) {
    const auto end = static_cast<int64_t>(audio.size());
    audio.insert(audio.end(), static_cast<size_t>(back), int16_t{0});
    if (segments.back().is_pause()) segments.back().end = end + back;
    else segments.push_back(pause_segment(end, end + back));
  }
}

// Step 5.
void move_closures(std::vector<Segment>& segments, int64_t lead, int64_t min_phone) {
  for (size_t k = 1; k < segments.size(); ++k) {
    if (!segments[k].phone.closure_before_release) continue;
    Segment& prev = segments[k - 1];
    const int64_t start = std::max(segments[k].start - lead, prev.start + min_phone);
    if (start >= segments[k].start) continue;
    prev.end = start;
    segments[k].start = start;
  }
}

// Step 6.
void expand(const Segment& s, std::vector<TimedPhone>& out) {
  const double start = to_seconds(s.start), end = to_seconds(s.end);
  if (s.is_pause()) {
    out.push_back({std::string(kSilence), 0, start, end});
    return;
  }
  const auto stress_of = [&](std::string_view cmu, bool first) { return first && is_vowel(cmu) ? s.stress : 0; };
  if (s.phone.size() == 1) {
    out.push_back({std::string(s.phone.cmu[0]), stress_of(s.phone.cmu[0], true), start, end});
    return;
  }
  const double share = s.phone.syllabic ? kSyllabicShare : kPairFirstShare;
  const double split = start + share * (end - start);
  out.push_back({std::string(s.phone.cmu[0]), stress_of(s.phone.cmu[0], true), start, split});
  out.push_back({std::string(s.phone.cmu[1]), stress_of(s.phone.cmu[1], false), split, end});
}

}  // namespace

TimedAudio build_timed_audio(const std::vector<EspeakPiece>& pieces, const EspeakTimingOptions& options) {
  TimedAudio result;
  std::vector<Segment> segments;
  for (const EspeakPiece& piece : pieces) {
    add_piece(piece, static_cast<int64_t>(result.audio.size()), segments, result);
    result.audio.insert(result.audio.end(), piece.audio.begin(), piece.audio.end());
  }
  segments = merge(segments);
  if (segments.empty()) return result;  // no audio

  const int64_t closure = to_samples(options.closure_lead);
  pad_edges(segments, to_samples(options.edge_silence), closure, result.audio);
  move_closures(segments, closure, to_samples(options.min_phone));
  for (const Segment& s : segments) expand(s, result.timing.phones);
  result.timing.duration = to_seconds(static_cast<int64_t>(result.audio.size()));

  assert(result.timing.phones.front().start == 0.0);
  assert(result.timing.phones.back().end == result.timing.duration);
  for (size_t k = 0; k < result.timing.phones.size(); ++k) {
    assert(result.timing.phones[k].end > result.timing.phones[k].start);
    assert(k == 0 || result.timing.phones[k].start == result.timing.phones[k - 1].end);
  }
  return result;
}

}  // namespace likeness::speech
