// Push constants of the avatar's passes besides the face (engine/avatar_renderer.h).
#ifndef LIKENESS_SHADERS_AVATAR_PARAMS_H
#define LIKENESS_SHADERS_AVATAR_PARAMS_H
#include "shared/glsl_cpp.h"

LIKENESS_GPU_NAMESPACE_BEGIN
// Eyeball pass: the unit sphere (its pole +z looking at the camera) to clip space; the model
// part is translate(centre) * gaze rotation * scale(radius).
struct EyeballParams {
  mat4 clip_from_eye;
};

// Mouth-interior pass: the same camera as the face.
struct MouthParams {
  mat4 clip_from_model;
};

// Composite, background part: the photo at the output's resolution.
struct CompositeParams {
  vec4 uv_from_ndc;  // photo uv = ndc.xy * uv_from_ndc.xy + uv_from_ndc.zw (v from the top)
  vec4 border;       // colour where the output shows no photo (letterbox bars, no photo)
};
LIKENESS_GPU_NAMESPACE_END

#endif
