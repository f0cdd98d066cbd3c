#version 460
// Post-process anti-aliasing after the composite (engine/fxaa_pass.h), after the published FXAA
// idea (T. Lottes, 2009): find pixels on a luma edge, walk along the edge both ways to its ends,
// and blend across it by how far the pixel lies from the nearer end, so a staircase becomes a
// ramp. Pixels whose neighbourhood has little luma contrast are written back unchanged (flat
// regions and the photo's smooth texture stay exact). The source is a copy of the output around
// the face's rectangle; reads are clamped to that copy (`valid`), the rest of it is never written.
layout(push_constant) uniform Push {
  vec4 valid;  // texel rectangle of the copy: min x, min y, max x, max y (inclusive)
  vec2 inv_size;  // 1 / source size
} push;
layout(set = 0, binding = 0) uniform sampler2D source;

layout(location = 0) out vec4 color;

// Below this local contrast (absolute, and relative to the brightest neighbour) nothing is done.
const float kEdgeMin = 1.0 / 24.0;
const float kEdgeRelative = 1.0 / 8.0;
const int kSearchSteps = 8;  // texels walked along the edge each way (the copy has a margin for it)
const float kSubpixel = 0.75;  // how much single-pixel detail is softened

float luma(vec3 rgb) { return dot(rgb, vec3(0.299, 0.587, 0.114)); }

vec4 fetch(ivec2 p) { return texelFetch(source, clamp(p, ivec2(push.valid.xy), ivec2(push.valid.zw)), 0); }
float luma_at(ivec2 p) { return luma(fetch(p).rgb); }
// Bilinear read at a texel-space position (centre of texel i at i + 0.5), clamped to the copy.
vec4 sample_at(vec2 texel) {
  return textureLod(source, clamp(texel, push.valid.xy + 0.5, push.valid.zw + 0.5) * push.inv_size, 0.0);
}

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const vec4 centre = fetch(p);
  const float m = luma(centre.rgb);
  const float n = luma_at(p + ivec2(0, -1)), s = luma_at(p + ivec2(0, 1));
  const float w = luma_at(p + ivec2(-1, 0)), e = luma_at(p + ivec2(1, 0));
  const float hi = max(m, max(max(n, s), max(w, e))), lo = min(m, min(min(n, s), min(w, e)));
  const float range = hi - lo;
  if (range < max(kEdgeMin, hi * kEdgeRelative)) {
    color = centre;
    return;
  }
  const float nw = luma_at(p + ivec2(-1, -1)), ne = luma_at(p + ivec2(1, -1));
  const float sw = luma_at(p + ivec2(-1, 1)), se = luma_at(p + ivec2(1, 1));

  // Which way the edge runs: compare the second differences across rows and across columns.
  const float across_rows = abs(nw - 2.0 * w + sw) + 2.0 * abs(n - 2.0 * m + s) + abs(ne - 2.0 * e + se);
  const float across_cols = abs(nw - 2.0 * n + ne) + 2.0 * abs(w - 2.0 * m + e) + abs(sw - 2.0 * s + se);
  const bool horizontal = across_cols >= across_rows;  // the edge runs along x: blend in y

  // The side of the edge with the larger step; the walk runs half a texel towards it.
  const float l_neg = horizontal ? n : w, l_pos = horizontal ? s : e;
  const float grad_neg = abs(l_neg - m), grad_pos = abs(l_pos - m);
  const bool towards_pos = grad_pos >= grad_neg;
  const float side_luma = towards_pos ? l_pos : l_neg;
  const float gradient_threshold = 0.25 * max(grad_neg, grad_pos);
  const float edge_luma = 0.5 * (m + side_luma);  // the luma on the edge itself

  const vec2 across = horizontal ? vec2(0.0, 1.0) : vec2(1.0, 0.0);
  const vec2 along = horizontal ? vec2(1.0, 0.0) : vec2(0.0, 1.0);
  const vec2 start = vec2(p) + 0.5 + across * (towards_pos ? 0.5 : -0.5);

  // Walk both ways until the luma on the edge line departs from edge_luma (the edge ends).
  float dist_neg = float(kSearchSteps), dist_pos = float(kSearchSteps);
  float end_neg = edge_luma, end_pos = edge_luma;
  bool done_neg = false, done_pos = false;
  for (int i = 1; i <= kSearchSteps; ++i) {
    if (!done_neg) {
      end_neg = luma(sample_at(start - along * float(i)).rgb);
      if (abs(end_neg - edge_luma) >= gradient_threshold) {
        done_neg = true;
        dist_neg = float(i);
      }
    }
    if (!done_pos) {
      end_pos = luma(sample_at(start + along * float(i)).rgb);
      if (abs(end_pos - edge_luma) >= gradient_threshold) {
        done_pos = true;
        dist_pos = float(i);
      }
    }
    if (done_neg && done_pos) break;
  }
  // Blend only when the nearer end bends away from this pixel's side (the staircase step's far
  // half), by how close the pixel is to that end: 0.5 at the end, 0 mid-span.
  const bool neg_nearer = dist_neg < dist_pos;
  const float end_luma = neg_nearer ? end_neg : end_pos;
  const bool centre_below = m < edge_luma;
  const bool bends = (end_luma - edge_luma < 0.0) != centre_below;
  const float nearest = min(dist_neg, dist_pos);
  float offset = bends ? 0.5 - nearest / (dist_neg + dist_pos) : 0.0;

  // Sub-pixel term: a pixel unlike its whole neighbourhood (a one-pixel feature) is softened too.
  const float average = (2.0 * (n + s + w + e) + nw + ne + sw + se) / 12.0;
  const float sub = clamp(abs(average - m) / range, 0.0, 1.0);
  const float sub_offset = smoothstep(0.0, 1.0, sub);
  offset = max(offset, sub_offset * sub_offset * kSubpixel);

  const vec2 texel = vec2(p) + 0.5 + across * (towards_pos ? offset : -offset);
  color = vec4(sample_at(texel).rgb, centre.a);
}
