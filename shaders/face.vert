#version 460
// Face pass: the deformed positions come straight from the motion-model compute output.
#extension GL_GOOGLE_include_directive : require
#include "shared/face_params.h"

layout(push_constant) uniform Push { FaceParams params; };

layout(location = 0) in vec4 position;  // compute output, w = 1
layout(location = 1) in vec2 uv;

layout(location = 0) out vec2 out_uv;
layout(location = 1) out vec3 out_model_position;

void main() {
  out_uv = uv;
  out_model_position = position.xyz;
  gl_Position = params.clip_from_model * vec4(position.xyz, 1.0);
}
