#pragma once
// The engraved surface for the people who make the block: PLY and OBJ meshes (mm, block frame,
// with the avatar's texture coordinates) and a point cloud for a sub-surface laser engraver (XYZ
// text, points spread over the triangles at a given spacing). Every file states the block's size,
// the face's placement and the surface hash in its header comments. All written atomically.
#include <filesystem>

#include "calib/surface.h"

namespace likeness::calib {

void export_ply(const Surface& surface, const std::filesystem::path& path);
void export_obj(const Surface& surface, const std::filesystem::path& path);
// Returns the number of points written. Throws likeness::Error for spacing outside 0.02-10 mm.
size_t export_point_cloud(const Surface& surface, double spacing_mm, const std::filesystem::path& path);

}  // namespace likeness::calib
