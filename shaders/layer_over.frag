#version 460
// The face layer (premultiplied by MSAA coverage) for fixed-function "over" blending onto the
// output, which already holds the photo (copied from the cached background).
layout(set = 0, binding = 1) uniform sampler2D face_layer;  // same size as the output

layout(location = 0) out vec4 color;

void main() { color = texelFetch(face_layer, ivec2(gl_FragCoord.xy), 0); }
