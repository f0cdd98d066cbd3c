// Surface export: files parse back to the same geometry, carry the hash and block size, the
// point cloud covers the surface at the asked spacing; the surface is the prototype in mm.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "calib/surface_export.h"
#include "tests/calib/sim_fixture.h"

namespace likeness::calib {
namespace {

namespace fs = std::filesystem;

fs::path out_dir() {
  const fs::path d = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "calib" / "export";
  fs::create_directories(d);
  return d;
}

TEST(Surface, PrototypeIsPlacedInMillimetresBehindTheFrontFace) {
  const auto& s = test::prototype_surface();
  ASSERT_EQ(s.vertex_count(), 468u);
  EXPECT_EQ(s.mesh_to_mm, 10.0);
  double zmax = -1e9, zmin = 1e9, ymin = 1e9, ymax = -1e9;
  for (const auto& p : s.positions) {
    zmax = std::max(zmax, p.z());
    zmin = std::min(zmin, p.z());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  EXPECT_NEAR(zmax, -10.0, 1e-9);               // front margin
  EXPECT_NEAR(ymax - ymin, 176.65, 0.1);        // the canonical face is 17.7 cm tall
  EXPECT_GT(s.block_size.z(), -zmin);           // the block holds the whole face
  EXPECT_EQ(s.hash.size(), 16u);
}

TEST(SurfaceExport, ObjAndPlyHoldTheGeometryAndTheHeader) {
  const auto& s = test::prototype_surface();
  export_obj(s, out_dir() / "face.obj");
  export_ply(s, out_dir() / "face.ply");
  std::istringstream obj(read_file(out_dir() / "face.obj"));
  std::string line;
  size_t v = 0, vt = 0, f = 0;
  bool hash = false;
  while (std::getline(obj, line)) {
    if (line.rfind("v ", 0) == 0) {
      double x, y, z;
      ASSERT_EQ(std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z), 3);
      EXPECT_LT((Vec3(x, y, z) - s.positions[v]).norm(), 1e-3);
      ++v;
    }
    vt += line.rfind("vt ", 0) == 0;
    f += line.rfind("f ", 0) == 0;
    hash = hash || line.find(s.hash) != std::string::npos;
  }
  EXPECT_EQ(v, 468u);
  EXPECT_EQ(vt, 468u);
  EXPECT_EQ(f, s.triangles.size());
  EXPECT_TRUE(hash);
  const std::string ply = read_file(out_dir() / "face.ply");
  EXPECT_NE(ply.find("element vertex 468"), std::string::npos);
  EXPECT_NE(ply.find("block size"), std::string::npos);
}

TEST(SurfaceExport, PointCloudCoversTheSurfaceAtTheSpacing) {
  const auto& s = test::prototype_surface();
  double area = 0;
  for (const auto& t : s.triangles)
    area += 0.5 * (s.positions[t[1]] - s.positions[t[0]]).cross(s.positions[t[2]] - s.positions[t[0]]).norm();
  const size_t n2 = export_point_cloud(s, 2.0, out_dir() / "face_2mm.xyz");
  const size_t n1 = export_point_cloud(s, 1.0, out_dir() / "face_1mm.xyz");
  // Barycentric grids give about 2 points per spacing^2 cell of area... within a factor of 3.
  EXPECT_GT(double(n1), area / 1.0 / 3);
  EXPECT_LT(double(n1), area / 1.0 * 3);
  EXPECT_NEAR(double(n1) / double(n2), 4.0, 1.0);  // halving the spacing quadruples the points
  // Every point lies inside the block.
  std::istringstream in(read_file(out_dir() / "face_2mm.xyz"));
  std::string line;
  size_t count = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    double x, y, z;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf %lf %lf", &x, &y, &z), 3);
    EXPECT_LT(z, 0.0);
    EXPECT_GT(z, -s.block_size.z());
    EXPECT_LT(std::abs(x), 0.5 * s.block_size.x());
    ++count;
  }
  EXPECT_EQ(count, n2);
  EXPECT_THROW(export_point_cloud(s, 0.0, out_dir() / "bad.xyz"), Error);
}

TEST(Surface, UnknownUnitsAndEmptyMeshesAreRefused) {
  mesh::Mesh m = mesh::load_mesh(mesh::prototype_mesh_path());
  m.units = "furlong";
  EXPECT_THROW(make_surface(m, "x.mesh"), Error);
  EXPECT_THROW(make_surface(mesh::Mesh{}, "empty.mesh"), Error);
}

}  // namespace
}  // namespace likeness::calib
