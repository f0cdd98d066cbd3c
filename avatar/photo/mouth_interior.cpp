#include "avatar/photo/mouth_interior.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <optional>

#include "avatar/common/error.h"

namespace likeness::photo {
namespace {

struct Grid {
  uint32_t first = 0, columns = 0, rows = 0;
};

// A (columns + 1) x (rows + 1) grid of vertices from `at(c, r)` (column and row indices; row
// r + 1 lies below row r), each with `uv(c, r)`.
template <typename At, typename Uv>
Grid add_grid(mesh::Mesh& m, uint32_t columns, uint32_t rows, At at, Uv uv) {
  Grid g{uint32_t(m.vertex_count()), columns, rows};
  for (uint32_t r = 0; r <= rows; ++r)
    for (uint32_t c = 0; c <= columns; ++c) {
      m.positions.push_back(at(c, r));
      m.uvs.push_back(uv(c, r));
    }
  for (uint32_t r = 0; r < rows; ++r)
    for (uint32_t c = 0; c < columns; ++c) {
      const uint32_t a = g.first + r * (columns + 1) + c, b = a + 1, d = a + columns + 1, e = d + 1;
      // Row r + 1 lies below row r (y decreases), column c + 1 to the right: a, d, e and a, e, b
      // run counter-clockwise seen from +z.
      m.triangles.push_back({a, d, e});
      m.triangles.push_back({a, e, b});
    }
  return g;
}

// The same with positions from `at(s, t)`, s, t in [0, 1], t down, and uv 0.
template <typename At>
Grid add_unit_grid(mesh::Mesh& m, uint32_t columns, uint32_t rows, At at) {
  return add_grid(
      m, columns, rows, [&](uint32_t c, uint32_t r) { return at(double(c) / columns, double(r) / rows); },
      [](uint32_t, uint32_t) { return glm::vec2(0.0f); });
}

std::vector<uint32_t> range(uint32_t first, uint32_t end) {
  std::vector<uint32_t> out;
  for (uint32_t v = first; v < end; ++v) out.push_back(v);
  return out;
}

// The face surface's depth at (x, y): the front-most face triangle over that point, or nothing
// where no triangle covers it (the open mouth itself).
std::optional<double> face_depth_at(const mesh::Mesh& face, double x, double y) {
  std::optional<double> depth;
  for (const auto& t : face.triangles) {
    const glm::vec3 &a = face.positions[t[0]], &b = face.positions[t[1]], &c = face.positions[t[2]];
    const double d = (double(b.y) - c.y) * (double(a.x) - c.x) + (double(c.x) - b.x) * (double(a.y) - c.y);
    if (std::abs(d) < 1e-12) continue;
    const double l1 = ((double(b.y) - c.y) * (x - c.x) + (double(c.x) - b.x) * (y - c.y)) / d;
    const double l2 = ((double(c.y) - a.y) * (x - c.x) + (double(a.x) - c.x) * (y - c.y)) / d;
    const double l3 = 1.0 - l1 - l2;
    if (l1 < 0 || l2 < 0 || l3 < 0) continue;
    const double z = l1 * a.z + l2 * b.z + l3 * c.z;
    if (!depth || z > *depth) depth = z;
  }
  return depth;
}

// Keeps every vertex at least `margin` behind the face surface in front of it: the cavity is
// wider and deeper than the lip opening, and where the cheeks and chin curve back faster than
// it does it would otherwise show through the skin as dark patches.
void keep_behind_face(mesh::Mesh& m, uint32_t first, uint32_t end, const mesh::Mesh& face, double margin) {
  for (uint32_t v = first; v < end; ++v) {
    glm::vec3& p = m.positions[v];
    if (const auto z = face_depth_at(face, p.x, p.y); z && p.z > *z - margin) p.z = float(*z - margin);
  }
}


// Front-view widths from the midline outward (central incisor, lateral incisor, canine, first
// and second premolar) and crown lengths relative to the central incisor's. Upper: human crown
// widths 8.5, 6.5, 7.5, 7, 6.5 mm, the back ones foreshortened by the arch's turn; lower: the
// small lower incisors (5, 5.5 mm), then 7, 7, 7 mm foreshortened.
struct ToothShape {
  double width, length;
};
constexpr ToothShape kUpperTeeth[] = {{1.0, 1.0}, {0.76, 0.86}, {0.80, 0.95}, {0.62, 0.80}, {0.50, 0.74}};
constexpr ToothShape kLowerTeeth[] = {{0.60, 1.0}, {0.64, 1.0}, {0.74, 0.94}, {0.62, 0.84}, {0.50, 0.78}};
constexpr size_t kTeethPerSide = std::size(kUpperTeeth);
constexpr double kGap = 0.03;     // of a tooth's width, on each side: the dark line between teeth
constexpr double kCorner = 0.14;  // of a crown's visible length: the biting edge's rounded corners
constexpr double kGumLift = 0.04;  // cm the gums stand in front of the teeth (16-bit depth: ~0.002 cm steps)

// One arch of teeth and its gums. y runs from `root` (hidden behind the lip) toward `edge` (the
// central incisors' biting edge); `margin` is the gum margin over a tooth's middle, `papilla`
// the margin between two teeth (nearer the edge). `x_of(s)` and `z_of(s)` place the arch,
// s in [0, 1] from the subject's right to left.
struct ArchPlacement {
  double root, edge, margin, papilla;
  std::function<double(double)> x_of, z_of;
};

struct ArchRange {
  uint32_t teeth_first, teeth_end, gums_first, gums_end;
};

ArchRange add_arch(mesh::Mesh& m, const ToothShape (&shapes)[kTeethPerSide], const ArchPlacement& a) {
  // Tooth boundaries along s: the right side's teeth from the back to the midline, then the left's.
  std::vector<ToothShape> order;
  for (size_t i = kTeethPerSide; i-- > 0;) order.push_back(shapes[i]);
  for (size_t i = 0; i < kTeethPerSide; ++i) order.push_back(shapes[i]);
  double total = 0.0;
  for (const ToothShape& t : order) total += t.width;
  std::vector<double> bounds{0.0};
  for (const ToothShape& t : order) bounds.push_back(bounds.back() + t.width / total);

  ArchRange range_out{};
  range_out.teeth_first = uint32_t(m.vertex_count());
  const double crown = a.edge - a.root;  // signed: negative for the upper arch (edge below root)
  for (size_t i = 0; i < order.size(); ++i) {
    const double s0 = bounds[i] + kGap * (bounds[i + 1] - bounds[i]);
    const double s1 = bounds[i + 1] - kGap * (bounds[i + 1] - bounds[i]);
    const double edge = a.root + order[i].length * crown;
    // Rows: the hidden root, the gum margin, mid-crown, the biting edge.
    const double rows_y[4] = {a.root, a.margin, 0.5 * (a.margin + edge), edge};
    const double visible = edge - a.margin;
    add_grid(
        m, 3, 3,
        [&](uint32_t c, uint32_t r) {
          const double u = double(c) / 3.0, s = s0 + u * (s1 - s0);
          double y = rows_y[r];
          if (r == 3 && (c == 0 || c == 3)) y -= kCorner * visible;  // rounded corners
          // A tooth's labial face is convex: its middle a little nearer than its sides.
          const double bulge = 0.04 * (1.0 - (2.0 * u - 1.0) * (2.0 * u - 1.0));
          return glm::vec3(float(a.x_of(s)), float(y), float(a.z_of(s) + bulge));
        },
        [&](uint32_t c, uint32_t r) {
          const double v = r == 0 ? 0.0 : (rows_y[r] - a.margin) / visible;
          return glm::vec2(float(c) / 3.0f, float(v));
        });
  }
  range_out.teeth_end = range_out.gums_first = uint32_t(m.vertex_count());
  // Gums: columns at every tooth boundary (the papillae) and tooth middle, two rows (root, margin).
  std::vector<double> columns;
  for (size_t i = 0; i < order.size(); ++i) columns.insert(columns.end(), {bounds[i], 0.5 * (bounds[i] + bounds[i + 1])});
  columns.push_back(1.0);
  add_grid(
      m, uint32_t(columns.size() - 1), 1,
      [&](uint32_t c, uint32_t r) {
        const double s = columns[c];
        const double y = r == 0 ? a.root : (c % 2 == 0 ? a.papilla : a.margin);
        return glm::vec3(float(a.x_of(s)), float(y), float(a.z_of(s) + kGumLift));
      },
      [&](uint32_t c, uint32_t r) { return glm::vec2(float(columns[c]), float(r)); });
  range_out.gums_end = uint32_t(m.vertex_count());
  return range_out;
}

}  // namespace

MouthInterior build_mouth_interior(const mesh::Mesh& face, const motion::Basis& face_basis) {
  const auto it = face.vertex_sets.find("inner_lips");
  if (it == face.vertex_sets.end() || face.vertex_count() <= kChinVertex)
    throw Error("the fitted face has no inner-lip contour");
  if (face_basis.vertex_count != face.vertex_count()) throw Error("the basis does not belong to the fitted face");
  // The inner lips' extent: corners (x), and the upper and lower inner lip middles (13, 14).
  double x_lo = 1e30, x_hi = -1e30, z_front = 1e30;
  for (uint32_t v : it->second) {
    x_lo = std::min(x_lo, double(face.positions[v].x));
    x_hi = std::max(x_hi, double(face.positions[v].x));
    z_front = std::min(z_front, double(face.positions[v].z));
  }
  const double width = x_hi - x_lo, mid = 0.5 * (x_lo + x_hi);
  if (!(width > 0)) throw Error("the fitted mouth has no width");
  const double y_upper = face.positions[13].y, y_lower = face.positions[14].y;

  MouthInterior out;
  mesh::Mesh& m = out.mesh;
  m.units = face.units;
  const double cavity_top = y_upper + 0.15 * width, cavity_bottom = y_lower - 0.8 * width;
  const Grid cavity = add_unit_grid(m, 8, 6, [&](double s, double t) {
    const double x = x_lo - 0.2 * width + s * 1.4 * width;
    const double side = std::abs(2.0 * s - 1.0);  // 0 middle, 1 sides
    return glm::vec3(float(x), float(cavity_top + t * (cavity_bottom - cavity_top)),
                     float(z_front - 1.2 + 0.7 * side * side));
  });
  const auto x_of = [=](double s) { return mid + (s - 0.5) * 0.7 * width; };
  const auto z_of = [=](double back) {
    return [=](double s) {
      const double side = std::abs(2.0 * s - 1.0);
      return z_front - back - 0.6 * side * side;
    };
  };
  // The gum margins sit just past the inner lips, so a little gum shows as the lips part.
  const ArchRange upper = add_arch(m, kUpperTeeth,
                                   {y_upper + 0.15 * width, y_upper - 0.16 * width, y_upper + 0.005 * width,
                                    y_upper - 0.03 * width, x_of, z_of(0.35)});
  const ArchRange lower = add_arch(m, kLowerTeeth,
                                   {y_lower - 0.20 * width, y_lower + 0.10 * width, y_lower - 0.01 * width,
                                    y_lower + 0.015 * width, x_of, z_of(0.50)});
  const uint32_t cavity_end = upper.teeth_first, lower_end = uint32_t(m.vertex_count());
  keep_behind_face(m, cavity.first, lower_end, face, 0.3);
  m.vertex_sets["cavity"] = range(cavity.first, cavity_end);
  m.vertex_sets["upper_teeth"] = range(upper.teeth_first, upper.teeth_end);
  m.vertex_sets["upper_gums"] = range(upper.gums_first, upper.gums_end);
  m.vertex_sets["lower_teeth"] = range(lower.teeth_first, lower.teeth_end);
  m.vertex_sets["lower_gums"] = range(lower.gums_first, lower.gums_end);

  motion::Basis& b = out.basis;
  b.vertex_count = uint32_t(m.vertex_count());
  b.mode_count = face_basis.mode_count;
  b.blend_shape_count = face_basis.blend_shape_count;
  b.names = face_basis.names;
  b.fields_xyz.assign(size_t(b.field_count()) * b.vertex_count * 3, 0.0f);
  for (uint32_t f = 0; f < face_basis.mode_count; ++f) {
    const float* chin = &face_basis.fields_xyz[(size_t(f) * face_basis.vertex_count + kChinVertex) * 3];
    for (uint32_t v = 0; v < b.vertex_count; ++v) {
      float weight = 0.0f;
      if (v >= lower.teeth_first) weight = 1.0f;  // the lower teeth and gums ride on the jaw
      else if (v < cavity_end) {            // the cavity's floor goes down with the jaw, its roof stays
        const double t = (cavity_top - double(m.positions[v].y)) / (cavity_top - cavity_bottom);
        weight = float(std::clamp(t, 0.0, 1.0));
      }
      for (int k = 0; k < 3; ++k) b.fields_xyz[(size_t(f) * b.vertex_count + v) * 3 + size_t(k)] = weight * chin[k];
    }
  }
  return out;
}

}  // namespace likeness::photo

