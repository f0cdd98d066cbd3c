// The named contours of MediaPipe's 468-vertex canonical face, and opening its mouth and eyes.
// The index lists are MediaPipe's standard landmark contours (its FACEMESH_LIPS, _LEFT_EYE,
// _RIGHT_EYE and _FACE_OVAL connection sets), written out as ordered loops; tests/avatar checks
// every one against the committed mesh's geometry and topology.
#include <algorithm>
#include <cassert>
#include <deque>
#include <string>

#include "avatar/common/error.h"
#include "avatar/mesh/mesh_ops.h"

namespace likeness::mesh {
namespace {

constexpr size_t kPrototypeVertexCount = 468;

// A closed loop from the two halves of a contour that share their end points (the mouth or eye
// corners): `first` in order, then `second` backwards without repeating the corners.
std::vector<uint32_t> join_halves(std::vector<uint32_t> first, const std::vector<uint32_t>& second) {
  assert(first.size() >= 2 && first.front() == second.front() && first.back() == second.back());
  first.insert(first.end(), second.rbegin() + 1, second.rend() - 1);
  return first;
}

PrototypeContours make_contours() {
  PrototypeContours c;
  c.inner_lips = join_halves({78, 191, 80, 81, 82, 13, 312, 311, 310, 415, 308},
                             {78, 95, 88, 178, 87, 14, 317, 402, 318, 324, 308});
  c.outer_lips = join_halves({61, 185, 40, 39, 37, 0, 267, 269, 270, 409, 291},
                             {61, 146, 91, 181, 84, 17, 314, 405, 321, 375, 291});
  // MediaPipe names eyes from the subject's side: its LEFT_EYE (263 outer, 362 inner corner)
  // lies at +x.
  c.left_eye_lids = join_halves({263, 466, 388, 387, 386, 385, 384, 398, 362},
                                {263, 249, 390, 373, 374, 380, 381, 382, 362});
  c.right_eye_lids = join_halves({33, 246, 161, 160, 159, 158, 157, 173, 133},
                                 {33, 7, 163, 144, 145, 153, 154, 155, 133});
  c.jaw = {234, 93, 132, 58, 172, 136, 150, 149, 176, 148, 152,
           377, 400, 378, 379, 365, 397, 288, 361, 323, 454};
  c.silhouette = {10,  338, 297, 332, 284, 251, 389, 356, 454, 323, 361, 288,
                  397, 365, 379, 378, 400, 377, 152, 148, 176, 149, 150, 136,
                  172, 58,  132, 93,  234, 127, 162, 21,  54,  103, 67,  109};
  return c;
}

// Every vertex reachable from `seeds` over mesh edges without passing through `barrier`
// (barrier vertices reached are included). With the mouth cut open, seeding at the inner lips
// and stopping at the outer lips yields exactly the lip surface.
std::vector<uint32_t> region_between(const Mesh& mesh, const std::vector<uint32_t>& seeds,
                                     const std::vector<uint32_t>& barrier) {
  std::vector<std::vector<uint32_t>> adjacent(mesh.vertex_count());
  for (const auto& t : mesh.triangles) {
    for (size_t k = 0; k < 3; ++k) {
      adjacent[t[k]].push_back(t[(k + 1) % 3]);
      adjacent[t[(k + 1) % 3]].push_back(t[k]);
    }
  }
  std::vector<bool> stop(mesh.vertex_count(), false);
  for (uint32_t v : barrier) stop[v] = true;
  std::vector<bool> reached(mesh.vertex_count(), false);
  std::deque<uint32_t> queue(seeds.begin(), seeds.end());
  for (uint32_t v : seeds) reached[v] = true;
  while (!queue.empty()) {
    const uint32_t v = queue.front();
    queue.pop_front();
    if (stop[v]) continue;
    for (uint32_t w : adjacent[v]) {
      if (!reached[w]) {
        reached[w] = true;
        queue.push_back(w);
      }
    }
  }
  std::vector<uint32_t> region;
  for (uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    if (reached[v]) region.push_back(v);
  }
  return region;
}

// A closed contour of K vertices is spanned by K - 2 bridge triangles; any other count means
// the input is not the prototype this code was written for.
void cut_expecting(Mesh& mesh, const std::vector<uint32_t>& contour, const char* what) {
  const size_t removed = cut_bridge(mesh, contour);
  if (removed != contour.size() - 2) {
    throw Error(std::string("open_prototype: cutting the ") + what + " removed " + std::to_string(removed) +
                " triangles, expected " + std::to_string(contour.size() - 2) +
                ": not the MediaPipe canonical face topology");
  }
}

}  // namespace

const PrototypeContours& prototype_contours() {
  static const PrototypeContours contours = make_contours();
  return contours;
}

Mesh open_prototype(const Mesh& closed_prototype) {
  if (closed_prototype.vertex_count() != kPrototypeVertexCount) {
    throw Error("open_prototype: expected the " + std::to_string(kPrototypeVertexCount) +
                "-vertex MediaPipe prototype, got " + std::to_string(closed_prototype.vertex_count()) +
                " vertices");
  }
  const PrototypeContours& c = prototype_contours();
  Mesh open = closed_prototype;
  cut_expecting(open, c.inner_lips, "mouth");
  cut_expecting(open, c.left_eye_lids, "left eye");
  cut_expecting(open, c.right_eye_lids, "right eye");

  open.vertex_sets["inner_lips"] = c.inner_lips;
  open.vertex_sets["outer_lips"] = c.outer_lips;
  open.vertex_sets["lips"] = region_between(open, c.inner_lips, c.outer_lips);
  open.vertex_sets["left_eye"] = c.left_eye_lids;
  open.vertex_sets["right_eye"] = c.right_eye_lids;
  open.vertex_sets["jaw"] = c.jaw;
  open.vertex_sets["silhouette"] = c.silhouette;
  return open;
}

}  // namespace likeness::mesh
