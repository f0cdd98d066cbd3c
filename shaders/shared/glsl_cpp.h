// Lets one header declare a struct for both GLSL and C++: in C++ the GLSL types map onto GLM
// (whose vec4/mat4 match std430/std140 layout), in GLSL the namespace lines vanish.
#ifndef LIKENESS_SHADERS_GLSL_CPP_H
#define LIKENESS_SHADERS_GLSL_CPP_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#define LIKENESS_GPU_NAMESPACE_BEGIN namespace likeness::gpu { \
  using uint = std::uint32_t; using vec4 = glm::vec4; using mat4 = glm::mat4;
#define LIKENESS_GPU_NAMESPACE_END }
#else
#define LIKENESS_GPU_NAMESPACE_BEGIN
#define LIKENESS_GPU_NAMESPACE_END
#endif

#endif
