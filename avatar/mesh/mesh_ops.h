#pragma once
// Topology operations on a Mesh: boundary loops, cutting the closed mouth and eye bridges, and
// the named vertex sets the rest of the project addresses the face by.
#include <cstdint>
#include <vector>

#include "avatar/mesh/mesh.h"

namespace likeness::mesh {

// Every boundary loop (edges used by exactly one triangle), each as an ordered, closed vertex
// cycle (first vertex not repeated), longest first. Throws likeness::Error if the boundary is not
// a set of simple cycles (non-manifold).
std::vector<std::vector<uint32_t>> boundary_loops(const Mesh& mesh);

// Removes the triangles all of whose vertices lie on `contour` (an ordered closed contour such
// as the inner lips or an eye's lid margin), which opens a hole bounded by that contour.
// Returns the number of triangles removed.
size_t cut_bridge(Mesh& mesh, const std::vector<uint32_t>& contour);

// MediaPipe 468-vertex canonical face: the fixed contours (vertex indices in MediaPipe order).
struct PrototypeContours {
  std::vector<uint32_t> inner_lips;      // closed loop: upper inner lip then lower, reversed
  std::vector<uint32_t> outer_lips;
  std::vector<uint32_t> left_eye_lids;   // subject's left eye (image right)
  std::vector<uint32_t> right_eye_lids;
  std::vector<uint32_t> jaw;             // lower face contour, ear to ear through the chin
};
const PrototypeContours& prototype_contours();

// Cuts the mouth and both eye bridges of the prototype and fills the named vertex sets
// ("inner_lips", "outer_lips", "lips", "left_eye", "right_eye", "jaw", "silhouette").
// Returns the opened mesh; the input must be the 468-vertex prototype.
Mesh open_prototype(const Mesh& closed_prototype);

}  // namespace likeness::mesh
