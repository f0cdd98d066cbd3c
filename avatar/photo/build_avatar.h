#pragma once
// The avatar from one photograph (paper, section 5): feature points -> thin-plate warp of the
// prototype -> motion basis and blink key shape carried onto the fitted face -> the mesh
// extended over the whole photo -> eyeballs -> mouth interior -> one Avatar.
#include <string>
#include <vector>

#include "avatar/capture/shape_model.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/avatar_package.h"
#include "avatar/photo/feature_points.h"
#include "avatar/photo/photo_file.h"

namespace likeness::photo {

struct BuildSettings {
  double extension_falloff = 0.6;  // image_extension.h: D as a fraction of the face height
  bool eyes = true;                // build eyeball textures (section 5.2)
  bool mouth = true;               // build the mouth interior geometry
  unsigned seed = 1;               // texture synthesis's random choices
};

struct BuildReport {
  std::vector<std::string> warnings;
  double seconds_fit = 0, seconds_eyes = 0, seconds_mouth = 0;  // wall clock, per stage
};

// `prototype`: the closed 468-vertex canonical face; `prototype_basis`: fields on it (the
// committed motion_basis.txt). The points must be for this photo (size checked).
Avatar build_avatar(const Photo& photo, const FeaturePoints& points, const mesh::Mesh& prototype,
                    const motion::Basis& prototype_basis, const BuildSettings& settings, BuildReport& report);

// The 38 points of the photo's largest face by dlib (warnings for several faces go to report).
FeaturePoints detect_feature_points(const Photo& photo, const capture::ShapeModel& model,
                                    const std::string& source_name, BuildReport& report);

// The photo as the package's texture (RGBA, upright).
RgbaImage photo_texture(const Photo& photo);

}  // namespace likeness::photo