namespace likeness::photo {
namespace {

// Linear colours. The cavity is not black: a real mouth's shadowed tongue and palate read as a
// dark red-brown, and pure black looks like a hole in the picture.
const glm::vec3 kCavity{0.045f, 0.012f, 0.010f};
const glm::vec3 kEnamel{0.92f, 0.89f, 0.82f};
const glm::vec3 kToothNeck{0.78f, 0.69f, 0.52f};  // thin enamel over dentine at the gum margin
const glm::vec3 kToothEdge{0.62f, 0.64f, 0.68f};  // the translucent biting edge, lit from behind by the dark
const glm::vec3 kGum{0.74f, 0.36f, 0.36f};
constexpr float kLightDepth = 0.7f;  // cm behind the front teeth where the light has fallen to 30%

float smooth(float lo, float hi, float x) {
  const float t = std::clamp((x - lo) / (hi - lo), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

glm::vec3 mix(const glm::vec3& a, const glm::vec3& b, float t) { return a + (b - a) * t; }

}  // namespace

std::vector<glm::vec3> mouth_interior_colours(const MouthInterior& mouth) {
  const mesh::Mesh& m = mouth.mesh;
  std::vector<glm::vec3> colours(m.vertex_count(), kCavity);
  const auto set = [&](const char* name) -> const std::vector<uint32_t>& {
    static const std::vector<uint32_t> none;
    const auto it = m.vertex_sets.find(name);
    return it == m.vertex_sets.end() ? none : it->second;
  };
  // Depth is measured from the front-most tooth: the middle of the upper arch, where the light
  // through the lips is strongest.
  float z_front = -1e30f;
  for (const char* name : {"upper_teeth", "lower_teeth"})
    for (uint32_t v : set(name)) z_front = std::max(z_front, m.positions[v].z);
  const auto light = [&](uint32_t v) {
    return 1.0f - 0.7f * std::clamp((z_front - m.positions[v].z) / kLightDepth, 0.0f, 1.0f);
  };
  for (const char* name : {"upper_teeth", "lower_teeth"})
    for (uint32_t v : set(name)) {
      const glm::vec2 uv = m.uvs[v];
      glm::vec3 c = mix(kToothNeck, kEnamel, smooth(0.0f, 0.45f, uv.y));
      c = mix(c, kToothEdge, 0.6f * smooth(0.8f, 1.0f, uv.y));
      const float across = 2.0f * uv.x - 1.0f;  // the tooth's sides turn away from the light
      colours[v] = c * (1.0f - 0.35f * across * across) * light(v);
    }
  for (const char* name : {"upper_gums", "lower_gums"})
    for (uint32_t v : set(name))  // redder and lighter at the margin, where the gum is thin and lit
      colours[v] = kGum * (0.7f + 0.3f * m.uvs[v].y) * light(v);
  return colours;
}

}  // namespace likeness::photo
