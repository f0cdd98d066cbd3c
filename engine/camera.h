#pragma once
// Cameras for the face: a front orthographic view (the paper flattens the face to 2D over the
// photograph, so the projection is parallel), mapped to Vulkan clip space.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace likeness::engine {

// Looks down -z at the box [lo, hi] (model units), fitted to an output of `aspect` = width /
// height with `margin` (fraction of the larger side) around it. World +y is up on screen;
// larger z (toward the viewer) is nearer (depth 0).
glm::mat4 fit_front_orthographic(const glm::vec3& lo, const glm::vec3& hi, float aspect, float margin = 0.05f);

}  // namespace likeness::engine
