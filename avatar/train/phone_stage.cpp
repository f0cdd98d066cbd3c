#include "avatar/train/phone_stage.h"

#include <atomic>
#include <charconv>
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
constexpr int kVersion = 1;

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

void save_phone_timing(const speech::PhoneTiming& timing, const fs::path& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    char line[160];
    out << kMagic << ' ' << kVersion << '\n';
    std::snprintf(line, sizeof line, "duration %.17g\n", timing.duration);
    out << line << "phones " << timing.phones.size() << '\n';
    for (const auto& p : timing.phones) {
      std::snprintf(line, sizeof line, "%s %d %.17g %.17g\n", p.phone.c_str(), p.stress, p.start, p.end);
      out << line;
    }
  });
}

speech::PhoneTiming load_phone_timing(const fs::path& path) {
  WordLineReader r(read_file(path), path.string());
  const auto& head = r.line("");
  if (head[0] != kMagic) r.fail("not a likeness phone file (bad magic '" + head[0] + "')");
  if (head.size() != 2 || head[1] != std::to_string(kVersion)) r.fail("unsupported phone file version");
  speech::PhoneTiming timing;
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
  if (!r.at_end()) r.fail("unexpected content after the last phone");
  return timing;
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
          result.timings[i] = load_phone_timing(cache);
          ++from_cache;
        } catch (const Error&) {
          // A damaged cache file is realigned below.
        }
      }
      if (!result.timings[i]) {
        try {
          const audio::Audio audio = audio::load_audio(job.media, 16000);
          speech::SpeechAlignment a = aligner.align(audio, job.transcript);
          if (!cache.empty()) save_phone_timing(a.timing, cache);
          result.timings[i] = std::move(a.timing);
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
