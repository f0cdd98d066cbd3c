#version 460
// The avatar in face space, for the projector's warp pass. The warp map stores, per projector
// pixel, the texture coordinate of the engraved (rest) surface its light lands on, so face space
// must answer: what does the animated face show at the rest surface's point uv? A deformed
// vertex is drawn where it now lies over the rest surface, seen along the face's view axis
// (model z): at its own uv moved by the rest surface's uv Jacobian times its displacement in
// model x, y (first order, exact for the rest pose). The colour comes from its own uv (face.frag),
// and the depth from the face pass's camera, so the front-most layer wins where lips fold.
#extension GL_GOOGLE_include_directive : require
#include "shared/face_params.h"

layout(push_constant) uniform Push { FaceParams params; };

layout(location = 0) in vec4 position;  // deformed, compute output
layout(location = 1) in vec2 uv;
layout(location = 2) in vec2 rest_xy;   // the rest surface's model x, y at this vertex
layout(location = 3) in vec4 duv_dxy;   // d(u, v)/dx in xy, d(u, v)/dy in zw

layout(location = 0) out vec2 out_uv;
layout(location = 1) out vec3 out_model_position;

void main() {
  out_uv = uv;
  out_model_position = position.xyz;
  const vec2 d = position.xy - rest_xy;
  const vec2 lands = uv + duv_dxy.xy * d.x + duv_dxy.zw * d.y;
  const float depth = (params.clip_from_model * vec4(position.xyz, 1.0)).z;
  // Face space spans uv [0, 1]^2, v from the top: Vulkan clip y runs down the image.
  gl_Position = vec4(lands * 2.0 - 1.0, clamp(depth, 0.0, 1.0), 1.0);
}
