#pragma once
// The engraved surface: a triangle mesh in millimetres in the block's frame, with the avatar's
// texture coordinates. Made from any likeness mesh file (the prototype face today, the fitted
// avatar's mesh later), scaled to mm and placed in the block; its hash names the geometry
// so a calibration made for one surface is refused for another.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "calib/geometry.h"
#include "avatar/mesh/mesh.h"

namespace likeness::calib {

// How the face sits in the block. Defaults: the face centred in x and y, its front-most point
// `front_margin_mm` behind the front face, and `side_margin_mm` of glass around it.
struct Placement {
  double front_margin_mm = 10.0;
  double side_margin_mm = 20.0;
};

struct Surface {
  std::string source;                       // file it came from
  std::vector<Vec3> positions;              // mm, block frame
  std::vector<Vec2> uvs;                    // avatar texture coordinates, v from the top
  std::vector<std::array<uint32_t, 3>> triangles;
  Vec3 block_size = Vec3::Zero();           // mm, x y z; the block spans z in [-block_size.z, 0]
  Vec3 face_offset = Vec3::Zero();          // mm added to the mesh (after scaling) to place it
  double mesh_to_mm = 1.0;
  std::string hash;                         // 16 hex digits of the geometry (positions, uvs, faces)

  size_t vertex_count() const { return positions.size(); }
};

// Converts the mesh's unit ("cm", "mm" or "m") to mm and places it; throws likeness::Error for
// another unit or an empty mesh.
Surface make_surface(const mesh::Mesh& mesh, const std::string& source, const Placement& placement = {});
Surface load_surface(const std::filesystem::path& mesh_path, const Placement& placement = {});

// FNV-1a 64 over the geometry as it sits in the block, as 16 hex digits.
std::string surface_hash(const Surface& surface);

}  // namespace likeness::calib
