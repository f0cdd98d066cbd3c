// Push constants of the motion-model compute pass (paper, equation 1, plus blend shapes).
#ifndef LIKENESS_SHADERS_MOTION_PARAMS_H
#define LIKENESS_SHADERS_MOTION_PARAMS_H
#include "shared/glsl_cpp.h"

// 16 motion modes + 4 blend shapes (blink and later eyelid/jaw keys), packed in vec4s because
// push-constant arrays of float would take a 16-byte stride each.
#define LIKENESS_MAX_MOTION_MODES 16
#define LIKENESS_MAX_BLEND_SHAPES 4
#define LIKENESS_MAX_MOTION_FIELDS 20
#define LIKENESS_MOTION_WORKGROUP_SIZE 64

LIKENESS_GPU_NAMESPACE_BEGIN
struct MotionParams {
  uint vertex_count;
  uint field_count;   // modes + blend shapes in use; fields are stored mode-major
  uint pad0;
  uint pad1;
  vec4 weights[LIKENESS_MAX_MOTION_FIELDS / 4];  // alpha_k then blend weights, 4 per vec4
};
LIKENESS_GPU_NAMESPACE_END

#endif
