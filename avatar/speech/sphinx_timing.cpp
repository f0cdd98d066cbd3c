#include "avatar/speech/sphinx_timing.h"

#include <algorithm>

#include "avatar/common/error.h"
#include "avatar/speech/phone_set.h"

namespace likeness::speech {

TimedWords timing_from_phone_segments(const std::vector<SphinxSegment>& segments,
                                      const std::vector<ExpectedPhone>& expected, int word_count,
                                      double duration) {
  struct Raw {
    TimedPhone phone;
    int word = -1;  // -1 for silence
  };
  std::vector<Raw> raw;
  size_t next = 0;
  const std::string prefix = kPhoneWordPrefix;
  for (const auto& s : segments) {
    const double start = s.first_frame * kSphinxFrameSeconds, end = (s.last_frame + 1) * kSphinxFrameSeconds;
    if (s.word.rfind(prefix, 0) == 0) {
      const std::string phone = s.word.substr(prefix.size());
      if (next >= expected.size() || expected[next].phone != phone)
        throw Error("phone alignment out of step with its grammar at '" + s.word + "' (phone " +
                    std::to_string(next + 1) + " of " + std::to_string(expected.size()) + ")");
      raw.push_back({TimedPhone{phone, expected[next].stress, start, end}, expected[next].word});
      ++next;
    } else if (!raw.empty() && raw.back().word < 0) {
      raw.back().phone.end = end;  // <sil> next to a filler: one SIL
    } else {
      raw.push_back({TimedPhone{std::string(kSilence), 0, start, end}, -1});
    }
  }
  if (next != expected.size())
    throw Error("phone alignment ended after " + std::to_string(next) + " of " + std::to_string(expected.size()) + " phones");

  // Contiguous over [0, duration]: each phone starts where the previous ended; the frames'
  // rounding at the end is absorbed by the last phone (or an added SIL).
  if (!raw.empty() && raw.front().phone.start > 0) raw.insert(raw.begin(), {TimedPhone{std::string(kSilence), 0, 0.0, raw.front().phone.start}, -1});
  TimedWords out;
  out.timing.duration = duration;
  out.word_spans.assign(static_cast<size_t>(word_count), {-1.0, -1.0});
  double at = 0.0;
  for (size_t k = 0; k < raw.size(); ++k) {
    TimedPhone p = raw[k].phone;
    p.start = at;
    p.end = k + 1 == raw.size() ? std::max(duration, p.start) : std::min(p.end, duration);
    if (p.end <= p.start) {
      // Past the audio's end (frame rounding): give the time to nothing; a phone of the
      // transcript must keep a length, so it takes the last millisecond before the end.
      if (raw[k].word < 0) continue;
      auto& prev = out.timing.phones.back();
      p.start = prev.end = std::max(prev.start + 0.0005, duration - 0.001);
      p.end = duration;
    }
    if (raw[k].word < 0 && !out.timing.phones.empty() && out.timing.phones.back().phone == kSilence) {
      out.timing.phones.back().end = p.end;
    } else {
      out.timing.phones.push_back(p);
    }
    at = out.timing.phones.back().end;
    if (raw[k].word >= 0) {
      auto& span = out.word_spans[static_cast<size_t>(raw[k].word)];
      if (span.first < 0) span.first = out.timing.phones.back().start;
      span.second = out.timing.phones.back().end;
    }
  }
  if (!out.timing.phones.empty()) out.timing.phones.back().end = duration;
  return out;
}

}  // namespace likeness::speech
