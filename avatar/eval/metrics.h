#pragma once
// The measures `likeness eval` compares a synthesized face with the real track by. Every shape
// is 2 x 68 in the motion model's normalised frame (head motion removed, IOD = 1, image y down;
// train::normalise_frame), so every length below is in inter-ocular distances.
//
// A frame whose real track is unusable (lost) is NaN in an aperture series: every function here
// skips the pairs where either side is NaN, so a lost frame costs nothing and means nothing.
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "avatar/common/order_statistics.h"  // median, percentile: the summaries use them

namespace likeness::eval {

// The mouth: outer lips 48-59 and inner lips 60-67 of the iBUG layout.
inline constexpr int kMouthFirst = 48;
inline constexpr int kMouthPoints = 20;

// Sum over the 20 mouth points of the squared distance between the two shapes. RMSE over
// frames = sqrt(sum of these / (20 x frames)): the root mean square point-to-point distance.
double mouth_squared_error(const Eigen::Matrix2Xd& predicted, const Eigen::Matrix2Xd& real);

// Inner-lip opening (capture::inner_lip_opening: the mean vertical gap of the pairs 61-67,
// 62-66, 63-65 along the face's vertical, over the frame's own IOD). Negative when the lips of a
// synthesized shape cross, which keeps the series linear in alpha (what a correlation wants).
double inner_lip_aperture(const Eigen::Matrix2Xd& shape);

// Pearson r over the pairs where both are finite. NaN when fewer than 3 such pairs or either
// side is constant (a static face has no correlation with anything: undefined, not zero).
double pearson_r(std::span<const double> x, std::span<const double> y);

// The lag, in frames, that maximises the correlation of predicted[t + lag] with real[t] over
// |lag| <= max_lag: positive when the prediction comes late. The correlation at each lag is
// Pearson r over the overlap (so a long lag is not penalised for its shorter overlap); the peak
// is refined by a parabola through it and its neighbours, which gives sub-frame resolution (a
// frame is 40 ms at 25 fps; the target is +-10 ms). nullopt when no lag has a defined r.
std::optional<double> best_lag_frames(std::span<const double> predicted, std::span<const double> real,
                                      int max_lag);

// A phone segment, seconds.
struct Segment {
  double start = 0.0, end = 0.0;
};

// The bilabial closure test of one p/b/m segment: within the segment widened by `widen` seconds
// on each side (frame f shows time f / fps), is the predicted minimum inner-lip opening at most
// the real minimum in the same frames plus `tolerance` (IOD)? nullopt when the window holds no
// frame where both are finite.
std::optional<bool> closure_reached(std::span<const double> predicted, std::span<const double> real, double fps,
                                    Segment segment, double widen = 0.040, double tolerance = 0.02);

}  // namespace likeness::eval
