#pragma once
// Basis vector fields psi_k on a mesh's vertices (paper, equation 1), plus blend shapes (blink),
// in a versioned text format:
//   likeness-basis 1
//   vertices V
//   modes N
//   blendshapes B
//   field NAME            N + B times, modes first; each followed by V lines "dx dy dz"
// Units are those of the mesh it belongs to. Loading validates everything and throws
// likeness::Error naming the file, the line and the cause.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace likeness::motion {

struct Basis {
  uint32_t vertex_count = 0;
  uint32_t mode_count = 0;
  uint32_t blend_shape_count = 0;
  std::vector<std::string> names;  // one per field
  std::vector<float> fields_xyz;   // field-major: [field][vertex][xyz]

  uint32_t field_count() const { return mode_count + blend_shape_count; }
};

Basis parse_basis(const std::string& text, const std::string& source_name);
Basis load_basis(const std::filesystem::path& path);
std::string format_basis(const Basis& basis);
void save_basis(const Basis& basis, const std::filesystem::path& path);  // atomic

}  // namespace likeness::motion
