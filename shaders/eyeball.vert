#version 460
// Eyeball pass: a unit UV sphere, placed and turned by the gaze on the CPU (one matrix per eye).
#extension GL_GOOGLE_include_directive : require
#include "shared/avatar_params.h"

layout(push_constant) uniform Push { EyeballParams params; };

layout(location = 0) in vec3 position;  // on the unit sphere, eye space
layout(location = 1) in vec2 uv;        // front-view projection of the sphere (see eyeball_pass.h)

layout(location = 0) out vec2 out_uv;

void main() {
  out_uv = uv;
  gl_Position = params.clip_from_eye * vec4(position, 1.0);
}
