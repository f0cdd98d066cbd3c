#pragma once
// The mouth interior, which the paper lacked (section 6: "absence of teeth"): geometry placed
// from the fitted lips, drawn behind the face's open mouth by a later render pass.
//   cavity       a dark bowl behind the lips: a 9 x 7 grid from 0.2 mouth widths beyond each
//                corner, from above the upper inner lip to 0.8 mouth widths below the lower
//                one (room for the jaw to open), 1.2 cm behind the inner lips at the middle,
//                curving forward to 0.5 cm at the sides. Its lower half follows the jaw.
//   upper_teeth  ten teeth (central and lateral incisors, canines, two premolars a side; widths
//                in proportion to human teeth, the back ones foreshortened by the arch's curve),
//                each its own 3 x 3 quad grid with a gap to its neighbours (the cavity shows
//                through, as the dark line between real teeth) and rounded biting-edge corners.
//                The arch spans 0.7 mouth widths, from 0.15 mouth widths above the upper inner
//                lip (hidden by the lip) to the central incisors' edge 0.16 below it, 0.35 cm
//                behind the lips at the middle and curving back; fixed to the head (no motion).
//   upper_gums   a strip in front of the teeth's roots whose margin is scalloped: it rises over
//                each tooth and dips between them (the papillae), just below the upper inner lip,
//                so it shows when the upper lip lifts or the mouth opens wide.
//   lower_teeth, lower_gums  the same below the lower inner lip (edge of the central incisors
//                0.1 mouth widths above it, roots 0.2 below, 0.15 cm behind the upper teeth:
//                the overjet, which also keeps them apart in depth), following the jaw: each of
//                their vertices takes the motion of the chin (prototype vertex 152) in every
//                mode, rigidly, as a bone would.
// Vertices are in avatar coordinates. uv is a position on the part's own surface for the
// procedural shading below: teeth (across the tooth 0..1, gum margin 0 .. biting edge 1), gums
// (along the arch 0..1, root 0 .. margin 1), cavity 0. The motion fields have the face basis's
// modes and blend shapes (the blink moves none of them).
#include <vector>

#include <glm/vec3.hpp>

#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/avatar_package.h"

namespace likeness::photo {

constexpr uint32_t kChinVertex = 152;  // prototype vertex the lower teeth follow

// `face`: the fitted (unextended or extended) face with the "inner_lips" set; `face_basis`: the
// adapted basis on that face's vertices.
MouthInterior build_mouth_interior(const mesh::Mesh& face, const motion::Basis& face_basis);

// Linear RGB per mouth vertex, made from the geometry and its uvs (the photo rarely shows teeth,
// so nothing is taken from it): enamel with rounded (darker) sides, a yellower neck at the gum
// margin and a greyer, translucent biting edge; pink gums; the dark red-brown cavity; every part
// darker the further it lies behind the front teeth (the back of the mouth gets little light).
std::vector<glm::vec3> mouth_interior_colours(const MouthInterior& mouth);

}  // namespace likeness::photo
