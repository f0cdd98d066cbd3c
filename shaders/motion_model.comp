#version 460
// Equation 1 of the paper, x_t(u) = x(u) + sum_k alpha_k,t psi_k(u), with blend-shape terms
// appended as further fields. One invocation per vertex; writes the vertex buffer the face pass
// draws, so deformed positions never go through the CPU.
#extension GL_GOOGLE_include_directive : require
#include "shared/motion_params.h"

layout(local_size_x = LIKENESS_MOTION_WORKGROUP_SIZE) in;

layout(push_constant) uniform Push { MotionParams params; };

// Tightly packed xyz floats: vec3 arrays would be padded to 16 bytes in std430.
layout(std430, set = 0, binding = 0) readonly buffer BasePositions { float base_xyz[]; };
layout(std430, set = 0, binding = 1) readonly buffer Fields { float field_xyz[]; };  // [field][vertex][3]
layout(std430, set = 0, binding = 2) writeonly buffer Deformed { vec4 deformed[]; };

void main() {
  const uint v = gl_GlobalInvocationID.x;
  if (v >= params.vertex_count) return;
  const uint i = 3u * v;
  vec3 p = vec3(base_xyz[i], base_xyz[i + 1u], base_xyz[i + 2u]);
  const uint stride = 3u * params.vertex_count;
  for (uint f = 0u; f < params.field_count; ++f) {
    const float w = params.weights[f >> 2u][f & 3u];
    const uint j = f * stride + i;
    p += w * vec3(field_xyz[j], field_xyz[j + 1u], field_xyz[j + 2u]);
  }
  deformed[v] = vec4(p, 1.0);
}
