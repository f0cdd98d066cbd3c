#pragma once
// PhoneTiming (phone_timing.h) as files other tools read: HTK label files (.lab: "start end
// label" per line, times in 100 ns units) and Praat TextGrids (one IntervalTier, "phones").
// Both are written atomically (atomic_file.h). Times are rounded to 100 ns in both, so a shared
// boundary stays shared.
#include <filesystem>
#include <string>

#include "avatar/speech/phone_timing.h"

namespace likeness::speech {

enum class PhoneLabel {
  kCmuStress,  // CMU dictionary style: vowels with their stress digit, AH0 OW1 AW1 B SIL
  kUnit,       // the model units (phone_set.h unit_name): AH0 OW1 AW B SIL
  kPhone,      // no stress: AH OW AW B SIL
};

std::string phone_label(const TimedPhone& phone, PhoneLabel style = PhoneLabel::kCmuStress);

// The texts. Throw likeness::Error when the timing is not ordered (a phone ends before it starts
// or overlaps the next). Gaps are allowed: the .lab skips them, the TextGrid (whose intervals
// must tile the tier) fills them with empty intervals, as it does before the first phone.
std::string htk_label_text(const PhoneTiming& timing, PhoneLabel style = PhoneLabel::kCmuStress);
std::string praat_textgrid_text(const PhoneTiming& timing, PhoneLabel style = PhoneLabel::kCmuStress);

// Write the texts atomically; throw likeness::Error naming the path on failure.
void write_htk_labels(const std::filesystem::path& path, const PhoneTiming& timing,
                      PhoneLabel style = PhoneLabel::kCmuStress);
void write_praat_textgrid(const std::filesystem::path& path, const PhoneTiming& timing,
                          PhoneLabel style = PhoneLabel::kCmuStress);

}  // namespace likeness::speech
