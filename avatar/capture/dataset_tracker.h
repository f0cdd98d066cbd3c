#pragma once
// Tracks many clips on several threads, with a per-clip cache of track files.
//
// Workers (std::thread, one FaceTracker each, one ShapeModel shared) take the next clip from a
// shared index. With a cache folder, clip <id> is cached as <cache_dir>/<id>.track (track_file.h),
// written atomically. A cache file is reused when it is at least as new as its video and it
// loads cleanly with the clip's id, 68 points and the video's frame count (as the container
// reports it); otherwise the clip is tracked again and the file rewritten (the result's note says
// why). Tracked and dropped clips are cached (the drop decision is re-made from the cached
// statuses, so changing max_lost_fraction needs no re-tracking); failed clips are not. The cache
// does not record the tracker options: after changing detect_every, max_gap or the lost rule,
// empty the cache folder.
//
// Nothing about one clip stops the run: each clip's problem is in its ClipResult. Only a shape
// model that cannot be loaded throws (likeness::Error) before any clip is touched; the model is
// loaded once per run (about a second) unless the caller passes one in.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "avatar/capture/face_tracker.h"

namespace likeness::capture {

struct ClipJob {
  std::string id;
  std::filesystem::path video;
};

struct DatasetOptions {
  std::filesystem::path cache_dir;  // empty: no cache
  unsigned threads = 0;             // 0: std::thread::hardware_concurrency()
  std::filesystem::path model_path = kDefaultShapeModelPath;
  std::shared_ptr<const ShapeModel> model;  // if set, used instead of loading model_path
  TrackerOptions tracker;
  bool keep_tracks = true;          // false: results carry no points (read the cache instead)
  // Called on the calling thread, once with (0, total) and then after each finished clip, so the
  // caller can draw a progress bar without locking.
  std::function<void(size_t done, size_t total)> progress;
};

struct ClipProblem {
  std::string id;
  std::string reason;
};

struct DatasetSummary {
  size_t clips = 0;
  size_t tracked = 0;     // usable tracks, fresh or from the cache
  size_t from_cache = 0;  // of all outcomes, read from the cache
  size_t dropped = 0;
  size_t failed = 0;
  size_t frames_interpolated = 0;  // over tracked and dropped clips
  size_t frames_lost = 0;          // still lost after gap filling, tracked and dropped clips
  std::vector<ClipProblem> dropped_clips;
  std::vector<ClipProblem> failed_clips;
};

struct DatasetResult {
  std::vector<ClipResult> clips;  // in the order of the jobs
  DatasetSummary summary;
};

DatasetResult track_clips(const std::vector<ClipJob>& jobs, const DatasetOptions& options);

// The cache file of a clip.
std::filesystem::path cache_path(const std::filesystem::path& cache_dir, const std::string& id);

// A few lines for a log: the counts, then one line per dropped or failed clip.
std::string format_summary(const DatasetSummary& summary);

}  // namespace likeness::capture
