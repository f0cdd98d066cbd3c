#version 460
layout(location = 0) in vec4 in_color;
layout(location = 0) out vec4 color;

void main() { color = vec4(in_color.rgb, 1.0); }
