#pragma once
// Finding the iris in an eye image by a Hough transform for circles (paper, section 5.2 uses a
// generalised Hough transform; the iris is a circle seen from the front).
//
// Every strong edge pixel votes, along its gradient, for centres at distance r on its darker
// side (the iris is darker than the sclera), for each r in [min_radius, max_radius] in steps of
// half a pixel, into an (x, y, r) accumulator with bilinear splatting. Votes at each r are
// divided by the circumference, so a circle's score is the fraction of its edge that is seen,
// and large circles do not win by length alone: the lids hide the iris's top and bottom, its
// sides carry it. Votes weigh by gradient magnitude (in units of the edge threshold), so the
// strong iris-sclera edge outvotes the pupil's ring and lashes. The peak is refined to sub-pixel by a weighted centroid in (x, y) and a
// parabola in r.
#include <opencv2/core/mat.hpp>

namespace likeness::photo {

struct Circle {
  double x = 0, y = 0, radius = 0;  // pixels of the given image
  double score = 0;                 // votes per unit of circumference, edge-strength weighted
};

// `grey`: CV_8UC1. `mask` (optional, CV_8UC1, same size): only edge pixels where it is non-zero
// vote (the visible eye opening). Throws likeness::Error for an empty image or a bad radius range.
Circle find_iris(const cv::Mat& grey, double min_radius, double max_radius, const cv::Mat& mask = cv::Mat());

}  // namespace likeness::photo
