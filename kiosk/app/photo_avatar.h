#pragma once
// An avatar package built from a photograph (avatar/photo/avatar_package.h) as the parts the
// renderer draws (avatar_scene.h): the fitted mesh, basis and photo texture as they are, the
// eyeballs, the mouth interior turned into jaw-anchored geometry, and the photo as background.
#include "avatar/photo/avatar_package.h"
#include "kiosk/app/avatar_scene.h"

namespace likeness::app {

// Throws likeness::Error when the package's mouth motion is not the rigid-jaw kind the mouth
// pass draws (each vertex a fixed share of one face vertex's motion).
AvatarAssets assets_from_avatar(const photo::Avatar& avatar);

// The mouth interior as the mouth pass wants it: every vertex anchored to the face vertex its
// motion copies (photo::kChinVertex) with the share of that motion it takes, and coloured by
// photo::mouth_interior_colours (cavity, shaded teeth with gaps, gums).
engine::MouthGeometry mouth_geometry(const photo::MouthInterior& mouth, const motion::Basis& face_basis);

}  // namespace likeness::app
