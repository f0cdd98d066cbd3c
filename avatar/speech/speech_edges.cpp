#include "avatar/speech/speech_edges.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "avatar/speech/phone_set.h"

namespace likeness::speech {
namespace {

bool is_stop(const std::string& p) {
  return p == "P" || p == "B" || p == "T" || p == "D" || p == "K" || p == "G";
}

std::string describe(const char* what, const TimedPhone& p, double from, double to) {
  char text[160];
  std::snprintf(text, sizeof text, "%s phone %s moved from %.2f s to %.2f s (the speech %s)", what, p.phone.c_str(),
                from, to, what[0] == 'f' ? "starts later" : "ends earlier");
  return text;
}

}  // namespace

SpeechExtent speech_extent(const audio::Audio& a) {
  SpeechExtent e;
  const size_t window = static_cast<size_t>(a.sample_rate) / 100;
  if (window == 0 || a.samples.size() < 3 * window) return e;
  std::vector<double> level;
  for (size_t at = 0; at + window <= a.samples.size(); at += window) {
    double sum = 0;
    for (size_t k = at; k < at + window; ++k) sum += double(a.samples[k]) * a.samples[k];
    level.push_back(10 * std::log10(sum / double(window) + 1.0));
  }
  std::vector<double> sorted = level;
  std::sort(sorted.begin(), sorted.end());
  e.floor_db = sorted[sorted.size() / 10];
  e.threshold_db = std::max(e.floor_db + 15.0, sorted.back() - 45.0);
  const auto loud = [&](size_t k) { return k + 2 < level.size() && level[k] > e.threshold_db && level[k + 1] > e.threshold_db && level[k + 2] > e.threshold_db; };
  for (size_t k = 0; k < level.size(); ++k)
    if (loud(k)) {
      e.found = true;
      e.onset = double(k) * 0.01;
      break;
    }
  for (size_t k = level.size(); k-- > 0;)
    if (loud(k)) {
      e.offset = double(k + 3) * 0.01;
      break;
    }
  return e;
}

std::vector<std::string> repair_edge_phones(PhoneTiming& t, const SpeechExtent& e) {
  std::vector<std::string> repairs;
  if (!e.found || t.phones.empty()) return repairs;
  auto& ph = t.phones;
  const auto first = std::find_if(ph.begin(), ph.end(), [](const TimedPhone& p) { return p.phone != kSilence; });
  if (first == ph.end()) return repairs;
  if (first->start < e.onset - kEdgeMaxLead) {
    const double lead = is_stop(first->phone) ? kEdgeStopLead : kEdgeOtherLead;
    const double start = std::min(e.onset - lead, first->end - kEdgeMinPhone);
    if (start > first->start) {
      repairs.push_back(describe("first", *first, first->start, start));
      first->start = start;
      if (first == ph.begin()) {
        ph.insert(ph.begin(), TimedPhone{std::string(kSilence), 0, 0.0, start});
      } else {
        std::prev(first)->end = start;
      }
    }
  }
  const auto last = std::find_if(ph.rbegin(), ph.rend(), [](const TimedPhone& p) { return p.phone != kSilence; });
  if (last->end > e.offset + kEdgeMaxLag) {
    const double end = std::max(e.offset + kEdgeMaxLead, last->start + kEdgeMinPhone);
    if (end < last->end) {
      repairs.push_back(describe("last", *last, last->end, end));
      last->end = end;
      if (last == ph.rbegin()) {
        ph.push_back(TimedPhone{std::string(kSilence), 0, end, t.duration});
      } else {
        std::prev(last)->start = end;
      }
    }
  }
  return repairs;
}

}  // namespace likeness::speech
