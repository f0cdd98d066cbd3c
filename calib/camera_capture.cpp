#include "calib/camera_capture.h"

#include <cstdio>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"

namespace likeness::calib {
namespace {

bool is_index(const std::string& s) {
  return !s.empty() && s.size() < 4 && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

CameraCapture::CameraCapture(const CameraSettings& settings) : settings_(settings) {
  bool opened = false;
  try {
    opened = is_index(settings.device) ? camera_.open(std::stoi(settings.device), cv::CAP_ANY)
                                       : camera_.open(settings.device, cv::CAP_ANY);
  } catch (const cv::Exception&) {
    opened = false;
  }
  if (!opened || !camera_.isOpened())
    throw Error("no camera at '" + settings.device +
                "': nothing opened it (is a camera attached and free? on Linux see /dev/video*); "
                "use the manual path (likeness calib manual) without a camera");
  // Lock every automatic setting. V4L2 takes 1 for manual exposure (0.25 on some backends).
  camera_.set(cv::CAP_PROP_AUTO_EXPOSURE, 1);
  camera_.set(cv::CAP_PROP_EXPOSURE, settings.exposure);
  camera_.set(cv::CAP_PROP_GAIN, settings.gain);
  camera_.set(cv::CAP_PROP_AUTO_WB, 0);
  camera_.set(cv::CAP_PROP_AUTOFOCUS, 0);
  camera_.set(cv::CAP_PROP_BUFFERSIZE, 1);
}

std::string CameraCapture::describe() const {
  char text[200];
  std::snprintf(text, sizeof text, "camera %s: %.0fx%.0f, auto exposure %.2f, exposure %.2f, gain %.2f",
                settings_.device.c_str(), camera_.get(cv::CAP_PROP_FRAME_WIDTH), camera_.get(cv::CAP_PROP_FRAME_HEIGHT),
                camera_.get(cv::CAP_PROP_AUTO_EXPOSURE), camera_.get(cv::CAP_PROP_EXPOSURE), camera_.get(cv::CAP_PROP_GAIN));
  return text;
}

cv::Mat CameraCapture::grab_grey(size_t index, size_t count) {
  cv::Mat frame;
  for (int i = 0; i <= settings_.discard_frames; ++i) {
    if (!camera_.read(frame) || frame.empty())
      throw Error("camera '" + settings_.device + "' stopped delivering frames at pattern " + std::to_string(index + 1) +
                  " of " + std::to_string(count) + " (unplugged?); the previous calibration is kept");
  }
  cv::Mat grey;
  if (frame.channels() == 1) grey = frame;
  else cv::cvtColor(frame, grey, frame.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U, grey.depth() == CV_16U ? 1.0 / 256 : 1.0);
  return grey.clone();
}

std::vector<cv::Mat> CameraCapture::capture(const std::vector<cv::Mat>& projector_frames,
                                            const std::function<void(const cv::Mat&)>& show) {
  std::vector<cv::Mat> out;
  out.reserve(projector_frames.size());
  for (size_t i = 0; i < projector_frames.size(); ++i) {
    show(projector_frames[i]);
    std::this_thread::sleep_for(settings_.projector_latency);
    out.push_back(grab_grey(i, projector_frames.size()));
    if (out.back().size() != out.front().size())
      throw Error("camera '" + settings_.device + "' changed its frame size during the capture");
  }
  return out;
}

}  // namespace likeness::calib
