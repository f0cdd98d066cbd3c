#include "avatar/train/phone_stage.h"

#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>

#include "avatar/audio/audio_file.h"
#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/common/word_line_reader.h"
#include "avatar/speech/phone_set.h"
#include "avatar/speech/speech_aligner.h"

namespace likeness::train {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMagic = "likeness-phones";
constexpr int kVersion = 2;

fs::path cache_file(const fs::path& dir, const std::string& id) { return dir / (id + ".phones"); }

// A cache file is used when it is newer than the clip's media (a re-recorded clip is realigned).
bool cache_fresh(const fs::path& cache, const fs::path& media) {
  std::error_code ec;
  if (!fs::exists(cache, ec)) return false;
  const auto media_time = fs::last_write_time(media, ec);
  if (ec) return false;
  return fs::last_write_time(cache, ec) >= media_time && !ec;
}

}  // namespace

void save_phone_file(const AlignedPhones& aligned, const fs::path& path) {
  const speech::PhoneTiming& timing = aligned.timing;
  write_file_atomically(path, [&](std::ostream& out) {
    char line[160];
    out << kMagic << ' ' << kVersion << '\n';
    std::snprintf(line, sizeof line, "duration %.17g\n", timing.duration);
    out << line << "phones " << timing.phones.size() << '\n';
    for (const auto& p : timing.phones) {
      std::snprintf(line, sizeof line, "%s %d %.17g %.17g\n", p.phone.c_str(), p.stress, p.start, p.end);
      out << line;
    }
    out << "words " << aligned.words.size() << '\n';
    for (const auto& w : aligned.words) {
      std::snprintf(line, sizeof line, "%.17g %.17g\n", w.start, w.end);
      out << line;
    }
  });
}

AlignedPhones load_phone_file(const fs::path& path) {
  WordLineReader r(read_file(path), path.string());
  const auto& head = r.line("");
  if (head[0] != kMagic) r.fail("not a likeness phone file (bad magic '" + head[0] + "')");
  if (head.size() != 2 || (head[1] != "1" && head[1] != std::to_string(kVersion))) r.fail("unsupported phone file version");
  const bool has_words = head[1] != "1";
  AlignedPhones aligned;
  speech::PhoneTiming& timing = aligned.timing;
  r.line("duration");
  r.expect_words(2, "'duration <seconds>'");
  timing.duration = r.real(1, "duration");
  if (timing.duration < 0.0) r.fail("duration is negative");
  r.line("phones");
  r.expect_words(2, "'phones <count>'");
  const long long count = r.integer(1, 1, 100000, "phone count");
  for (long long i = 0; i < count; ++i) {
    r.line("");
    r.expect_words(4, "'PHONE STRESS START END'");
    speech::TimedPhone p;
    p.phone = r.words()[0];
    if (p.phone != speech::kSilence && !speech::is_cmu_phone(p.phone)) r.fail("'" + p.phone + "' is not a CMU phone or SIL");
    p.stress = static_cast<int>(r.integer(1, 0, 2, "stress"));
    p.start = r.real(2, "start");
    p.end = r.real(3, "end");
    if (!(p.end > p.start) || p.start < 0.0) r.fail("phone times out of order");
    if (!timing.phones.empty() && p.start < timing.phones.back().end - 1e-6) r.fail("phones overlap");
    timing.phones.push_back(std::move(p));
  }
  if (has_words) {
    r.line("words");
    r.expect_words(2, "'words <count>'");
    const long long words = r.integer(1, 0, count, "word count");
    for (long long i = 0; i < words; ++i) {
      r.line("");
      r.expect_words(2, "'START END'");
      const speech::TimeSpan w{r.real(0, "start"), r.real(1, "end")};
      if (!(w.end > w.start) || w.start < 0.0) r.fail("word times out of order");
      if (!aligned.words.empty() && w.start < aligned.words.back().end - 1e-6) r.fail("words overlap");
      // The aligner's words start and end on phone boundaries (the boundary corrections rely on it).
      const auto on_boundary = [&](double t, bool may_be_last_end) {
        for (const auto& p : timing.phones)
          if (std::abs(p.start - t) < 1e-6) return true;
        return may_be_last_end && std::abs(timing.phones.back().end - t) < 1e-6;
      };
      if (!on_boundary(w.start, false) || !on_boundary(w.end, true)) r.fail("a word edge is not a phone boundary");
      aligned.words.push_back(w);
    }
  }
  if (!r.at_end()) r.fail(has_words ? "unexpected content after the last word" : "unexpected content after the last phone");
  return aligned;
}

PhoneStageResult align_phones(const std::vector<PhoneJob>& jobs, const PhoneStageOptions& options) {
  PhoneStageResult result;
  result.timings.resize(jobs.size());
  if (!options.cache_dir.empty()) fs::create_directories(options.cache_dir);
  const unsigned threads = std::max(1u, std::min<unsigned>(options.threads, unsigned(jobs.size())));
  // One aligner per thread (a PocketSphinx decoder is one search state); made up front so that a
  // missing acoustic model stops the stage before any work, with the aligner's own message.
  std::vector<std::unique_ptr<speech::SpeechAligner>> aligners;
  for (unsigned t = 0; t < threads; ++t) aligners.push_back(std::make_unique<speech::SpeechAligner>());

  std::atomic<size_t> next{0}, done{0}, from_cache{0}, failed{0};
  std::mutex log_mutex;
  const auto worker = [&](speech::SpeechAligner& aligner) {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      const PhoneJob& job = jobs[i];
      const fs::path cache = options.cache_dir.empty() ? fs::path() : cache_file(options.cache_dir, job.id);
      std::string problem;
      if (!cache.empty() && cache_fresh(cache, job.media)) {
        try {
          AlignedPhones cached = load_phone_file(cache);
          if (!cached.words.empty()) {  // a version-1 file has no words: realigned below
            result.timings[i] = std::move(cached);
            ++from_cache;
          }
        } catch (const Error&) {
          // A damaged cache file is realigned below.
        }
      }
      if (!result.timings[i]) {
        try {
          const audio::Audio audio = audio::load_audio(job.media, 16000);
          speech::SpeechAlignment a = aligner.align(audio, job.transcript);
          AlignedPhones aligned{std::move(a.timing), {}};
          for (const auto& w : a.words) aligned.words.push_back({w.start, w.end});
          if (!cache.empty()) save_phone_file(aligned, cache);
          result.timings[i] = std::move(aligned);
        } catch (const Error& e) {
          problem = e.what();
          ++failed;
        }
      }
      const size_t finished = ++done;
      std::lock_guard lock(log_mutex);
      if (!problem.empty()) options.log("warning: " + job.id + ": phone alignment failed, clip left out of HMM training: " + problem);
      if (options.progress) options.progress(finished, jobs.size());
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker, std::ref(*aligners[t]));
  worker(*aligners[0]);
  for (auto& t : pool) t.join();
  result.from_cache = from_cache;
  result.failed = failed;
  result.aligned = jobs.size() - result.failed;
  return result;
}

}  // namespace likeness::train
