#include "kiosk/app/prototype_avatar.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/common.hpp>

#include "avatar/common/error.h"
#include "avatar/mesh/mesh_ops.h"

namespace likeness::app {

namespace {

const std::vector<uint32_t>& named_set(const mesh::Mesh& m, const std::string& name) {
  const auto it = m.vertex_sets.find(name);
  if (it == m.vertex_sets.end() || it->second.empty())
    throw Error("the face mesh has no vertex set \"" + name + "\" (is it an opened prototype?)");
  return it->second;
}

// A contour's points sorted by x, to read off the lip line's y and z at any x.
struct LipLine {
  std::vector<glm::vec3> points;
  glm::vec3 at(float x) const {
    if (x <= points.front().x) return points.front();
    for (size_t i = 1; i < points.size(); ++i)
      if (x <= points[i].x) {
        const float t = (x - points[i - 1].x) / std::max(points[i].x - points[i - 1].x, 1e-6f);
        return glm::mix(points[i - 1], points[i], t);
      }
    return points.back();
  }
};

// The inner-lip loop runs upper lip corner to corner, then lower lip back: split at the corners
// (the extreme x) into the upper and lower lines.
void lip_lines(const mesh::Mesh& m, LipLine& upper, LipLine& lower) {
  const auto& loop = named_set(m, "inner_lips");
  float mid_y = 0.0f;
  for (uint32_t v : loop) mid_y += m.positions[v].y;
  mid_y /= float(loop.size());
  for (uint32_t v : loop) {
    const glm::vec3 p = m.positions[v];
    (p.y >= mid_y ? upper : lower).points.push_back(p);
  }
  // The corners belong to both lines.
  const auto by_x = [](const glm::vec3& a, const glm::vec3& b) { return a.x < b.x; };
  const auto [lo, hi] = std::minmax_element(loop.begin(), loop.end(), [&](uint32_t a, uint32_t b) {
    return m.positions[a].x < m.positions[b].x;
  });
  for (LipLine* line : {&upper, &lower}) {
    line->points.push_back(m.positions[*lo]);
    line->points.push_back(m.positions[*hi]);
    std::sort(line->points.begin(), line->points.end(), by_x);
  }
}

void add_quad(engine::MouthGeometry& g, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  g.indices.insert(g.indices.end(), {a, b, c, b, d, c});
}

// A grid strip: `columns` + 1 vertices across and `rows` + 1 down, made by `vertex(i, j)`.
template <typename Make>
void add_grid(engine::MouthGeometry& g, uint32_t columns, uint32_t rows, Make vertex) {
  const auto first = static_cast<uint32_t>(g.vertices.size());
  for (uint32_t j = 0; j <= rows; ++j)
    for (uint32_t i = 0; i <= columns; ++i) g.vertices.push_back(vertex(float(i) / float(columns), float(j) / float(rows)));
  for (uint32_t j = 0; j < rows; ++j)
    for (uint32_t i = 0; i < columns; ++i) {
      const uint32_t a = first + j * (columns + 1) + i;
      add_quad(g, a, a + 1, a + columns + 1, a + columns + 2);
    }
}

}  // namespace

RgbaImage make_eye_texture(uint32_t size, const glm::vec3& iris) {
  RgbaImage image;
  image.width = image.height = size;
  image.pixels.resize(size_t(size) * size * 4);
  const glm::vec3 sclera(0.92f, 0.90f, 0.86f), pupil(0.03f, 0.03f, 0.04f);
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x) {
      // Radius on the sphere's front disc: 1 at the rim (eyeball_pass.h).
      const float dx = (float(x) + 0.5f) / float(size) * 2.0f - 1.0f, dy = (float(y) + 0.5f) / float(size) * 2.0f - 1.0f;
      const float r = std::sqrt(dx * dx + dy * dy);
      glm::vec3 c = sclera * (1.0f - 0.25f * glm::smoothstep(0.6f, 1.0f, r));  // shadowed toward the rim
      if (r < 0.42f) c = iris * (1.0f - 0.45f * glm::smoothstep(0.3f, 0.42f, r));  // darker limbus
      if (r < 0.17f) c = pupil;
      uint8_t* p = &image.pixels[(size_t(y) * size + x) * 4];
      for (int k = 0; k < 3; ++k) p[k] = static_cast<uint8_t>(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
      p[3] = 255;
    }
  return image;
}

std::vector<EyeballAsset> prototype_eyes(const mesh::Mesh& opened) {
  std::vector<EyeballAsset> eyes;
  for (const char* name : {"right_eye", "left_eye"}) {
    const auto& lids = named_set(opened, name);
    glm::vec3 lo = opened.positions[lids[0]], hi = lo, sum(0.0f);
    for (uint32_t v : lids) {
      lo = glm::min(lo, opened.positions[v]);
      hi = glm::max(hi, opened.positions[v]);
      sum += opened.positions[v];
    }
    const glm::vec3 centroid = sum / float(lids.size());
    // Wide enough that its disc fills the opening corner to corner; its front pole just behind
    // the deepest lid vertex, so the face in front hides all of it but what the opening shows.
    const float radius = 0.55f * (hi.x - lo.x);
    EyeballAsset eye;
    eye.radius = radius;
    eye.centre = {centroid.x, centroid.y, lo.z - 0.05f * radius - radius};
    eye.texture = make_eye_texture(256, {0.30f, 0.45f, 0.62f});
    eyes.push_back(std::move(eye));
  }
  return eyes;
}

engine::MouthGeometry prototype_mouth(const mesh::Mesh& opened) {
  LipLine upper, lower;
  lip_lines(opened, upper, lower);
  const float x0 = upper.points.front().x, x1 = upper.points.back().x, width = x1 - x0;
  const float cx = 0.5f * (x0 + x1);
  const float top = upper.at(cx).y, bottom = lower.at(cx).y;
  float z_min = upper.points.front().z;
  for (const auto* line : {&upper, &lower})
    for (const auto& p : line->points) z_min = std::min(z_min, p.z);
  const uint32_t jaw = kPrototypeLowerLipCentre;
  engine::MouthGeometry g;

  // Cavity: a dark sheet well behind the lips, wider than the mouth, from above the upper lip to
  // well below the lower one. Rows above the upper inner lip stay with the head, rows below the
  // lower inner lip go with the jaw, and those between stretch, so the cavity fills any opening.
  const float cavity_top = top + 0.35f * width, cavity_bottom = bottom - 0.35f * width;
  add_grid(g, 8, 12, [&](float u, float v) {
    engine::MouthVertex m;
    const float y = glm::mix(cavity_top, cavity_bottom, v);
    m.position = {glm::mix(cx - 0.6f * width, cx + 0.6f * width, u), y, z_min - 0.2f * width};
    m.anchor = jaw;
    m.weight = std::clamp((top - y) / std::max(top - bottom, 1e-3f), 0.0f, 1.0f);
    const float edge = std::max(std::abs(2.0f * u - 1.0f), std::abs(2.0f * v - 1.0f));
    m.color = glm::vec4(glm::mix(glm::vec3(0.10f, 0.02f, 0.03f), glm::vec3(0.28f, 0.07f, 0.08f), edge), 1.0f);
    return m;
  });

  // Teeth: strips that follow the inner lip line across the middle of the mouth, a little behind
  // it, their edges a little inside the opening. The upper ones stay with the head, the lower
  // ones move with the jaw anchor.
  const float teeth_half = 0.32f * width, depth = 0.07f * width;
  const float show_upper = 0.08f * width, show_lower = 0.07f * width, root = 0.25f * width;
  add_grid(g, 16, 2, [&](float u, float v) {
    const float x = cx + (2.0f * u - 1.0f) * teeth_half;
    const glm::vec3 lip = upper.at(x);
    engine::MouthVertex m;
    m.position = {x, glm::mix(lip.y - show_upper, lip.y + root, v), lip.z - depth};
    m.color = glm::vec4(glm::mix(glm::vec3(0.93f, 0.91f, 0.84f), glm::vec3(0.70f, 0.66f, 0.60f), v), 1.0f);
    return m;
  });
  add_grid(g, 16, 2, [&](float u, float v) {
    const float x = cx + (2.0f * u - 1.0f) * teeth_half;
    const glm::vec3 lip = lower.at(x);
    engine::MouthVertex m;
    m.position = {x, glm::mix(lip.y + show_lower, lip.y - root, v), lip.z - depth};
    m.anchor = jaw;
    m.weight = 1.0f;
    m.color = glm::vec4(glm::mix(glm::vec3(0.88f, 0.86f, 0.79f), glm::vec3(0.62f, 0.58f, 0.52f), v), 1.0f);
    return m;
  });
  return g;
}

AvatarAssets make_prototype_avatar(const std::optional<motion::Basis>& basis, RgbaImage face_texture,
                                   RgbaImage background, float photo_margin) {
  AvatarAssets assets;
  assets.mesh = mesh::open_prototype(mesh::load_mesh(mesh::prototype_mesh_path()));
  assets.basis = basis;
  assets.face_texture = std::move(face_texture);
  assets.eyes = prototype_eyes(assets.mesh);
  assets.mouth = prototype_mouth(assets.mesh);
  glm::vec3 lo = assets.mesh.positions[0], hi = lo;
  for (const auto& p : assets.mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const float grow = photo_margin * std::max(hi.x - lo.x, hi.y - lo.y);
  glm::vec2 photo_lo = glm::vec2(lo) - grow, photo_hi = glm::vec2(hi) + grow;
  if (!background.empty()) {
    // Widen the short side so the photo keeps its aspect ratio (pixels stay square).
    const glm::vec2 centre = 0.5f * (photo_lo + photo_hi), size = photo_hi - photo_lo;
    const float aspect = float(background.width) / float(background.height);
    const glm::vec2 half = 0.5f * (size.x / size.y < aspect ? glm::vec2(size.y * aspect, size.y)
                                                              : glm::vec2(size.x, size.x / aspect));
    photo_lo = centre - half, photo_hi = centre + half;
  }
  assets.background = std::move(background);
  assets.background_lo = photo_lo;
  assets.background_hi = photo_hi;
  return assets;
}

}  // namespace likeness::app
