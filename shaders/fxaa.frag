#version 460
// Post-process anti-aliasing after the composite (engine/fxaa_pass.h), after the published FXAA
// idea (T. Lottes, 2009-2011), in its cheap form without an edge walk: the luma gradient from
// four half-texel diagonal reads gives the edge's direction, and the pixel becomes the average of
// bilinear reads along that direction, so a staircase step blends with the pixels beside it
// along the edge. A CPU rasteriser pays for every tap and for loops that diverge (the edge walk
// of the full algorithm cost more than 4x MSAA on lavapipe), hence straight-line code: five point
// reads for the contrast test, eight bilinear ones more on an edge. Pixels whose neighbourhood has little luma contrast are written back unchanged
// (flat regions stay exact). The source is a copy of the output around the face's rectangle;
// reads are clamped to that copy (`valid`).
layout(push_constant) uniform Push {
  vec4 valid;     // texel rectangle of the copy: min x, min y, max x, max y (inclusive)
  vec2 inv_size;  // 1 / source size
} push;
layout(set = 0, binding = 0) uniform sampler2D source;

layout(location = 0) out vec4 color;

// Below this local contrast (absolute, and relative to the brightest tap) nothing is done.
const float kEdgeMin = 1.0 / 12.0;
const float kEdgeRelative = 1.0 / 6.0;
// The direction's length is divided by its smaller component plus this (so a near-axis edge
// reaches further along itself), and the span along the edge is capped, in texels.
const float kReduceMin = 1.0 / 128.0;
const float kReduceLuma = 1.0 / 8.0;
const float kSpan = 8.0;

float luma(vec3 rgb) { return dot(rgb, vec3(0.299, 0.587, 0.114)); }

// Bilinear read at a texel-space position (centre of texel i at i + 0.5), clamped to the copy.
vec4 sample_at(vec2 texel) {
  return textureLod(source, clamp(texel, push.valid.xy + 0.5, push.valid.zw + 0.5) * push.inv_size, 0.0);
}

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const vec4 centre = texelFetch(source, p, 0);  // p lies inside the drawn rectangle, so in the copy
  const vec2 c = vec2(p) + 0.5;
  const float m = luma(centre.rgb);
  // Contrast from the pixel and its four direct neighbours (point reads);
  // clamped to the copy, which extends past the drawn rectangle by the pass's margin.
  const ivec2 lo_texel = ivec2(push.valid.xy), hi_texel = ivec2(push.valid.zw);
  const float n = luma(texelFetch(source, clamp(p + ivec2(0, -1), lo_texel, hi_texel), 0).rgb);
  const float s = luma(texelFetch(source, clamp(p + ivec2(0, 1), lo_texel, hi_texel), 0).rgb);
  const float w = luma(texelFetch(source, clamp(p + ivec2(-1, 0), lo_texel, hi_texel), 0).rgb);
  const float e = luma(texelFetch(source, clamp(p + ivec2(1, 0), lo_texel, hi_texel), 0).rgb);
  const float hi = max(m, max(max(n, s), max(w, e)));
  const float lo = min(m, min(min(n, s), min(w, e)));
  if (hi - lo < max(kEdgeMin, hi * kEdgeRelative)) {
    color = centre;
    return;
  }
  // Each diagonal read averages a 2x2 block: the pixel and three neighbours.
  const float nw = luma(sample_at(c + vec2(-0.5, -0.5)).rgb), ne = luma(sample_at(c + vec2(0.5, -0.5)).rgb);
  const float sw = luma(sample_at(c + vec2(-0.5, 0.5)).rgb), se = luma(sample_at(c + vec2(0.5, 0.5)).rgb);
  // Perpendicular to the luma gradient: along the edge.
  vec2 dir = vec2((sw + se) - (nw + ne), (nw + sw) - (ne + se));
  const float reduce = max(0.25 * (nw + ne + sw + se) * kReduceLuma, kReduceMin);
  dir = clamp(dir / (min(abs(dir.x), abs(dir.y)) + reduce), vec2(-kSpan), vec2(kSpan));

  // Two taps close to the pixel, and two more at the span's ends for a wider blend.
  const vec3 near = 0.5 * (sample_at(c + dir * (1.0 / 3.0 - 0.5)).rgb + sample_at(c + dir * (2.0 / 3.0 - 0.5)).rgb);
  const vec3 wide = 0.5 * near + 0.25 * (sample_at(c - 0.5 * dir).rgb + sample_at(c + 0.5 * dir).rgb);
  // The wide blend crossed into another feature when it leaves the local luma range: keep near.
  const float lw = luma(wide);
  color = vec4((lw < lo || lw > hi) ? near : wide, centre.a);
}
