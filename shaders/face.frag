#version 460
// Unlit: the texture is the photograph, whose lighting is already in it.
layout(set = 0, binding = 0) uniform sampler2D albedo;

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;

void main() { color = vec4(texture(albedo, uv).rgb, 1.0); }
