// Dataset runs: the per-clip cache (reused, and recomputed when corrupt, stale or inconsistent),
// bad inputs that fail one clip and not the run, the progress callback, and the shared corpus.
#include <filesystem>
#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "avatar/capture/dataset_tracker.h"
#include "avatar/capture/grid_corpus.h"
#include "avatar/capture/track_file.h"
#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "grid_data.h"

namespace likeness::capture {
namespace {

namespace fs = std::filesystem;
using test::fresh_output_dir;
using test::grid_job;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "text: " << (haystack)

class Dataset : public test::GridDataTest {};

ClipResult run_one(const ClipJob& job, const fs::path& cache) {
  static const std::shared_ptr<const ShapeModel> model = ShapeModel::load();
  DatasetOptions options;
  options.model = model;
  options.cache_dir = cache;
  options.threads = 1;
  DatasetResult result = track_clips({job}, options);
  EXPECT_EQ(result.clips.size(), 1u);
  return std::move(result.clips.at(0));
}

TEST_F(Dataset, SecondRunReadsTheCacheAndBadCachesAreRecomputed) {
  const fs::path cache = fresh_output_dir("cache");
  const ClipJob job = grid_job("bbaf2n");
  const fs::path file = cache_path(cache, "bbaf2n");
  EXPECT_EQ(file, cache / "bbaf2n.track");

  const ClipResult first = run_one(job, cache);
  ASSERT_EQ(first.outcome, ClipOutcome::kTracked) << first.reason;
  EXPECT_FALSE(first.from_cache);
  EXPECT_GT(first.detector_runs, 0);
  ASSERT_TRUE(fs::exists(file));
  const ClipTrack saved = load_track(file);
  EXPECT_EQ(saved.points_xy, first.track.points_xy);

  const ClipResult second = run_one(job, cache);
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(second.outcome, ClipOutcome::kTracked);
  EXPECT_EQ(second.detector_runs, 0);
  EXPECT_EQ(second.track.points_xy, first.track.points_xy);
  EXPECT_EQ(second.track.status, first.track.status);
  EXPECT_TRUE(second.note.empty()) << second.note;

  const std::string good = read_file(file);
  auto corrupt_and_rerun = [&](const std::string& bytes, const std::string& expected_note) {
    SCOPED_TRACE(expected_note);
    write_file_atomically(file, [&](std::ostream& out) { out << bytes; });
    const ClipResult again = run_one(job, cache);
    EXPECT_FALSE(again.from_cache);
    EXPECT_EQ(again.outcome, ClipOutcome::kTracked);
    EXPECT_CONTAINS(again.note, expected_note);
    EXPECT_EQ(again.track.points_xy, first.track.points_xy) << "tracking is deterministic";
    EXPECT_EQ(read_file(file), good) << "the cache file is rewritten";
  };
  corrupt_and_rerun(good.substr(0, good.size() / 2), "truncated");
  std::string bad = good;
  bad[14] = 9;  // version 9
  corrupt_and_rerun(bad, "version 9 is not supported");
  bad = good;
  bad[0] = 'X';
  corrupt_and_rerun(bad, "not a track file");

  ClipTrack short_track = first.track;
  short_track.resize(74);
  corrupt_and_rerun(format_track(short_track), "has 74 frames, the video 75");
  ClipTrack other = first.track;
  other.clip_id = "bbaf3s";
  corrupt_and_rerun(format_track(other), "holds clip 'bbaf3s'");

  // Older than its video: re-tracked even though the file itself is fine.
  fs::last_write_time(file, fs::last_write_time(job.video) - std::chrono::hours(24));
  const ClipResult stale = run_one(job, cache);
  EXPECT_FALSE(stale.from_cache);
  EXPECT_CONTAINS(stale.note, "older than its video");
  EXPECT_TRUE(run_one(job, cache).from_cache) << "and the rewritten file is reused";
}

TEST_F(Dataset, BadInputsFailTheirClipAndTheRunGoesOn) {
  const fs::path dir = fresh_output_dir("bad_input");
  const fs::path not_video = dir / "notes.mp4";
  write_file_atomically(not_video, [](std::ostream& out) { out << "not a video, just text\n"; });
  const fs::path missing = dir / "missing.mp4";
  const std::vector<ClipJob> jobs = {{"notes", not_video}, {"missing", missing}, grid_job("bbaf2n")};

  DatasetOptions options;
  options.cache_dir = dir / "cache";
  options.threads = 2;
  std::vector<std::pair<size_t, size_t>> progress;
  options.progress = [&](size_t done, size_t total) { progress.emplace_back(done, total); };
  const DatasetResult result = track_clips(jobs, options);

  ASSERT_EQ(result.clips.size(), 3u);
  EXPECT_EQ(result.clips[0].outcome, ClipOutcome::kFailed);
  EXPECT_CONTAINS(result.clips[0].reason, "cannot open video '" + not_video.string() + "'");
  EXPECT_EQ(result.clips[1].outcome, ClipOutcome::kFailed);
  EXPECT_CONTAINS(result.clips[1].reason, "video '" + missing.string() + "' not found");
  EXPECT_EQ(result.clips[2].outcome, ClipOutcome::kTracked) << result.clips[2].reason;

  const DatasetSummary& s = result.summary;
  EXPECT_EQ(s.clips, 3u);
  EXPECT_EQ(s.tracked, 1u);
  EXPECT_EQ(s.failed, 2u);
  EXPECT_EQ(s.dropped, 0u);
  ASSERT_EQ(s.failed_clips.size(), 2u);
  EXPECT_EQ(s.failed_clips[0].id, "notes");
  const std::string text = format_summary(s);
  EXPECT_CONTAINS(text, "3 clips: 1 tracked");
  EXPECT_CONTAINS(text, "2 failed");
  EXPECT_CONTAINS(text, "failed missing: video '" + missing.string() + "' not found");
  EXPECT_FALSE(fs::exists(cache_path(options.cache_dir, "notes"))) << "failures are not cached";
  EXPECT_TRUE(fs::exists(cache_path(options.cache_dir, "bbaf2n")));

  ASSERT_GE(progress.size(), 2u);
  EXPECT_EQ(progress.front(), std::make_pair(size_t(0), size_t(3)));
  EXPECT_EQ(progress.back(), std::make_pair(size_t(3), size_t(3)));
  for (size_t i = 1; i < progress.size(); ++i) EXPECT_GT(progress[i].first, progress[i - 1].first);
}

TEST_F(Dataset, AMissingShapeModelStopsTheRunBeforeAnyClip) {
  DatasetOptions options;
  options.model_path = fresh_output_dir("no_model") / "none.dat";
  EXPECT_THROW(track_clips({grid_job("bbaf2n")}, options), Error);
  EXPECT_NO_THROW(track_clips({}, options)) << "nothing to do needs no model";
}

TEST_F(Dataset, TheSharedCorpusReadsCleanly) {
  const Corpus corpus = read_corpus(test::grid_dir());
  EXPECT_EQ(corpus.clips.size(), 900u);
  for (const CorpusFileError& e : corpus.errors) ADD_FAILURE() << e.path << ": " << e.reason;
  ASSERT_FALSE(corpus.clips.empty());
  EXPECT_EQ(corpus.clips.front().id, "bbaf2n");
  EXPECT_EQ(spoken_words(corpus.clips.front().words), decode_sentence("bbaf2n"));
}

}  // namespace
}  // namespace likeness::capture
