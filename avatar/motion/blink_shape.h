#pragma once
// The eyelid blink key shape on the prototype (a blend shape for the compute pass): the upper lid
// margin of each eye comes down to just above the lower one (which rises a little), and the skin
// above the lid follows with a smooth falloff. Built from the mesh's lid contours rather than
// from data: dlib's eyelid points in GRID barely resolve blinks (docs/motion-model.md).
#include <Eigen/Core>

#include "avatar/mesh/mesh.h"

namespace likeness::motion {

// V x 3 displacement, in mesh units, for a fully closed eye (weight 1).
Eigen::MatrixXd blink_key_shape(const mesh::Mesh& prototype);

}  // namespace likeness::motion
