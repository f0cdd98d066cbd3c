#pragma once
// `likeness plot`: a motion track drawn over time, for a person checking a synthesis by eye:
// the first modes' alpha_t, the lip aperture the alphas give, the blinks, and the phones.
#include <span>

#include <opencv2/core.hpp>

#include "avatar/synth/motion_track.h"

namespace likeness::synth {

// `aperture` holds one inner-lip opening per frame (in inter-ocular distances, the landmark
// model's unit) or is empty, and then that panel is left out. `modes_shown` alphas are drawn
// (at most the track's modes). Throws likeness::Error when `aperture` is neither empty nor one
// value per frame.
cv::Mat draw_track_figure(const MotionTrack& track, std::span<const double> aperture, int modes_shown = 4);

}  // namespace likeness::synth
