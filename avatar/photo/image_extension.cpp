#include "avatar/photo/image_extension.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "avatar/common/error.h"

namespace likeness::photo {
namespace {

using Vec2 = Eigen::Vector2d;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Distance from c along unit u to the rectangle [lo, hi] (c inside).
double distance_to_border(const Vec2& c, const Vec2& u, const Vec2& lo, const Vec2& hi) {
  double t = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    if (u[axis] > 1e-12) t = std::min(t, (hi[axis] - c[axis]) / u[axis]);
    if (u[axis] < -1e-12) t = std::min(t, (lo[axis] - c[axis]) / u[axis]);
  }
  return t;
}

double smoothstep(double edge, double x) {
  const double t = std::clamp(x / edge, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Ring positions as fractions of the falloff distance D_i: dense near the face, where the
// displacement changes, and one ring at D_i where it reaches zero.
constexpr double kRings[] = {0.1, 0.25, 0.45, 0.7, 1.0};

}  // namespace

ImageExtension extend_over_image(mesh::Mesh& face, const PhotoFrame& frame, double falloff) {
  const auto it = face.vertex_sets.find("silhouette");
  if (it == face.vertex_sets.end() || it->second.size() < 8) throw Error("the fitted face has no silhouette set");
  const std::vector<uint32_t> silhouette = it->second;
  const size_t n = silhouette.size();
  ImageExtension ext;
  ext.face_vertex_count = uint32_t(face.vertex_count());

  std::vector<Vec2> s(n);
  Vec2 c = Vec2::Zero();
  double y_lo = 1e300, y_hi = -1e300;
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3& p = face.positions[silhouette[i]];
    s[i] = Vec2(double(p.x), double(p.y));
    c += s[i];
    y_lo = std::min(y_lo, s[i].y());
    y_hi = std::max(y_hi, s[i].y());
  }
  c /= double(n);
  const double face_height = y_hi - y_lo;
  const Vec2 hi(0.5 * frame.width * frame.cm_per_pixel, 0.5 * frame.height * frame.cm_per_pixel);
  const Vec2 lo = -hi;
  if (c.x() <= lo.x() || c.x() >= hi.x() || c.y() <= lo.y() || c.y() >= hi.y())
    throw Error("the fitted face's centre lies outside the photo");

  double orientation = 0.0;  // sign of the silhouette's winding about c
  for (size_t i = 0; i < n; ++i) orientation += cross(s[i] - c, s[(i + 1) % n] - c);
  const double sense = orientation > 0.0 ? 1.0 : -1.0;

  const auto add_vertex = [&](const Vec2& a, float z, uint32_t follows, float weight) {
    const Eigen::RowVector2d px = frame.to_photo(Eigen::RowVector2d(a.x(), a.y()));
    face.positions.emplace_back(float(a.x()), float(a.y()), z);
    face.uvs.emplace_back(float(std::clamp(px.x() / frame.width, 0.0, 1.0)),
                          float(std::clamp(px.y() / frame.height, 0.0, 1.0)));
    ext.follows.push_back(follows);
    ext.weight.push_back(weight);
    return uint32_t(face.positions.size() - 1);
  };
  const auto add_triangle = [&](uint32_t a, uint32_t b, uint32_t d) {
    const glm::vec3 &pa = face.positions[a], &pb = face.positions[b], &pd = face.positions[d];
    const double area = double((pb.x - pa.x) * (pd.y - pa.y) - (pb.y - pa.y) * (pd.x - pa.x));
    if (area > 0.0) face.triangles.push_back({a, b, d});
    else if (area < 0.0) face.triangles.push_back({a, d, b});  // counter-clockwise seen from +z
  };

  // rings[k][i]: ring 0 is the silhouette itself, then kRings, then the border.
  const size_t ring_count = std::size(kRings) + 2;
  std::vector<std::vector<uint32_t>> rings(ring_count, std::vector<uint32_t>(n));
  std::vector<Vec2> border(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec2 u = (s[i] - c).normalized();
    const double r = (s[i] - c).norm();
    // A face reaching past the photo's edge pushes the outer ring out with it (its texture
    // coordinates are clamped to the edge).
    const double outer = std::max(distance_to_border(c, u, lo, hi), 1.05 * r + 1e-3 * face_height);
    const double span = outer - r;
    const double reach = std::min(falloff * face_height, 0.8 * span);
    const float z = face.positions[silhouette[i]].z;
    rings[0][i] = silhouette[i];
    for (size_t k = 0; k < std::size(kRings); ++k) {
      const double d = kRings[k] * reach;
      rings[k + 1][i] = add_vertex(s[i] + d * u, z, silhouette[i], float(1.0 - smoothstep(reach, d)));
    }
    border[i] = c + outer * u;
    rings[ring_count - 1][i] = add_vertex(border[i], z, silhouette[i], 0.0f);
  }
  for (size_t k = 0; k + 1 < ring_count; ++k) {
    for (size_t i = 0; i < n; ++i) {
      const size_t j = (i + 1) % n;
      add_triangle(rings[k][i], rings[k][j], rings[k + 1][j]);
      add_triangle(rings[k][i], rings[k + 1][j], rings[k + 1][i]);
    }
  }
  // Photo corners between two rays: the border ring's chord cuts them off; a fan fills them.
  const Vec2 corners[4] = {{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    const Vec2 a = border[i] - c, b = border[j] - c;
    std::vector<std::pair<double, Vec2>> inside;  // angle from a, corner
    for (const Vec2& q : corners) {
      const Vec2 d = q - c;
      if (sense * cross(a, d) > 1e-12 && sense * cross(d, b) > 1e-12)
        inside.emplace_back(std::atan2(sense * cross(a, d), a.dot(d)), q);
    }
    if (inside.empty()) continue;
    std::sort(inside.begin(), inside.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    const float z = face.positions[silhouette[i]].z;
    // The polygon border_i, corners..., border_j, fanned from border_i.
    const uint32_t from = rings[ring_count - 1][i];
    uint32_t previous = 0;
    bool first = true;
    for (const auto& [angle, q] : inside) {
      const uint32_t corner = add_vertex(q, z, silhouette[i], 0.0f);
      if (!first) add_triangle(from, previous, corner);
      previous = corner;
      first = false;
    }
    add_triangle(from, previous, rings[ring_count - 1][j]);
  }
  std::vector<uint32_t> added(face.vertex_count() - ext.face_vertex_count);
  for (size_t k = 0; k < added.size(); ++k) added[k] = ext.face_vertex_count + uint32_t(k);
  face.vertex_sets["extension"] = added;
  return ext;
}

Eigen::MatrixXd extend_field(const Eigen::MatrixXd& face_field, const ImageExtension& extension) {
  if (face_field.rows() != Eigen::Index(extension.face_vertex_count) || face_field.cols() != 3)
    throw Error("a field to extend must have the face's vertex count and 3 columns");
  const auto added = Eigen::Index(extension.follows.size());
  Eigen::MatrixXd out(face_field.rows() + added, 3);
  out.topRows(face_field.rows()) = face_field;
  for (Eigen::Index k = 0; k < added; ++k)
    out.row(face_field.rows() + k) = double(extension.weight[size_t(k)]) * face_field.row(extension.follows[size_t(k)]);
  return out;
}

}  // namespace likeness::photo
