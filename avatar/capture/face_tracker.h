#pragma once
// Tracks the 68 iBUG landmarks through one video: OpenCV VideoCapture (FFmpeg backend) decodes,
// dlib's HOG frontal face detector finds the face, dlib's shape predictor places the points.
//
// Per frame:
//   1. With a previous frame's shape, the shape predictor runs in a box derived from those
//      landmarks: the landmarks' bounding box, offset and scaled the way the last detector box
//      related to the landmarks predicted in it (so the predictor sees the box it was trained on).
//   2. The detector runs on the first frame, then whenever detect_every frames have passed since
//      its last run, and whenever step 1 has no shape or its shape looks lost (the rule below).
//      It runs on the whole grey frame; of several faces the largest box wins, and the shape
//      predicted in its box replaces step 1's. Its verdict is final: when it finds no face the
//      frame is lost even if step 1 had a shape (the face may have gone while the box stayed).
//   3. A lost frame has zero points; the next frame starts again from the detector (step 2).
//
// The tracking-lost rule: a step-1 shape looks lost when its landmarks' bounding box
//   - jumps: its centre moves more than max_jump x the reference width since the previous frame,
//   - collapses or explodes: its width or height is outside [min_size_ratio, max_size_ratio] x
//     the reference box's (the landmarks' box at the last successful detection),
//   - leaves the image: more than max_outside of its area lies outside the frame, or
//   - stops looking like the face: the normalised cross-correlation of the grey image inside
//     it (resampled to 24 x 24) with the same patch at the last detection is below
//     min_similarity. This catches what geometry cannot: the predictor keeps a plausible shape in
//     place on a black, blank or cut frame.
// Afterwards lost runs of at most max_gap frames between good frames are filled linearly, and a
// clip whose tracker misses (lost + filled) exceed max_lost_fraction of its frames is dropped.
//
// Bad input (a missing or unreadable video, no frames, no face at all) is a per-clip outcome in
// the ClipResult, never an exception.
//
// Threads: one ShapeModel (99.7 MB, about a second to load) may be shared by any number of
// FaceTrackers on any threads (dlib documents shape_predictor as usable from several threads at
// once); a FaceTracker holds its own detector, which is not, so use one FaceTracker per thread.
#include <filesystem>
#include <memory>
#include <string>

#include "avatar/capture/clip_track.h"
#include "avatar/capture/shape_model.h"

namespace likeness::capture {

struct TrackerOptions {
  int detect_every = 10;             // frames between detector runs while tracking holds
  int max_gap = 3;                   // longest lost run filled by interpolation, frames
  double max_lost_fraction = 0.10;   // drop the clip when more of its frames are tracker misses
  double max_jump = 0.25;            // lost rule: centre move per frame, x reference width
  double min_size_ratio = 0.7;       // lost rule: box width/height vs the reference box
  double max_size_ratio = 1.4;
  double max_outside = 0.2;          // lost rule: fraction of the box outside the image
  float min_similarity = 0.6f;       // lost rule: face patch correlation with the last detection
                                     // (GRID s1 frames: 0.87 or more)
};

enum class ClipOutcome {
  kTracked,  // usable track
  kDropped,  // tracked, but too many frames lost (reason says how many)
  kFailed,   // no track: missing or unreadable video, no frames, no face (reason says which)
};

const char* to_string(ClipOutcome outcome);

struct ClipResult {
  std::string clip_id;
  ClipOutcome outcome = ClipOutcome::kFailed;
  std::string reason;         // why dropped or failed; empty when tracked
  std::string note;           // remarks that change no outcome (a cache file rewritten, ...)
  bool from_cache = false;
  ClipTrack track;            // no frames when failed
  int frames_interpolated = 0;
  int frames_lost = 0;        // still lost after gap filling
  int detector_runs = 0;      // 0 for a track read from a cache
};

// Sets outcome, reason and the frame counts of a result from its (gap-filled) track.
void classify(ClipResult& result, double max_lost_fraction);

class FaceTracker {
 public:
  explicit FaceTracker(std::shared_ptr<const ShapeModel> model, TrackerOptions options = {});
  ~FaceTracker();
  FaceTracker(FaceTracker&&) noexcept;
  FaceTracker& operator=(FaceTracker&&) noexcept;

  // Never throws for bad input: the result says what went wrong.
  ClipResult track_video(const std::filesystem::path& video, const std::string& clip_id);

  const TrackerOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace likeness::capture
