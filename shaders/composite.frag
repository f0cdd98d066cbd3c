#version 460
// Composite: the face layer (eyeballs, mouth interior and face, premultiplied by coverage after
// the MSAA resolve) over the photograph. The photo is sampled at the output's resolution through
// the same framing as the face camera, so the output size is independent of the photo's.
#extension GL_GOOGLE_include_directive : require
#include "shared/avatar_params.h"

layout(push_constant) uniform Push { CompositeParams params; };
layout(set = 0, binding = 0) uniform sampler2D photo;
layout(set = 0, binding = 1) uniform sampler2D face_layer;  // same size as the output

layout(location = 0) in vec2 ndc;
layout(location = 0) out vec4 color;

void main() {
  const vec2 uv = ndc * params.uv_from_ndc.xy + params.uv_from_ndc.zw;
  const bool inside_photo = all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)));
  vec3 rgb = inside_photo ? texture(photo, uv).rgb : params.border.rgb;
  // Only the face's rectangle of the layer was rendered this frame; the rest is undefined.
  const vec2 p = gl_FragCoord.xy;
  if (p.x >= params.layer_rect.x && p.y >= params.layer_rect.y && p.x < params.layer_rect.z &&
      p.y < params.layer_rect.w) {
    const vec4 face = texelFetch(face_layer, ivec2(p), 0);
    rgb = face.rgb + (1.0 - face.a) * rgb;
  }
  color = vec4(rgb, 1.0);
}
