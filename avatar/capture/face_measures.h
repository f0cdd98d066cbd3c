#pragma once
// Scale-free measures of one frame's 68 landmarks (iBUG 300-W layout, 0-based indices).
#include <span>

namespace likeness::capture {

struct Point2 {
  float x = 0.0f;
  float y = 0.0f;
};

// Mean of the six points of the subject's right eye (36-41) and left eye (42-47).
Point2 right_eye_centre(std::span<const float> frame_xy);
Point2 left_eye_centre(std::span<const float> frame_xy);

// Distance between the two eye centres (IOD), in pixels.
float inter_ocular_distance(std::span<const float> frame_xy);

// Inner-lip opening in IOD units: the mean over the pairs (61, 67), (62, 66), (63, 65) of the
// distance between upper and lower inner lip measured along the face's vertical (perpendicular to
// the line through the eye centres, so a tilted head still measures its mouth). About 0 when the
// lips are closed.
float inner_lip_opening(std::span<const float> frame_xy);

}  // namespace likeness::capture
