#version 460
// Mouth-interior pass. Each vertex is carried by one vertex of the deformed face: it moves by
// weight * (deformed[anchor] - base[anchor]), read straight from the motion-model compute
// output, so the lower teeth follow the jaw with no CPU round trip (weight 0: fixed to the head).
#extension GL_GOOGLE_include_directive : require
#include "shared/avatar_params.h"

layout(push_constant) uniform Push { MouthParams params; };
layout(std430, set = 0, binding = 0) readonly buffer Deformed { vec4 deformed[]; };

layout(location = 0) in vec4 rest_and_weight;  // xyz rest position (model space), w weight
layout(location = 1) in vec3 anchor_base;      // the anchor's undeformed position
layout(location = 2) in uint anchor;           // face vertex index
layout(location = 3) in vec4 in_color;

layout(location = 0) out vec4 out_color;

void main() {
  const vec3 p = rest_and_weight.xyz + rest_and_weight.w * (deformed[anchor].xyz - anchor_base);
  out_color = in_color;
  gl_Position = params.clip_from_model * vec4(p, 1.0);
}
