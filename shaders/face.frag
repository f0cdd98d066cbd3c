#version 460
// Unlit by default: the texture is the photograph, whose lighting is already in it. Previews of
// the bare prototype mix in Lambert shading from the surface's own derivatives (no normal
// buffer needed, and it follows the deformation for free).
#extension GL_GOOGLE_include_directive : require
#include "shared/face_params.h"

layout(push_constant) uniform Push { FaceParams params; };
layout(set = 0, binding = 0) uniform sampler2D albedo;

layout(location = 0) in vec2 uv;
layout(location = 1) in vec3 model_position;
layout(location = 0) out vec4 color;

void main() {
  vec3 rgb = texture(albedo, uv).rgb;
  if (params.light.w > 0.0) {
    vec3 n = normalize(cross(dFdx(model_position), dFdy(model_position)));
    if (n.z < 0.0) n = -n;  // face the viewer whichever way the screen-space derivatives run
    const float lambert = max(dot(n, normalize(params.light.xyz)), 0.0);
    rgb *= mix(1.0, 0.25 + 0.75 * lambert, params.light.w);
  }
  color = vec4(rgb, 1.0);
}
