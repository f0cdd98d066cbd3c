#pragma once
// Non-parametric texture synthesis by Efros & Leung ("Texture synthesis by non-parametric
// sampling", ICCV 1999), which the paper uses to complete the parts of the iris and sclera that
// the eyelids hide (section 5.2, figure 3).
//
// Unknown pixels are filled from the boundary inwards, those with the most known neighbours
// first. For each, its window (known pixels only, weighted by a Gaussian of sigma = window/6.4)
// is compared (SSD) with the window round every candidate source pixel; among the candidates
// within (1 + epsilon) of the best match one is drawn at random and its colour copied. A filled
// pixel counts as known for the pixels after it.
#include <opencv2/core/mat.hpp>

namespace likeness::photo {

struct SynthesisSettings {
  int window = 7;          // odd, pixels
  double epsilon = 0.1;    // the candidate band above the best match
  unsigned seed = 1;       // the random choice among candidates
};

// image: CV_8UC3, changed in place at the pixels where `fill` is non-zero.
// known: CV_8UC1, non-zero where the image is valid (may include pixels of other classes).
// source: CV_8UC1, non-zero at pixels whose windows may be copied from (each must be known, and
// its whole window known). Throws likeness::Error when there is nothing to copy from.
void synthesize_texture(cv::Mat& image, const cv::Mat& known, const cv::Mat& fill, const cv::Mat& source,
                        const SynthesisSettings& settings = {});

}  // namespace likeness::photo
