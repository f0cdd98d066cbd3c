#pragma once
// The project's own Gray-code decoder (projector <- camera). For every camera pixel:
//  1. shadow mask: the white frame must exceed the black one by min_contrast levels;
//  2. each bit from the sign of pattern - inverse, its confidence |pattern - inverse| against a
//     threshold that grows with the pixel's contrast (noise scales with the signal);
//  3. the finest `uncertain_lsbs` bits may be uncertain (blur washes out the 2-pixel stripes
//     first; a wrong guess there moves the code by a pixel or so, which step 5 absorbs), every
//     coarser bit must be confident;
//  4. isolated codes that disagree with their neighbourhood are dropped (gross errors);
//  5. sub-pixel: a least-squares plane through the integer codes of the (2r+1)^2 window, taken
//     at the pixel (the codes are the projector coordinate rounded; the fit averages the
//     rounding away where the map is smooth).
// Capture faults (projector off, overexposure, wrong frame count) throw likeness::Error.
#include <vector>

#include <opencv2/core.hpp>

#include "calib/gray_code.h"

namespace likeness::calib {

struct DecodeOptions {
  double min_contrast = 15.0;       // white - black, 8-bit levels
  double min_bit_difference = 6.0;  // |pattern - inverse| in levels, at least...
  double bit_relative = 0.10;       // ...and this share of the pixel's white - black
  int uncertain_lsbs = 2;
  int neighbour_radius = 2;         // gross-error check window (5x5)
  double neighbour_tolerance = 2.0; // projector pixels
  int fit_radius = 3;               // sub-pixel plane fit window (7x7)
  double max_overexposed = 0.2;     // refuse when this share of lit pixels is saturated in the white frame
  double min_lit_share = 0.001;     // refuse when fewer camera pixels than this are lit
};

struct DecodeResult {
  cv::Mat projector;   // CV_32FC2 sub-pixel projector coordinates, NaN where invalid
  cv::Mat integer;     // CV_32SC2 integer codes, -1 where invalid
  cv::Mat lit;         // CV_8U 255 where white - black >= min_contrast
  cv::Mat valid;       // CV_8U 255 where projector holds a value
  cv::Mat confidence;  // CV_32F the weakest required bit's |pattern - inverse| / (white - black)
  int lit_pixels = 0;
  int valid_pixels = 0;
  int uncertain_lsb_pixels = 0;  // valid pixels that had at least one uncertain finest bit
  int dropped_as_outliers = 0;
  double fit_residual_px = 0;    // RMS of integer codes about their local planes (about 0.29 for clean rounding)
};

DecodeResult decode_gray_code(const std::vector<cv::Mat>& frames, const GrayCode& code,
                              const DecodeOptions& options = {});

}  // namespace likeness::calib
