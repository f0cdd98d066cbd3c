#version 460
// Composite, background part: the photograph sampled at the output's resolution through the same
// framing as the face camera, so the output size is independent of the photo's. Rendered once
// per output size and cached (engine/composite_pass.h); the face goes over it each frame.
#extension GL_GOOGLE_include_directive : require
#include "shared/avatar_params.h"

layout(push_constant) uniform Push { CompositeParams params; };
layout(set = 0, binding = 0) uniform sampler2D photo;

layout(location = 0) in vec2 ndc;
layout(location = 0) out vec4 color;

void main() {
  const vec2 uv = ndc * params.uv_from_ndc.xy + params.uv_from_ndc.zw;
  const bool inside_photo = all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)));
  color = vec4(inside_photo ? texture(photo, uv).rgb : params.border.rgb, 1.0);
}
