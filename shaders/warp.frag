#version 460
// Warp pass: each projector pixel looks up the avatar texture coordinate its light lands on
// (the baked warp map, u v mask per pixel, rows top-down) and samples the face-space image
// there; pixels that miss the surface stay black so no light spills onto the glass.
layout(set = 0, binding = 0) uniform sampler2D face_space;
layout(std430, set = 0, binding = 1) readonly buffer WarpMap { float uvm[]; };
layout(push_constant) uniform Push { uint map_width; uint map_height; };

layout(location = 0) out vec4 color;

void main() {
  const uvec2 p = uvec2(gl_FragCoord.xy);
  const uint i = 3u * (p.y * map_width + p.x);
  if (p.x >= map_width || p.y >= map_height || uvm[i + 2u] < 0.5) {
    color = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  color = vec4(texture(face_space, vec2(uvm[i], uvm[i + 1u])).rgb, 1.0);
}
