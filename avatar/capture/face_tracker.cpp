#include "avatar/capture/face_tracker.h"

#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv/cv_image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <system_error>

#include "avatar/capture/lost_rule.h"
#include "avatar/capture/shape_model_impl.h"

namespace likeness::capture {

const char* to_string(ClipOutcome outcome) {
  switch (outcome) {
    case ClipOutcome::kTracked: return "tracked";
    case ClipOutcome::kDropped: return "dropped";
    case ClipOutcome::kFailed: return "failed";
  }
  return "unknown";
}

void classify(ClipResult& result, double max_lost_fraction) {
  result.frames_interpolated = result.track.count(FrameStatus::kInterpolated);
  result.frames_lost = result.track.count(FrameStatus::kLost);
  result.reason.clear();
  const std::optional<std::string> why = drop_reason(result.track, max_lost_fraction);
  if (!why) {
    result.outcome = ClipOutcome::kTracked;
  } else if (result.frames_lost == result.track.frame_count()) {
    result.outcome = ClipOutcome::kFailed;  // no face at all: there is no track to keep
    result.reason = *why;
    result.track = ClipTrack{result.track.clip_id, result.track.fps, {}, {}};
  } else {
    result.outcome = ClipOutcome::kDropped;
    result.reason = *why;
  }
}

namespace {

using detail::Box;
using Shape = std::array<float, 2 * kPointCount>;

dlib::rectangle to_rectangle(const Box& b) {
  return dlib::rectangle(std::lround(b.left), std::lround(b.top), std::lround(b.right),
                         std::lround(b.bottom));
}

Box to_box(const dlib::rectangle& r) {
  return {double(r.left()), double(r.top()), double(r.right()), double(r.bottom())};
}

void to_grey(const cv::Mat& frame, cv::Mat& grey) {
  if (frame.channels() == 3) {
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  } else if (frame.channels() == 4) {
    cv::cvtColor(frame, grey, cv::COLOR_BGRA2GRAY);
  } else {
    frame.copyTo(grey);
  }
}

}  // namespace

struct FaceTracker::Impl {
  std::shared_ptr<const ShapeModel> model;
  TrackerOptions options;
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
};

FaceTracker::FaceTracker(std::shared_ptr<const ShapeModel> model, TrackerOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->model = std::move(model);
  impl_->options = options;
}
FaceTracker::~FaceTracker() = default;
FaceTracker::FaceTracker(FaceTracker&&) noexcept = default;
FaceTracker& FaceTracker::operator=(FaceTracker&&) noexcept = default;

const TrackerOptions& FaceTracker::options() const { return impl_->options; }

ClipResult FaceTracker::track_video(const std::filesystem::path& video, const std::string& clip_id) {
  ClipResult result;
  result.clip_id = clip_id;
  result.track.clip_id = clip_id;
  auto fail = [&](std::string reason) {
    result.outcome = ClipOutcome::kFailed;
    result.reason = std::move(reason);
    result.track.resize(0);
    return result;
  };

  std::error_code ec;
  if (!std::filesystem::is_regular_file(video, ec))
    return fail("video '" + video.string() + "' not found");
  const TrackerOptions& opt = impl_->options;
  const ShapeModel::Impl& model = impl_->model->impl();

  try {
    cv::VideoCapture capture(video.string(), cv::CAP_FFMPEG);
    if (!capture.isOpened())
      return fail("cannot open video '" + video.string() +
                  "' (not a video, or a format the FFmpeg backend cannot read)");
    const double fps = capture.get(cv::CAP_PROP_FPS);
    result.track.fps = (std::isfinite(fps) && fps > 0.0) ? float(fps) : 25.0f;

    cv::Mat frame;
    cv::Mat grey;
    Shape previous{};            // the previous frame's landmarks, when have_previous
    bool have_previous = false;
    detail::BoxRelation relation;      // detector box vs landmark box, at the last detection
    Box reference;                     // landmark box at the last detection
    std::vector<float> reference_patch;  // face patch at the last detection
    int since_detection = 0;
    for (int f = 0; capture.read(frame) && !frame.empty(); ++f) {
      to_grey(frame, grey);
      const dlib::cv_image<unsigned char> image(grey);
      result.track.resize(f + 1);

      // Step 1: follow the previous frame's landmarks.
      Shape shape;
      bool have_shape = false;
      if (have_previous) {
        const Box last = detail::bounds(previous);
        model.predict(image, to_rectangle(relation.apply(last)), shape);
        const Box now = detail::bounds(shape);
        const float similarity = detail::patch_similarity(detail::face_patch(grey, now), reference_patch);
        have_shape = detail::check_followed_shape(now, last, reference, similarity, grey.cols,
                                                  grey.rows, opt) == detail::LostCause::kNone;
      }

      // Step 2: the detector, on the first frame, periodically, and when step 1 has no shape.
      // Its verdict is final: no face found means the frame is lost, even if step 1 had a shape.
      ++since_detection;
      if (!have_shape || since_detection >= opt.detect_every) {
        since_detection = 0;
        ++result.detector_runs;
        have_shape = false;
        const std::vector<dlib::rectangle> faces = impl_->detector(image);
        if (!faces.empty()) {
          const dlib::rectangle largest = *std::max_element(
              faces.begin(), faces.end(),
              [](const dlib::rectangle& a, const dlib::rectangle& b) { return a.area() < b.area(); });
          model.predict(image, largest, shape);
          const Box landmarks = detail::bounds(shape);
          if (detail::fraction_outside(landmarks, grey.cols, grey.rows) <= opt.max_outside) {
            relation = detail::BoxRelation::between(to_box(largest), landmarks);
            reference = landmarks;
            reference_patch = detail::face_patch(grey, landmarks);
            have_shape = true;
          }
        }
      }

      // Step 3: keep the frame's shape, or mark it lost (its points stay zero).
      if (have_shape) {
        std::copy(shape.begin(), shape.end(), result.track.frame(f).begin());
        result.track.status[size_t(f)] = FrameStatus::kTracked;
        previous = shape;
      }
      have_previous = have_shape;
    }
  } catch (const std::exception& e) {
    return fail("reading video '" + video.string() + "' failed: " + e.what());
  }

  if (result.track.frame_count() == 0)
    return fail("video '" + video.string() + "' has no frames that could be decoded");
  interpolate_short_gaps(result.track, opt.max_gap);
  classify(result, opt.max_lost_fraction);
  if (result.outcome == ClipOutcome::kFailed)
    result.reason = "video '" + video.string() + "': " + result.reason;
  return result;
}

}  // namespace likeness::capture
