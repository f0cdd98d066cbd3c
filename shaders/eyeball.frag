#version 460
// Unlit: the eye texture comes from the photograph, whose lighting is already in it.
layout(set = 0, binding = 0) uniform sampler2D eye_texture;

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;

void main() { color = vec4(texture(eye_texture, uv).rgb, 1.0); }
