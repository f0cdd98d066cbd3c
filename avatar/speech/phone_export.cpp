#include "avatar/speech/phone_export.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/speech/phone_set.h"

namespace likeness::speech {
namespace {

int64_t to_100ns(double seconds) { return static_cast<int64_t>(std::llround(seconds * 1e7)); }

// Seconds with seven decimals: exact for 100 ns steps, what Praat writes for such times.
std::string seconds_text(int64_t ticks) {
  std::ostringstream out;
  out << ticks / 10000000 << '.';
  const std::string frac = std::to_string(ticks % 10000000);
  out << std::string(7 - frac.size(), '0') << frac;
  return out.str();
}

struct Interval {
  int64_t start, end;
  std::string label;
};

// The phones in 100 ns ticks, checked for order.
std::vector<Interval> intervals(const PhoneTiming& timing, PhoneLabel style) {
  std::vector<Interval> out;
  for (size_t k = 0; k < timing.phones.size(); ++k) {
    const TimedPhone& p = timing.phones[k];
    const Interval i{to_100ns(p.start), to_100ns(p.end), phone_label(p, style)};
    if (i.start < 0 || i.end <= i.start)
      throw Error("phone timing: phone " + std::to_string(k) + " (" + p.phone + ") runs from " +
                  std::to_string(p.start) + " s to " + std::to_string(p.end) + " s");
    if (!out.empty() && i.start < out.back().end)
      throw Error("phone timing: phone " + std::to_string(k) + " (" + p.phone + ") starts before phone " +
                  std::to_string(k - 1) + " ends");
    out.push_back(i);
  }
  return out;
}

std::string praat_string(const std::string& text) {  // Praat doubles a quote inside a string
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string phone_label(const TimedPhone& phone, PhoneLabel style) {
  if (phone.phone == kSilence || !is_vowel(phone.phone) || style == PhoneLabel::kPhone) return phone.phone;
  if (style == PhoneLabel::kUnit) return unit_name(phone.phone, phone.stress);
  return phone.phone + std::to_string(phone.stress);
}

std::string htk_label_text(const PhoneTiming& timing, PhoneLabel style) {
  std::ostringstream out;
  for (const Interval& i : intervals(timing, style)) out << i.start << ' ' << i.end << ' ' << i.label << '\n';
  return out.str();
}

std::string praat_textgrid_text(const PhoneTiming& timing, PhoneLabel style) {
  const std::vector<Interval> phones = intervals(timing, style);
  const int64_t xmax = std::max(to_100ns(timing.duration), phones.empty() ? int64_t{0} : phones.back().end);
  std::vector<Interval> tiled;  // the tier must cover [0, xmax] without gaps
  int64_t at = 0;
  for (const Interval& i : phones) {
    if (i.start > at) tiled.push_back({at, i.start, ""});
    tiled.push_back(i);
    at = i.end;
  }
  if (at < xmax || tiled.empty()) tiled.push_back({at, std::max(xmax, at + 1), ""});
  const int64_t end = tiled.back().end;

  std::ostringstream out;
  out << "File type = \"ooTextFile\"\n"
      << "Object class = \"TextGrid\"\n\n"
      << "xmin = 0\n"
      << "xmax = " << seconds_text(end) << "\n"
      << "tiers? <exists>\n"
      << "size = 1\n"
      << "item []:\n"
      << "    item [1]:\n"
      << "        class = \"IntervalTier\"\n"
      << "        name = \"phones\"\n"
      << "        xmin = 0\n"
      << "        xmax = " << seconds_text(end) << "\n"
      << "        intervals: size = " << tiled.size() << "\n";
  for (size_t k = 0; k < tiled.size(); ++k) {
    out << "        intervals [" << k + 1 << "]:\n"
        << "            xmin = " << seconds_text(tiled[k].start) << "\n"
        << "            xmax = " << seconds_text(tiled[k].end) << "\n"
        << "            text = " << praat_string(tiled[k].label) << "\n";
  }
  return out.str();
}

void write_htk_labels(const std::filesystem::path& path, const PhoneTiming& timing, PhoneLabel style) {
  const std::string text = htk_label_text(timing, style);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

void write_praat_textgrid(const std::filesystem::path& path, const PhoneTiming& timing, PhoneLabel style) {
  const std::string text = praat_textgrid_text(timing, style);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace likeness::speech
