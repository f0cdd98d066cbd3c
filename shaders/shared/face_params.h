// Push constants of the face pass.
#ifndef LIKENESS_SHADERS_FACE_PARAMS_H
#define LIKENESS_SHADERS_FACE_PARAMS_H
#include "shared/glsl_cpp.h"

LIKENESS_GPU_NAMESPACE_BEGIN
struct FaceParams {
  mat4 clip_from_model;  // projection * view, Vulkan clip space (y down, depth 0..1)
  // xyz: direction towards the light in model space; w: how much shading to mix in (0 = unlit,
  // the photo's own lighting; 1 = Lambert, for previews of the bare prototype).
  vec4 light;
};
LIKENESS_GPU_NAMESPACE_END

#endif
