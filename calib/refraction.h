#pragma once
// Light between a device and a point engraved inside the glass block bends at the front face.
// Two models:
//  - apparent surface (paraxial): the point is seen where it would be without glass at its
//    apparent depth, z' = z_front + (z - z_front) / n along the face normal; a plain pinhole then
//    projects it. Exact for rays along the normal, close for small incidence angles.
//  - exact: Snell's law at the front face (Fermat's principle: the entry point minimises the
//    optical path |C - Q| + n |Q - X|), solved per point.
#include "calib/geometry.h"

namespace likeness::calib {

// The apparent position of an engraved point (paraxial model).
Vec3 apparent_point(const GlassFront& glass, const Vec3& x);

// Where the light path from a device centre `eye` (outside) to `x` (inside) crosses the front
// face. Points outside the glass are returned as they are (no refraction).
Vec3 entry_point(const GlassFront& glass, const Vec3& eye, const Vec3& x);

// Exact projection of an engraved point through the front face into a device.
bool project_through_glass(const Device& device, const GlassFront& glass, const Vec3& x, Vec2& pixel);

// Snell refraction of a unit direction entering the glass through the front face (from air).
Vec3 refract_into(const GlassFront& glass, const Vec3& direction);

// How a solve models the glass.
enum class GlassModel { Apparent, Exact, Ignore };

// Projection of a surface point by a device under a glass model (Ignore: straight pinhole).
bool project_with_model(const Device& device, const GlassFront& glass, GlassModel model, const Vec3& x,
                        Vec2& pixel);

}  // namespace likeness::calib
