#include "avatar/capture/dataset_tracker.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <opencv2/videoio.hpp>
#include <optional>
#include <system_error>
#include <thread>

#include "avatar/capture/track_file.h"
#include "avatar/common/error.h"

namespace likeness::capture {
namespace {

namespace fs = std::filesystem;

// The frame count the container reports, or -1 when it cannot tell.
int container_frame_count(const fs::path& video) {
  cv::VideoCapture capture(video.string(), cv::CAP_FFMPEG);
  if (!capture.isOpened()) return -1;
  const double frames = capture.get(cv::CAP_PROP_FRAME_COUNT);
  return frames > 0.0 ? static_cast<int>(std::lround(frames)) : -1;
}

// The cached result of a clip, or nullopt (with the reason in note when a file was there).
std::optional<ClipResult> read_cache(const ClipJob& job, const fs::path& file,
                                     double max_lost_fraction, std::string& note) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  const auto cache_time = fs::last_write_time(file, ec);
  if (ec) {
    note = "cache file '" + file.string() + "' unreadable (" + ec.message() + "); re-tracked";
    return std::nullopt;
  }
  const auto video_time = fs::last_write_time(job.video, ec);
  if (ec || cache_time < video_time) {
    note = "cache file '" + file.string() + "' is older than its video; re-tracked";
    return std::nullopt;
  }
  ClipResult result;
  try {
    result.track = load_track(file);
  } catch (const Error& error) {
    note = std::string(error.what()) + "; re-tracked";
    return std::nullopt;
  }
  if (result.track.clip_id != job.id) {
    note = "cache file '" + file.string() + "' holds clip '" + result.track.clip_id + "'; re-tracked";
    return std::nullopt;
  }
  const int frames = container_frame_count(job.video);
  if (frames > 0 && frames != result.track.frame_count()) {
    note = "cache file '" + file.string() + "' has " + std::to_string(result.track.frame_count()) +
           " frames, the video " + std::to_string(frames) + "; re-tracked";
    return std::nullopt;
  }
  result.clip_id = job.id;
  result.from_cache = true;
  classify(result, max_lost_fraction);
  return result;
}

ClipResult process(const ClipJob& job, FaceTracker& tracker, const DatasetOptions& options) {
  std::error_code ec;
  const bool use_cache = !options.cache_dir.empty() && fs::is_regular_file(job.video, ec);
  std::string note;
  if (use_cache) {
    std::optional<ClipResult> cached = read_cache(job, cache_path(options.cache_dir, job.id),
                                                  options.tracker.max_lost_fraction, note);
    if (cached) return std::move(*cached);
  }
  ClipResult result = tracker.track_video(job.video, job.id);
  result.note = note;
  if (use_cache && result.outcome != ClipOutcome::kFailed) {
    try {
      save_track(result.track, cache_path(options.cache_dir, job.id));
    } catch (const Error& error) {
      result.note += (result.note.empty() ? "" : "; ") + std::string("cache not written: ") +
                     error.what();
    }
  }
  return result;
}

ClipResult process_guarded(const ClipJob& job, FaceTracker& tracker, const DatasetOptions& options) {
  ClipResult result;
  try {
    result = process(job, tracker, options);
  } catch (const std::exception& e) {
    result = ClipResult{};
    result.clip_id = job.id;
    result.reason = "tracking '" + job.video.string() + "' failed: " + e.what();
  }
  if (!options.keep_tracks) result.track = ClipTrack{result.track.clip_id, result.track.fps, {}, {}};
  return result;
}

}  // namespace

fs::path cache_path(const fs::path& cache_dir, const std::string& id) {
  return cache_dir / (id + ".track");
}

DatasetResult track_clips(const std::vector<ClipJob>& jobs, const DatasetOptions& options) {
  DatasetResult out;
  const size_t total = jobs.size();
  out.clips.resize(total);
  if (options.progress) options.progress(0, total);
  if (total == 0) return out;

  const std::shared_ptr<const ShapeModel> model =
      options.model ? options.model : ShapeModel::load(options.model_path);
  unsigned threads = options.threads != 0 ? options.threads : std::thread::hardware_concurrency();
  threads = static_cast<unsigned>(std::clamp<size_t>(threads, 1, total));
  std::vector<FaceTracker> trackers;
  for (unsigned t = 0; t < threads; ++t) trackers.emplace_back(model, options.tracker);

  std::atomic<size_t> next{0};
  std::mutex mutex;
  std::condition_variable finished_one;
  size_t done = 0;
  {
    std::vector<std::jthread> workers;
    for (unsigned t = 0; t < threads; ++t) {
      workers.emplace_back([&, t] {
        for (size_t i = next++; i < total; i = next++) {
          out.clips[i] = process_guarded(jobs[i], trackers[t], options);
          {
            const std::lock_guard lock(mutex);
            ++done;
          }
          finished_one.notify_one();
        }
      });
    }
    std::unique_lock lock(mutex);
    size_t reported = 0;
    while (reported < total) {
      finished_one.wait(lock, [&] { return done > reported; });
      reported = done;
      if (options.progress) {
        lock.unlock();
        options.progress(reported, total);
        lock.lock();
      }
    }
  }  // the jthreads join here

  DatasetSummary& s = out.summary;
  s.clips = total;
  for (const ClipResult& clip : out.clips) {
    if (clip.from_cache) ++s.from_cache;
    switch (clip.outcome) {
      case ClipOutcome::kTracked: ++s.tracked; break;
      case ClipOutcome::kDropped:
        ++s.dropped;
        s.dropped_clips.push_back({clip.clip_id, clip.reason});
        break;
      case ClipOutcome::kFailed:
        ++s.failed;
        s.failed_clips.push_back({clip.clip_id, clip.reason});
        break;
    }
    if (clip.outcome != ClipOutcome::kFailed) {
      s.frames_interpolated += size_t(clip.frames_interpolated);
      s.frames_lost += size_t(clip.frames_lost);
    }
  }
  return out;
}

std::string format_summary(const DatasetSummary& s) {
  std::string text = std::to_string(s.clips) + " clips: " + std::to_string(s.tracked) +
                     " tracked (" + std::to_string(s.from_cache) + " of all from the cache), " +
                     std::to_string(s.dropped) + " dropped, " + std::to_string(s.failed) +
                     " failed; " + std::to_string(s.frames_interpolated) +
                     " frames interpolated, " + std::to_string(s.frames_lost) + " lost\n";
  for (const ClipProblem& p : s.dropped_clips) text += "  dropped " + p.id + ": " + p.reason + "\n";
  for (const ClipProblem& p : s.failed_clips) text += "  failed " + p.id + ": " + p.reason + "\n";
  return text;
}

}  // namespace likeness::capture
