#pragma once
// The project's triangle-mesh file format and its in-memory form.
//
// File format (text, UTF-8, one record per line, '#' starts a comment line):
//   likeness-mesh 1                 magic and version
//   units cm                        length unit of the positions (free text, one word)
//   vertices N
//   triangles M
//   v x y z u v                     N lines: position, texture coordinate (v runs from the top)
//   f a b c                         M lines: zero-based vertex indices, counter-clockwise seen
//                                   from the front (+z)
//   set NAME K i0 i1 ... iK-1       optional named vertex sets (lips, eyes, jaw, silhouette, ...)
// Loading validates everything (counts, finiteness, index range, degenerate triangles, duplicate
// set names, a vertex listed twice in a set) and throws likeness::Error naming the file, the line
// and the cause. Records come in the order above; blank lines are ignored.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace likeness::mesh {

struct Mesh {
  std::string units = "cm";
  std::vector<glm::vec3> positions;
  std::vector<glm::vec2> uvs;  // one per vertex
  std::vector<std::array<uint32_t, 3>> triangles;
  std::map<std::string, std::vector<uint32_t>> vertex_sets;

  size_t vertex_count() const { return positions.size(); }
};

Mesh load_mesh(const std::filesystem::path& path);
Mesh parse_mesh(const std::string& text, const std::string& source_name);
void save_mesh(const Mesh& mesh, const std::filesystem::path& path);  // atomic
std::string format_mesh(const Mesh& mesh);

// Throws likeness::Error (prefixed by `source_name`) if the mesh is inconsistent.
void validate_mesh(const Mesh& mesh, const std::string& source_name);

// The committed prototype face (MediaPipe canonical face mesh, 468 vertices; open_prototype()
// adds the named sets). `$LIKENESS_DATA_DIR/canonical_face.mesh` when that environment variable
// is set and not empty (installed builds), else the source tree's
// LIKENESS_SOURCE_DIR/avatar/prototype/canonical_face.mesh (development builds and tests).
std::filesystem::path prototype_mesh_path();

}  // namespace likeness::mesh
