// The text mesh format: what is written reads back exactly, and save/validate refuse bad meshes.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "avatar/mesh/mesh.h"
#include "tests/avatar/planted_meshes.h"
#include "tests/support/expect_error.h"

namespace likeness::mesh {
namespace {

namespace fs = std::filesystem;

void expect_same_mesh(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.units, b.units);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.uvs.size(), b.uvs.size());
  for (size_t i = 0; i < a.positions.size(); ++i) {
    // Bit-exact: the format promises a lossless round trip.
    EXPECT_EQ(a.positions[i].x, b.positions[i].x) << "vertex " << i;
    EXPECT_EQ(a.positions[i].y, b.positions[i].y) << "vertex " << i;
    EXPECT_EQ(a.positions[i].z, b.positions[i].z) << "vertex " << i;
    EXPECT_EQ(a.uvs[i].x, b.uvs[i].x) << "vertex " << i;
    EXPECT_EQ(a.uvs[i].y, b.uvs[i].y) << "vertex " << i;
  }
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.vertex_sets, b.vertex_sets);
}

Mesh planted_mesh_with_awkward_numbers() {
  Mesh mesh = testing::planted_grid(3);
  // Values whose shortest decimal form is long, tiny or negative zero.
  mesh.positions[0] = {0.1f, -1.0f / 3.0f, std::numeric_limits<float>::denorm_min()};
  mesh.positions[1] = {-0.0f, 1e-30f, 123456.789f};
  mesh.uvs[2] = {std::nextafter(1.0f, 0.0f), 0.7f};
  mesh.vertex_sets["corners"] = {0, 2, 8, 6};
  mesh.vertex_sets["centre"] = {4};
  return mesh;
}

TEST(MeshFormat, FormatThenParseIsLossless) {
  const Mesh planted = planted_mesh_with_awkward_numbers();
  const Mesh read_back = parse_mesh(format_mesh(planted), "planted");
  expect_same_mesh(planted, read_back);
  EXPECT_TRUE(std::signbit(read_back.positions[1].x));
}

TEST(MeshFormat, FormatIsStableAcrossRoundTrips) {
  const Mesh prototype = load_mesh(prototype_mesh_path());
  const std::string once = format_mesh(prototype);
  EXPECT_EQ(format_mesh(parse_mesh(once, "once")), once);
}

TEST(MeshFormat, CommentsBlankLinesAndCrlfAreAccepted) {
  const std::string text =
      "# a comment before the magic\r\n"
      "likeness-mesh 1\r\n"
      "\r\n"
      "units m\r\n"
      "vertices 3\r\n"
      "triangles 1\r\n"
      "v 0 0 0 0 0\r\n"
      "  # indented comment\r\n"
      "v 1 0 0 1 0\r\n"
      "v 0 1 0 0 1\r\n"
      "f 0 1 2\r\n"
      "set tip 1 2\r\n";
  const Mesh mesh = parse_mesh(text, "crlf");
  EXPECT_EQ(mesh.units, "m");
  EXPECT_EQ(mesh.vertex_count(), 3u);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(mesh.vertex_sets.at("tip"), std::vector<uint32_t>{2});
}

TEST(MeshFormat, SaveThenLoadIsLossless) {
  const fs::path path = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "mesh_format" / "planted.mesh";
  const Mesh planted = planted_mesh_with_awkward_numbers();
  save_mesh(planted, path);
  expect_same_mesh(planted, load_mesh(path));
}

TEST(MeshFormat, ValidateNamesTheCause) {
  EXPECT_NO_THROW(validate_mesh(testing::planted_grid(3), "in-memory"));

  Mesh nan_position = testing::planted_grid(3);
  nan_position.positions[4].y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_ERROR_CONTAINS(validate_mesh(nan_position, "in-memory"), "in-memory: ", "vertex 4: non-finite");

  Mesh bad_index = testing::planted_grid(3);
  bad_index.triangles[1][2] = 9;
  EXPECT_ERROR_CONTAINS(validate_mesh(bad_index, "in-memory"), "in-memory: ", "index 9 out of range");

  Mesh degenerate = testing::planted_grid(3);
  degenerate.triangles[0] = {3, 3, 4};
  EXPECT_ERROR_CONTAINS(validate_mesh(degenerate, "in-memory"), "in-memory: ", "degenerate triangle");

  Mesh missing_uv = testing::planted_grid(3);
  missing_uv.uvs.pop_back();
  EXPECT_ERROR_CONTAINS(validate_mesh(missing_uv, "in-memory"), "in-memory: ", "counts mismatch");

  Mesh bad_set = testing::planted_grid(3);
  bad_set.vertex_sets["rim"] = {0, 1, 9};
  EXPECT_ERROR_CONTAINS(validate_mesh(bad_set, "in-memory"), "in-memory: ", "set index 9 out of range");

  Mesh repeated_in_set = testing::planted_grid(3);
  repeated_in_set.vertex_sets["rim"] = {0, 1, 0};
  EXPECT_ERROR_CONTAINS(validate_mesh(repeated_in_set, "in-memory"), "in-memory: ", "lists vertex 0 twice");

  Mesh two_word_units = testing::planted_grid(3);
  two_word_units.units = "centi metres";
  EXPECT_ERROR_CONTAINS(validate_mesh(two_word_units, "in-memory"), "in-memory: ", "not one word");
}

TEST(MeshFormat, SaveRefusesAnInvalidMeshAndKeepsTheOldFile) {
  const fs::path path = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "mesh_format" / "kept.mesh";
  const Mesh good = testing::planted_grid(3);
  save_mesh(good, path);
  Mesh bad = good;
  bad.triangles[0][0] = 100;
  EXPECT_THROW(save_mesh(bad, path), Error);
  expect_same_mesh(good, load_mesh(path));
}

TEST(MeshFormat, LoadingAMissingFileNamesIt) {
  ASSERT_ERROR_CONTAINS(load_mesh("/nonexistent/dir/face.mesh"), "/nonexistent/dir/face.mesh");
}

TEST(PrototypeMeshPath, DefaultsToTheSourceTreeAndHonoursTheDataDirOverride) {
  ::unsetenv("LIKENESS_DATA_DIR");
  const fs::path source_tree = prototype_mesh_path();
  EXPECT_EQ(source_tree, fs::path(LIKENESS_SOURCE_DIR) / "avatar/prototype/canonical_face.mesh");
  EXPECT_TRUE(fs::is_regular_file(source_tree));

  ::setenv("LIKENESS_DATA_DIR", "/opt/likeness/share", 1);
  EXPECT_EQ(prototype_mesh_path(), fs::path("/opt/likeness/share/canonical_face.mesh"));
  ::setenv("LIKENESS_DATA_DIR", "", 1);  // set but empty counts as unset
  EXPECT_EQ(prototype_mesh_path(), source_tree);
  ::unsetenv("LIKENESS_DATA_DIR");
}

}  // namespace
}  // namespace likeness::mesh
