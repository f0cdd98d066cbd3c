#pragma once
// Stage phones of `likeness train`: every clip's recorded audio aligned to its transcript by the
// speech aligner (PocketSphinx, the same path `likeness say --audio` and `likeness eval` use),
// cached per clip in WORK/phones/<id>.phones. The HMM stage trains each phone model on the video
// frames inside that phone's acoustic segment, so the models learn the mouth shape that goes
// with the sound where synthesis will later place it (docs/training.md: why not embedded
// re-estimation on the video alone).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "avatar/speech/boundary_corrections.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::train {

struct PhoneJob {
  std::string id;
  std::filesystem::path media;  // audio or video file with the clip's sound
  std::string transcript;       // the spoken words, space separated
};

struct PhoneStageOptions {
  std::filesystem::path cache_dir;  // empty: no cache
  unsigned threads = 2;
  std::function<void(const std::string&)> log = [](const std::string&) {};
  std::function<void(size_t done, size_t total)> progress;
};

// One clip's alignment: its phones and its words' spans (as the aligner returned them, before any
// boundary corrections: those are learned from these).
struct AlignedPhones {
  speech::PhoneTiming timing;
  std::vector<speech::TimeSpan> words;  // empty in a version-1 file
};

struct PhoneStageResult {
  std::vector<std::optional<AlignedPhones>> timings;  // per job; empty where alignment failed
  size_t aligned = 0, from_cache = 0, failed = 0;
};

// Per-clip failures (the aligner refuses a poor fit, unreadable audio) are logged and leave
// that clip's timing empty. Throws likeness::Error only when the aligner cannot start (no
// acoustic model installed).
PhoneStageResult align_phones(const std::vector<PhoneJob>& jobs, const PhoneStageOptions& options);

// The cache file: "likeness-phones 2", "duration SECONDS", "phones N", then N lines
// "PHONE STRESS START END", then "words M" and M lines "START END" (version 1 files, without the
// words, still load; the phones stage realigns them). Throws likeness::Error
// "<file>:<line>: <cause>" for anything else.
void save_phone_file(const AlignedPhones& aligned, const std::filesystem::path& path);
AlignedPhones load_phone_file(const std::filesystem::path& path);
inline speech::PhoneTiming load_phone_timing(const std::filesystem::path& path) { return load_phone_file(path).timing; }

}  // namespace likeness::train
