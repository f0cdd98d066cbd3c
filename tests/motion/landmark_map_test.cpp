// The 68 -> prototype correspondence against the prototype's own geometry, and the carrying of
// landmark displacements onto the mesh.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "avatar/mesh/mesh.h"
#include "avatar/motion/landmark_map.h"

namespace likeness::motion {
namespace {

const mesh::Mesh& prototype() {
  static const mesh::Mesh m = mesh::load_mesh(mesh::prototype_mesh_path());
  return m;
}

glm::vec3 at(int ibug) { return prototype().positions[ibug68_to_prototype()[size_t(ibug)]]; }

TEST(LandmarkMap, IsMirrorSymmetricLikeTheIbugLayout) {
  // iBUG mirror pairs (subject's right <-> left).
  const int pairs[][2] = {{0, 16}, {4, 12}, {8, 8}, {17, 26}, {21, 22}, {31, 35}, {36, 45}, {39, 42},
                          {37, 44}, {41, 46}, {48, 54}, {50, 52}, {58, 56}, {60, 64}, {61, 63}, {67, 65}};
  for (const auto& p : pairs) {
    EXPECT_NEAR(at(p[0]).x, -at(p[1]).x, 0.05) << p[0] << " / " << p[1];
    EXPECT_NEAR(at(p[0]).y, at(p[1]).y, 0.05) << p[0] << " / " << p[1];
  }
  std::set<uint32_t> distinct(ibug68_to_prototype().begin(), ibug68_to_prototype().end());
  EXPECT_EQ(distinct.size(), 68u);
}

TEST(LandmarkMap, OrderingFollowsTheFace) {
  EXPECT_LT(at(0).x, at(8).x);          // jaw runs subject's right (-x) to left
  EXPECT_LT(at(8).y, at(57).y);         // chin below the lower lip
  EXPECT_LT(at(57).y, at(66).y);        // outer lower lip below inner lower lip
  EXPECT_LT(at(66).y, at(62).y);        // lower inner lip below upper inner lip
  EXPECT_LT(at(62).y, at(51).y);        // upper inner lip below upper outer lip
  EXPECT_LT(at(51).y, at(33).y);        // lip below the nose
  EXPECT_LT(at(33).y, at(27).y);        // nose base below the bridge
  EXPECT_LT(at(37).y, at(19).y);        // eye below the brow
  EXPECT_LT(at(36).x, at(39).x);        // right eye: outer corner at -x of the inner one
  EXPECT_GT(at(30).z, at(27).z);        // nose tip nearer the viewer than the bridge
  EXPECT_NEAR(prototype_iod(prototype()), 6.1, 0.3);
}

TEST(LandmarkMap, CarriesDisplacementsOntoTheMesh) {
  const LandmarkToMesh map(prototype());
  // Open the jaw: landmarks below the mouth move down by 0.1 IOD (image y down).
  Eigen::Matrix2Xd d = Eigen::Matrix2Xd::Zero(2, 68);
  for (int i : {5, 6, 7, 8, 9, 10, 11, 55, 56, 57, 58, 59, 65, 66, 67}) d(1, i) = 0.1;
  const Eigen::MatrixXd field = map.field(d);
  const double iod = prototype_iod(prototype());
  // At the corresponding vertices the field is exactly the landmark motion, in mesh units, y up.
  EXPECT_NEAR(field(ibug68_to_prototype()[8], 1), -0.1 * iod, 1e-9);
  EXPECT_NEAR(field(ibug68_to_prototype()[30], 1), 0.0, 1e-9);
  EXPECT_EQ(field.col(2).cwiseAbs().maxCoeff(), 0.0);
  // A lower-lip vertex that is not a landmark moves down too; the forehead stays nearly still.
  EXPECT_LT(field(16, 1), -0.3 * 0.1 * iod);  // vertex 16: lower lip, between landmarks
  EXPECT_NEAR(field(10, 1), 0.0, 1e-9);  // vertex 10: top of the forehead, an anchor
  EXPECT_LT(std::abs(field(151, 1)), 0.1 * 0.1 * iod);  // vertex 151: mid forehead
  // Negative control: a zero displacement gives a zero field.
  EXPECT_EQ(map.field(Eigen::Matrix2Xd::Zero(2, 68)).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace likeness::motion

#include "avatar/mesh/mesh_ops.h"
#include "avatar/motion/blink_shape.h"

namespace likeness::motion {
namespace {

TEST(BlinkShape, ClosesBothEyesAndMovesNothingFar) {
  const Eigen::MatrixXd blink = blink_key_shape(prototype());
  const auto& c = mesh::prototype_contours();
  for (const auto* lids : {&c.left_eye_lids, &c.right_eye_lids}) {
    // Mid upper lid (index 4 of the upper half) meets mid lower lid (index 12) when closed.
    const uint32_t up = (*lids)[4], down = (*lids)[12];
    const double gap_open = prototype().positions[up].y - prototype().positions[down].y;
    const double gap_closed = gap_open + blink(up, 1) - blink(down, 1);
    EXPECT_GT(gap_open, 0.2);
    EXPECT_LT(std::abs(gap_closed), 0.05 * gap_open) << "eye does not close";
  }
  EXPECT_EQ(blink.row(1).norm(), 0.0);   // nose tip
  EXPECT_EQ(blink.row(13).norm(), 0.0);  // upper inner lip
  EXPECT_EQ(blink.col(2).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace likeness::motion
