#pragma once
// The documented correspondence between the iBUG 68-point layout that dlib tracks and vertices
// of the prototype face (MediaPipe's 468-vertex canonical mesh), and the carrying of landmark
// displacements onto the whole mesh (paper, eq. 1: the modes live on the prototype surface).
//
// Table (iBUG index -> prototype vertex), subject's right = image left = mesh -x:
//   jaw 0..16      the prototype's jaw contour 234 ... 152 ... 454 (21 vertices), sampled
//                  symmetrically at i * 20/16
//   brows 17..21   70 63 105 66 107        22..26  336 296 334 293 300
//   nose 27..30    168 197 5 4             31..35  98 97 2 326 327
//   right eye 36..41  33 160 158 133 153 144   left eye 42..47  362 385 387 263 373 380
//   outer lips 48..59  61 40 37 0 267 270 291 321 314 17 84 91
//   inner lips 60..67  78 81 13 311 308 402 14 178
// docs/motion-model.md draws it; tests/motion check symmetry and ordering against the geometry.
#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "avatar/mesh/mesh.h"

namespace likeness::motion {

constexpr int kLandmarkCount = 68;
const std::array<uint32_t, kLandmarkCount>& ibug68_to_prototype();

// iBUG indices of the points that do not move with speech (nose bridge and base, eye corners),
// on which rigid head motion is estimated.
const std::array<int, 13>& stable_landmarks();

// Inter-ocular distance of the prototype (distance between the two eyes' lid-contour centres),
// in mesh units: the scale from normalised landmark units to the mesh.
double prototype_iod(const mesh::Mesh& prototype);

// Carries a displacement of the 68 landmarks (2 x 68, normalised: IOD = 1, image y down) onto
// every vertex of the prototype: scaled by the prototype's IOD, y flipped, no depth motion (the
// paper flattens the model to 2D for photographs), and interpolated from the 68 corresponding
// vertices by a thin-plate spline over the mesh's (x, y), with the silhouette above the brows
// held still. Returns V x 3.
class LandmarkToMesh {
 public:
  explicit LandmarkToMesh(const mesh::Mesh& prototype);
  Eigen::MatrixXd field(const Eigen::Matrix2Xd& landmark_displacement) const;

 private:
  Eigen::MatrixX2d vertex_xy_;   // V x 2
  Eigen::MatrixXd kernel_map_;   // V x 68: the linear map from control values to vertex values
  double iod_ = 1.0;
};

}  // namespace likeness::motion
