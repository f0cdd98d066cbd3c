#pragma once
// A stand-in avatar built from the committed prototype face alone, until the photo avatar
// (avatar/photo/) feeds real ones: eyeballs set behind the prototype's eye openings with a drawn
// iris, and a mouth interior (cavity, upper and lower teeth) placed from its inner-lip contour.
// Used by the golden tests, the benchmark and previews; the placement rules are documented
// where they are made (prototype_avatar.cpp).
#include <optional>

#include "avatar/common/image_io.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "kiosk/app/avatar_scene.h"

namespace likeness::app {

// The prototype's vertex that carries the lower teeth and the cavity floor: the centre of the
// lower inner lip (MediaPipe 14), which the GRID model's first (jaw) mode moves down.
inline constexpr uint32_t kPrototypeLowerLipCentre = 14;

// A front view of an eyeball: sclera, an iris of `iris` colour with a darker rim, a pupil.
RgbaImage make_eye_texture(uint32_t size, const glm::vec3& iris);

// Two eyeballs behind the "right_eye" and "left_eye" lid contours of an opened prototype
// (mesh::open_prototype). Throws likeness::Error if the mesh lacks those sets.
std::vector<EyeballAsset> prototype_eyes(const mesh::Mesh& opened);

// Cavity and teeth behind the "inner_lips" contour of an opened prototype.
engine::MouthGeometry prototype_mouth(const mesh::Mesh& opened);

// The opened prototype with eyes and mouth; the background photo, when given, covers the face's
// box grown by `photo_margin` (a fraction of its larger side) on every side.
AvatarAssets make_prototype_avatar(const std::optional<motion::Basis>& basis, RgbaImage face_texture,
                                   RgbaImage background, float photo_margin = 0.15f);

}  // namespace likeness::app
