#pragma once
// Finding the face in one photograph: dlib's HOG frontal detector, then dlib's 68-point shape
// predictor (sub-pixel, avatar/capture/shape_model.h) in the detector's box.
//   - no face: likeness::Error (the user can place the points by hand: --points);
//   - several faces: the largest box is taken, with a warning;
//   - a face under kSmallFaceSize pixels wide (its 68 points' extent): a warning (a soft
//     texture, less exact points; the bundled astronaut.png face is 92 px); under kMinFaceSize:
//     likeness::Error (too few pixels for a texture and for the predictor).
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "avatar/capture/shape_model.h"

namespace likeness::photo {

constexpr int kSmallFaceSize = 100;  // width of the 68 points (ear to ear), pixels: warning below
constexpr int kMinFaceSize = 50;     // error below

// The detector first searches a copy whose longest side is at most kQuickSearchSide (its time
// grows with the pixel count: a 1024 x 1024 photo costs a third as much at 640); only when that
// finds no face is the photo searched again with its longest side up to kFullSearchSide (the
// photo itself when smaller), so a face too small for the reduced copy is still found.
constexpr int kQuickSearchSide = 640;
constexpr int kFullSearchSide = 1024;

struct DetectionSearch {  // the two searches' longest sides (tests and benchmarks vary them)
  int quick_side = kQuickSearchSide;
  int full_side = kFullSearchSide;
};

struct DetectedFace {
  Eigen::Matrix<double, 68, 2> ibug;  // pixels, x right, y down
  cv::Rect box;                       // the detector's box
  double width = 0;                   // the points' horizontal extent, pixels
  int faces_found = 0;                // in the search that found the face
  double search_scale = 1;            // the scale of the copy the detector searched (1: the photo)
  std::vector<std::string> warnings;
};

// `photo` is CV_8UC3 BGR. `source_name` names the photo in messages.
DetectedFace detect_face(const cv::Mat& photo, const capture::ShapeModel& model, const std::string& source_name,
                         const DetectionSearch& search = {});

}  // namespace likeness::photo
