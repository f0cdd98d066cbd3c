#pragma once
// Eyeballs from the photograph (paper, section 5.2, figure 3): the eye regions from the fitted
// lid contours, the iris by Hough transform (iris_hough.h), the opening split into iris and
// sclera, the parts the lids hide completed by Efros-Leung synthesis (texture_synthesis.h),
// and the texture mapped onto a sphere set behind the eyeless face.
//
// The eyeball: radius 2.05 x the iris radius (a human eyeball's 12 mm over the iris's 5.85 mm),
// at least enough to fill the lid opening; centred behind the iris (the subject looks into the
// camera); its front 0.02 cm behind the deepest lid-margin vertex, so the lids cover its rim.
// The texture is the front hemisphere seen orthographically along -z: texel (u, v) is the
// sphere point x = (2u - 1) R, y = (1 - 2v) R, z = +sqrt(R^2 - x^2 - y^2) from the centre.
#include <array>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "avatar/mesh/mesh.h"
#include "avatar/photo/avatar_package.h"
#include "avatar/photo/face_fit.h"
#include "avatar/photo/iris_hough.h"

namespace likeness::photo {

struct EyeDiagnostics {
  Circle iris;            // photo pixels
  double eyeball_radius_px = 0;
  int synthesized_texels = 0;
};

// `fitted`: the fitted face (avatar coordinates, uv = photo position; sets "right_eye",
// "left_eye"). Returns [0] the subject's right eye, [1] the left.
std::array<Eyeball, 2> build_eyeballs(const cv::Mat& photo_bgr, const mesh::Mesh& fitted, const PhotoFrame& frame,
                                      unsigned seed, std::vector<std::string>& warnings,
                                      std::array<EyeDiagnostics, 2>* diagnostics = nullptr);

}  // namespace likeness::photo
