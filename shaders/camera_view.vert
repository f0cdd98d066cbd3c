#version 460
// The simulated camera's view (engine/camera_view_pass.h): places each triangle corner at its
// pixel in the projector (mode 0, the shadow map) or the camera (mode 1). The corners were
// refracted exactly on the CPU; w = 1, so attributes interpolate linearly in the target image,
// the rule of the CPU rasteriser (calib/surface_view.cpp).
layout(location = 0) in vec3 in_camera;     // camera x, y (pixel centres at integers), distance
layout(location = 1) in vec3 in_projector;  // projector x, y, distance
layout(location = 2) in vec2 in_shade_ok;   // shade, projector sees the corner (1/0)
layout(location = 3) in vec3 in_point;
layout(location = 4) in vec3 in_uv_triangle;
layout(location = 5) in float in_projector_w;  // depth along the projector's axis

layout(push_constant) uniform Push {
  vec2 target_size;
  vec2 projector_size;
  float depth_scale;       // 1 / (largest distance): depth in [0, 1)
  float shadow_tolerance;
  uint mode;               // 0: projector shadow map, 1: camera view
} pc;

// Projector pixel as homogeneous (x w, y w, w): linear in the camera image like the surface point
// itself, so the fragment's division is the pinhole projection of the interpolated point.
layout(location = 0) noperspective out vec3 v_projector_h;
layout(location = 1) noperspective out vec2 v_shade_ok;
layout(location = 2) noperspective out vec3 v_point;
layout(location = 3) noperspective out vec2 v_uv;
layout(location = 4) flat out float v_triangle;
layout(location = 5) noperspective out float v_projector_distance;

void main() {
  const vec3 device = pc.mode == 0u ? in_projector : in_camera;
  // Pixel centre i sits at framebuffer coordinate i + 0.5.
  const vec2 ndc = (device.xy + 0.5) / pc.target_size * 2.0 - 1.0;
  gl_Position = vec4(ndc, device.z * pc.depth_scale, 1.0);
  v_projector_h = vec3(in_projector.xy * in_projector_w, in_projector_w);
  v_projector_distance = in_projector.z;
  v_shade_ok = in_shade_ok;
  v_point = in_point;
  v_uv = in_uv_triangle.xy;
  v_triangle = in_uv_triangle.z;
}
