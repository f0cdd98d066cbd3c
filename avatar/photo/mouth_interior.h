#pragma once
// The mouth interior, which the paper lacked (section 6: "absence of teeth"): geometry placed
// from the fitted lips, drawn behind the face's open mouth by a later render pass.
//   cavity       a dark bowl behind the lips: a 9 x 7 grid from 0.2 mouth widths beyond each
//                corner, from above the upper inner lip to 0.8 mouth widths below the lower
//                one (room for the jaw to open), 1.2 cm behind the inner lips at the middle,
//                curving forward to 0.5 cm at the sides. Its lower half follows the jaw.
//   upper_teeth  an arch of 8 x 1 quads, 0.7 mouth widths wide, from 0.15 mouth widths above the
//                upper inner lip (hidden by the lip) to 0.16 below it, 0.35 cm behind the lips at
//                the middle; fixed to the head (no motion).
//   lower_teeth  the same arch below the lower inner lip (0.1 above it to 0.2 below), following
//                the jaw: each of its vertices takes the motion of the chin (prototype vertex
//                152) in every mode, rigidly, as a bone would.
// Vertices are in avatar coordinates; uv is 0 (the pass colours them). The motion fields have
// the face basis's modes and blend shapes (the blink moves none of them).
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/avatar_package.h"

namespace likeness::photo {

constexpr uint32_t kChinVertex = 152;  // prototype vertex the lower teeth follow

// `face`: the fitted (unextended or extended) face with the "inner_lips" set; `face_basis`: the
// adapted basis on that face's vertices.
MouthInterior build_mouth_interior(const mesh::Mesh& face, const motion::Basis& face_basis);

}  // namespace likeness::photo
