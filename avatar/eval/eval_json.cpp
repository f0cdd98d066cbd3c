#include "avatar/eval/eval_json.h"

#include <cmath>
#include <ctime>

#include "avatar/common/atomic_file.h"

namespace likeness::eval {
namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json number(const std::optional<double>& v) { return v ? number(*v) : json(nullptr); }

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

}  // namespace

json report_json(const EvalReport& report, const EvalOptions& options) {
  json out;
  out["format"] = "likeness-eval 1";
  out["data"] = options.data_dir.string();
  out["model"] = options.model_dir.string();
  out["timing"] = report.timing_name;
  if (!options.acoustic_adaptation.empty()) out["acoustic_adaptation"] = options.acoustic_adaptation.string();
  if (!options.acoustic_model.empty()) out["acoustic_model"] = options.acoustic_model.string();
  out["boundary_corrections"] = options.boundary_corrections.empty() ? json(nullptr) : json(options.boundary_corrections.string());
  out["methods"] = report.methods;
  out["rest"] = report.rest;
  out["threads"] = report.threads;
  out["created"] = utc_now();

  const EvalSummary& s = report.summary;
  json summary = json::object();
  for (const auto& [name, m] : s.methods)
    summary[name] = {{"mouth_rmse_iod", number(m.mouth_rmse_iod)},
                     {"aperture_r", number(m.aperture_r)},
                     {"bilabial_closure", number(m.bilabial_closure)},
                     {"aperture_lag_ms", number(m.aperture_lag_ms)},
                     {"clips_with_r", m.clips_with_r},
                     {"bilabial_segments", m.bilabial_segments}};
  summary["align_word_median_ms"] = number(s.align_word_median_ms);
  summary["align_word_p90_ms"] = number(s.align_word_p90_ms);
  summary["word_boundaries"] = s.word_boundaries;
  if (report.timing_name == "recognised") {
    summary["word_error_rate"] = number(s.word_error_rate);
    summary["recognised_clips"] = s.recognised_clips;
    summary["recognition_failures"] = s.recognition_failures;
  }
  summary["speech_rtf"] = number(s.speech_rtf);
  summary["speech_wall_rtf"] = number(s.speech_wall_rtf);
  summary["text_rtf"] = number(s.text_rtf);
  summary["text_motion_rtf"] = number(s.text_motion_rtf);
  summary["speech_audio_seconds"] = s.speech_audio_seconds;
  summary["speech_seconds"] = s.speech_seconds;
  summary["speech_cpu_seconds"] = s.speech_cpu_seconds;
  summary["text_audio_seconds"] = s.text_audio_seconds;
  summary["text_seconds"] = s.text_seconds;
  summary["text_motion_cpu_seconds"] = s.text_motion_cpu_seconds;
  summary["clips"] = report.clips.size();
  summary["skipped"] = report.skipped.size();
  summary["tracks_from_cache"] = report.tracked_from_cache;
  out["summary"] = summary;

  json clips = json::array();
  for (const ClipEval& c : report.clips) {
    json methods = json::object();
    for (const auto& [name, m] : c.methods)
      methods[name] = {{"mouth_rmse_iod", number(m.mouth_rmse_iod)},
                       {"aperture_r", number(m.aperture_r)},
                       {"aperture_lag_ms", number(m.lag_ms)},
                       {"bilabial_segments", m.bilabial_segments},
                       {"bilabial_closed", m.bilabial_closed},
                       {"frames_compared", m.frames_compared}};
    clips.push_back({{"id", c.id},
                     {"transcript", c.transcript},
                     {"frames", c.frames},
                     {"synth_frames", c.synth_frames},
                     {"rest_frame", c.rest_frame},
                     {"rest_neutralised", c.rest_neutralised},
                     {"phones", c.phones},
                     {"bilabial_segments", c.bilabial_segments},
                     {"word_boundary_errors_ms", c.word_boundary_errors_ms},
                     {"audio_seconds", c.audio_seconds},
                     {"speech_seconds", c.speech_seconds},
                     {"speech_cpu_seconds", c.speech_cpu_seconds},
                     {"text_audio_seconds", c.text_audio_seconds},
                     {"text_seconds", c.text_seconds},
                     {"text_motion_cpu_seconds", c.text_motion_cpu_seconds},
                     {"methods", methods},
                     {"notes", c.notes}});
    if (c.recognised) {
      clips.back()["recognised"] = *c.recognised;
      clips.back()["word_errors"] = c.word_errors;
      clips.back()["reference_words"] = c.reference_words;
    }
    if (options.series) {
      // Per-frame series for plots and diagnosis (lost frames null).
      json series = json::object();
      json real = json::array();
      for (double v : c.real_aperture) real.push_back(number(v));
      series["real"] = real;
      for (const auto& [name, m] : c.methods) {
        json a = json::array();
        for (double v : m.aperture) a.push_back(number(v));
        series[name] = a;
      }
      json phones = json::array();
      for (const auto& p : c.timing.phones) phones.push_back({p.phone, p.stress, p.start, p.end});
      clips.back()["aperture_series"] = series;
      json alpha_series = json::object();
      for (const auto& [name, a] : c.alphas) {
        json rows = json::array();
        for (Eigen::Index f = 0; f < a.rows(); ++f) {
          json row = json::array();
          for (Eigen::Index k = 0; k < a.cols(); ++k) row.push_back(number(a(f, k)));
          rows.push_back(row);
        }
        alpha_series[name] = rows;
      }
      clips.back()["alpha_series"] = alpha_series;
      clips.back()["phone_timing"] = phones;
    }
  }
  out["clips"] = clips;
  json skipped = json::array();
  for (const auto& s2 : report.skipped) skipped.push_back({{"id", s2.id}, {"reason", s2.reason}});
  out["skipped"] = skipped;
  return out;
}

void save_report(const json& json_report, const std::filesystem::path& path) {
  // Replace invalid UTF-8 (a file name, an aligner warning) instead of throwing half-way.
  const std::string text = json_report.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace likeness::eval
