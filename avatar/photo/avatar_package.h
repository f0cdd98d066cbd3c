#pragma once
// The avatar package: everything `likeness build` makes from one photograph, in one folder.
//
//   AVATAR/avatar.txt      manifest (below)
//   AVATAR/mesh.mesh       the fitted face extended over the photo (likeness-mesh 1, cm)
//   AVATAR/basis.txt       the adapted motion basis: 9 modes + the blink key shape (likeness-basis 1)
//   AVATAR/texture.png     the photograph, upright (the mesh's uv address it)
//   AVATAR/points.json     the 38 feature points (likeness-points 1): edit and rebuild with --points
//   AVATAR/right_eye.png   eyeball textures (when eyes were built): the front hemisphere seen
//   AVATAR/left_eye.png      orthographically, u right, v down, the sphere's disc filling the square
//   AVATAR/mouth.mesh      mouth interior geometry (sets cavity, upper_teeth, lower_teeth) and
//   AVATAR/mouth.basis       its motion fields (the lower teeth follow the jaw)
//
// Manifest, one record per line:
//   likeness-avatar 1
//   photo W H                        photo size in pixels
//   cm_per_pixel S                   avatar(px, py) = ((px - W/2) S, (H/2 - py) S)
//   face_vertices N                  mesh vertices [0, N) are the prototype's, the rest the extension
//   mesh mesh.mesh | basis basis.txt | texture texture.png | points points.json
//   eye right|left X Y Z R IRIS FILE eyeball centre (cm), radius (cm), iris radius (cm), texture
//   mouth mouth.mesh mouth.basis
//   end
// Saving writes a temporary folder beside AVATAR and renames it into place (an existing package
// is swapped out atomically, then removed), so a failed build never leaves a half-written
// avatar. Loading validates every file and their agreement (counts, sizes, finiteness) and
// throws likeness::Error naming the file and the cause.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "avatar/common/image_io.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/face_fit.h"
#include "avatar/photo/feature_points.h"

namespace likeness::photo {

struct Eyeball {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // avatar cm
  double radius = 0.0;                               // cm
  double iris_radius = 0.0;                          // cm, measured on the sphere's front
  RgbaImage texture;                                 // square
};

struct MouthInterior {
  mesh::Mesh mesh;      // sets "cavity", "upper_teeth", "lower_teeth"
  motion::Basis basis;  // the face basis's fields, on the mouth mesh's vertices
};

struct Avatar {
  PhotoFrame frame;
  uint32_t face_vertex_count = 0;
  mesh::Mesh mesh;
  motion::Basis basis;
  RgbaImage texture;
  FeaturePoints points;
  std::optional<std::array<Eyeball, 2>> eyes;  // [0] the subject's right (image left), [1] left
  std::optional<MouthInterior> mouth;
};

// Throws likeness::Error (prefixed by `source_name`) when the parts disagree.
void validate_avatar(const Avatar& avatar, const std::string& source_name);

void save_avatar(const Avatar& avatar, const std::filesystem::path& folder);
Avatar load_avatar(const std::filesystem::path& folder);

}  // namespace likeness::photo
