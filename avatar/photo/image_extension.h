#pragma once
// Extending the fitted face over the whole photograph, so that the face blends into the rest of
// the picture with no seam when the jaw moves: the neck, hair and background stretch a little
// instead of the face sliding over a still photo.
//
// Construction: rays from the centre of the face's silhouette through each of its 36 vertices
// (the face oval is star-shaped about its centre). Along each ray, five rings of new vertices
// between the silhouette and the photo's border, and one on the border; quads between
// neighbouring rings, and a fan at each photo corner that falls between two rays. So the mesh
// covers the photo rectangle exactly, with no overlap.
//
// Motion: an extension vertex at distance d beyond its silhouette vertex moves with that
// vertex's displacement times w(d) = 1 - smoothstep(0, D, d): continuous at the silhouette, zero
// from D on, with zero slope there. D = falloff x the face's height, shortened on rays where the
// photo border is nearer (the border never moves, so the frame's edge stays put).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "avatar/mesh/mesh.h"
#include "avatar/photo/face_fit.h"

namespace likeness::photo {

struct ImageExtension {
  uint32_t face_vertex_count = 0;   // vertices [0, face) are the face's; the rest are added
  std::vector<uint32_t> follows;    // per added vertex: the silhouette vertex whose motion it takes
  std::vector<float> weight;        // per added vertex: w(d)
};

// Appends the extension's vertices and triangles to `face` (avatar coordinates, with the
// "silhouette" set) and adds the set "extension". `falloff` is D as a fraction of the face's
// height (silhouette extent in y).
ImageExtension extend_over_image(mesh::Mesh& face, const PhotoFrame& frame, double falloff = 0.6);

// A face field (face_vertex_count x 3) extended to every vertex of the extended mesh.
Eigen::MatrixXd extend_field(const Eigen::MatrixXd& face_field, const ImageExtension& extension);

}  // namespace likeness::photo
