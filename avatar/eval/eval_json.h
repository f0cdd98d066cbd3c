#pragma once
// The evaluation's JSON file (nlohmann::json), the contract the project is measured by:
//
//   {
//     "format": "likeness-eval 1",
//     "data": DIR, "model": MODELDIR, "timing": "aligner" | "recognised" | "corpus", "methods": [...],
//     "threads": T, "created": "YYYY-MM-DDTHH:MM:SSZ",
//     "summary": {
//       "<method>": { "mouth_rmse_iod", "aperture_r", "bilabial_closure", "aperture_lag_ms",
//                     "clips_with_r", "bilabial_segments" },           one per method
//       "align_word_median_ms", "align_word_p90_ms", "word_boundaries",
//       "word_error_rate", "recognised_clips", "recognition_failures"   timing "recognised" only
//                                        (words heard, no transcript; a failed clip's words all count)
//       "speech_rtf", "text_rtf",        seconds of audio per second of computation (> 1: faster
//                                        than real time)
//       "speech_audio_seconds", "speech_seconds", "text_audio_seconds", "text_seconds",
//       "clips", "skipped"               counts
//     },
//     "clips": [ { "id", "transcript", "frames", "synth_frames", "rest_frame", "phones",
//                  "bilabial_segments", "word_boundary_errors_ms": [...],
//                  "audio_seconds", "speech_seconds", "text_audio_seconds", "text_seconds",
//                  "methods": { "<method>": { "mouth_rmse_iod", "aperture_r",
//                               "aperture_lag_ms", "bilabial_segments", "bilabial_closed",
//                               "frames_compared" } },
//                  "notes": [...],
//                  "recognised", "word_errors", "reference_words" } ],   timing "recognised" only
//     "skipped": [ { "id", "reason" } ]
//   }
//
// A measure that is undefined (r of a static face, a lag without correlation, no segments, no
// word times) is null, never a made-up number.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "avatar/eval/eval_run.h"

namespace likeness::eval {

nlohmann::json report_json(const EvalReport& report, const EvalOptions& options);

// Written to a temporary beside the file and renamed: a failed run leaves no half file.
void save_report(const nlohmann::json& json, const std::filesystem::path& path);

}  // namespace likeness::eval
