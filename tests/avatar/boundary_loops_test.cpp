// boundary_loops and cut_bridge on planted grids whose boundaries are known by construction.
#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "avatar/mesh/mesh_ops.h"
#include "tests/avatar/planted_meshes.h"
#include "tests/support/expect_error.h"

namespace likeness::mesh {
namespace {

using testing::planted_grid;
using Loop = std::vector<uint32_t>;

TEST(BoundaryLoops, ClosedFanHasNone) {
  // A tetrahedron: every edge is shared by two triangles.
  Mesh tetrahedron;
  tetrahedron.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetrahedron.uvs.resize(4);
  tetrahedron.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  EXPECT_TRUE(boundary_loops(tetrahedron).empty());
}

TEST(BoundaryLoops, GridRimRunsCounterClockwise) {
  // 4 x 4 vertices: the rim is the 12 outer vertices, in the triangles' (counter-clockwise) order.
  const auto loops = boundary_loops(planted_grid(4));
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0], (Loop{0, 1, 2, 3, 7, 11, 15, 14, 13, 12, 8, 4}));
}

TEST(BoundaryLoops, GridWithTwoHoles) {
  // 6 x 6 vertices (index x + 6y). Hole A: quads (1,1) and (2,1), bounded by 6 vertices. Hole B:
  // quad (3,3), bounded by 4. They share no vertex with each other or the rim.
  const Mesh mesh = planted_grid(6, {{1, 1}, {2, 1}, {3, 3}});
  const auto loops = boundary_loops(mesh);
  ASSERT_EQ(loops.size(), 3u);
  EXPECT_EQ(loops[0].size(), 20u);  // the rim, 4 x 5 edges
  EXPECT_EQ(loops[0].front(), 0u);
  // Holes run clockwise (the surrounding triangles wind the other way round them), each
  // starting at its smallest vertex.
  EXPECT_EQ(loops[1], (Loop{7, 13, 14, 15, 9, 8}));
  EXPECT_EQ(loops[2], (Loop{21, 27, 28, 22}));
}

TEST(BoundaryLoops, BowtieVertexIsRejected) {
  // Two triangles touching at one vertex: vertex 0 lies on four boundary edges.
  Mesh bowtie;
  bowtie.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  bowtie.uvs.resize(5);
  bowtie.triangles = {{0, 1, 2}, {0, 3, 4}};
  ASSERT_ERROR_CONTAINS(boundary_loops(bowtie), "vertex 0 is on 4 boundary edges");
}

TEST(BoundaryLoops, EdgeSharedByThreeTrianglesIsRejected) {
  Mesh fin;
  fin.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fin.uvs.resize(5);
  fin.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  ASSERT_ERROR_CONTAINS(boundary_loops(fin), "shared by 3 triangles");
}

TEST(CutBridge, RemovesExactlyTheTrianglesInsideAContour) {
  // 4 x 4 vertices; contour 5 6 10 9 bounds the centre quad, whose two triangles are the only
  // ones with all three corners on it.
  Mesh mesh = planted_grid(4);
  EXPECT_EQ(cut_bridge(mesh, {5, 6, 10, 9}), 2u);
  EXPECT_EQ(mesh.triangles.size(), 16u);
  const auto loops = boundary_loops(mesh);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(loops[1], (Loop{5, 9, 10, 6}));
}

TEST(CutBridge, ContourWithoutBridgeRemovesNothing) {
  // Negative control: the contour of a hole that is already open has no bridge to cut.
  Mesh mesh = planted_grid(6, {{3, 3}});
  const size_t before = mesh.triangles.size();
  EXPECT_EQ(cut_bridge(mesh, {21, 27, 28, 22}), 0u);
  EXPECT_EQ(mesh.triangles.size(), before);
  // A straight row of vertices bounds no triangle either.
  EXPECT_EQ(cut_bridge(mesh, {12, 13, 14, 15, 16, 17}), 0u);
}

}  // namespace
}  // namespace likeness::mesh
