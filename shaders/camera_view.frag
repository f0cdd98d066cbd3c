#version 460
// The simulated camera's view: per camera pixel, the projector pixel lighting it (interpolated
// from the corners' exact projections), whether the projector's light reaches it (inside the
// projector's image, and the projector's nearest surface at that pixel is this point), the
// shade, and the surface point seen.
layout(set = 0, binding = 0) uniform sampler2D shadow_map;  // projector distance, -1 off the surface

layout(push_constant) uniform Push {
  vec2 target_size;
  vec2 projector_size;
  float depth_scale;
  float shadow_tolerance;
  uint mode;
} pc;

layout(location = 0) noperspective in vec3 v_projector_h;  // (x w, y w, w)
layout(location = 1) noperspective in vec2 v_shade_ok;
layout(location = 2) noperspective in vec3 v_point;
layout(location = 3) noperspective in vec2 v_uv;
layout(location = 4) flat in float v_triangle;
layout(location = 5) noperspective in float v_projector_distance;

layout(location = 0) out vec4 lighting;  // projector x, y, shade, lit
layout(location = 1) out vec4 surface;   // point, triangle
layout(location = 2) out vec4 texture_coordinate;

void main() {
  const vec2 p = v_projector_h.xy / v_projector_h.z;
  // A corner the projector cannot see makes its whole neighbourhood unlit (1 only when all are).
  bool lit = v_shade_ok.y > 0.9999 && p.x >= -0.5 && p.y >= -0.5 && p.x < pc.projector_size.x - 0.5 &&
             p.y < pc.projector_size.y - 0.5;
  if (lit) {
    // The nearest projector pixel, rounded half up like the CPU path's std::lround here (p > -0.5).
    const ivec2 q = clamp(ivec2(floor(p + 0.5)), ivec2(0), ivec2(pc.projector_size) - 1);
    const float nearest = texelFetch(shadow_map, q, 0).r;
    lit = nearest >= 0.0 && v_projector_distance <= nearest + pc.shadow_tolerance;
  }
  lighting = lit ? vec4(p, v_shade_ok.x, 1.0) : vec4(0.0);
  surface = vec4(v_point, v_triangle);
  texture_coordinate = vec4(v_uv, 0.0, 0.0);
}
