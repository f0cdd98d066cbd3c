#pragma once
// Topology operations on a Mesh: boundary loops, cutting the closed mouth and eye bridges, and
// the named vertex sets the rest of the project addresses the face by.
#include <cstdint>
#include <vector>

#include "avatar/mesh/mesh.h"

namespace likeness::mesh {

// Every boundary loop (edges used by exactly one triangle), each as an ordered, closed vertex
// cycle (first vertex not repeated), longest first. Deterministic: each loop starts at its
// smallest vertex and runs the way its triangles wind it (counter-clockwise round the outer rim
// of a counter-clockwise mesh, clockwise round holes); equal lengths keep smallest-start order.
// Throws likeness::Error if the boundary is not a set of simple cycles (non-manifold: an edge
// shared by three or more triangles, or a vertex on more than two boundary edges).
std::vector<std::vector<uint32_t>> boundary_loops(const Mesh& mesh);

// Removes the triangles all of whose vertices lie on `contour` (an ordered closed contour such
// as the inner lips or an eye's lid margin), which opens a hole bounded by that contour.
// Returns the number of triangles removed.
size_t cut_bridge(Mesh& mesh, const std::vector<uint32_t>& contour);

// MediaPipe 468-vertex canonical face: the fixed contours (vertex indices in MediaPipe order).
// Contours run as closed loops (first vertex not repeated) unless said otherwise. The face looks
// toward +z with y up; the subject's left is +x (image right, u > 0.5).
struct PrototypeContours {
  std::vector<uint32_t> inner_lips;      // closed loop: upper inner lip then lower, reversed
  std::vector<uint32_t> outer_lips;      // closed loop: upper outer lip then lower, reversed
  std::vector<uint32_t> left_eye_lids;   // subject's left eye (image right, +x): upper lid then lower
  std::vector<uint32_t> right_eye_lids;  // subject's right eye (image left, -x): upper lid then lower
  std::vector<uint32_t> jaw;             // open path, subject's right ear (234) through the chin
                                         // (152) to the left ear (454): part of the silhouette
  std::vector<uint32_t> silhouette;      // closed loop, the mesh's 36-vertex outer boundary,
                                         // from the forehead top (10) toward the subject's left
};
const PrototypeContours& prototype_contours();

// Cuts the mouth and both eye bridges of the prototype and fills the named vertex sets
// ("inner_lips", "outer_lips", "lips", "left_eye", "right_eye", "jaw", "silhouette").
// Returns the opened mesh; the input must be the 468-vertex prototype (else likeness::Error).
// The contour sets keep their contour order; "lips" is every vertex of the lip surface (between
// and on the inner and outer lip contours), ascending; the eye sets are the lid margins.
Mesh open_prototype(const Mesh& closed_prototype);

}  // namespace likeness::mesh
