#include "avatar/mesh/mesh_ops.h"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "avatar/common/error.h"

namespace likeness::mesh {
namespace {

struct EdgeUse {
  uint32_t from = 0;  // direction in the first triangle that used the edge
  uint32_t to = 0;
  int triangles = 0;
};

uint64_t undirected_key(uint32_t a, uint32_t b) {
  const uint64_t lo = std::min(a, b);
  const uint64_t hi = std::max(a, b);
  return (hi << 32) | lo;
}

std::string edge_name(uint32_t a, uint32_t b) { return std::to_string(a) + "-" + std::to_string(b); }

}  // namespace

std::vector<std::vector<uint32_t>> boundary_loops(const Mesh& mesh) {
  const size_t n = mesh.vertex_count();
  std::unordered_map<uint64_t, EdgeUse> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles) {
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t a = t[k];
      const uint32_t b = t[(k + 1) % 3];
      if (a >= n || b >= n) throw Error("boundary_loops: triangle index out of range");
      EdgeUse& use = edges[undirected_key(a, b)];
      if (use.triangles++ == 0) {
        use.from = a;
        use.to = b;
      }
    }
  }

  // Each boundary vertex must touch exactly two boundary edges for the boundary to be cycles.
  std::vector<std::vector<uint32_t>> neighbours(n);
  std::vector<uint32_t> forward(n, UINT32_MAX);  // the winding's direction along the boundary
  for (const auto& [key, use] : edges) {
    if (use.triangles > 2) {
      throw Error("boundary_loops: non-manifold: edge " + edge_name(use.from, use.to) + " is shared by " +
                  std::to_string(use.triangles) + " triangles");
    }
    if (use.triangles != 1) continue;
    neighbours[use.from].push_back(use.to);
    neighbours[use.to].push_back(use.from);
    forward[use.from] = use.to;
  }
  for (uint32_t v = 0; v < n; ++v) {
    if (!neighbours[v].empty() && neighbours[v].size() != 2) {
      throw Error("boundary_loops: non-manifold: vertex " + std::to_string(v) + " is on " +
                  std::to_string(neighbours[v].size()) + " boundary edges (a boundary is not a simple cycle)");
    }
  }

  // Walk each cycle from its smallest vertex, in the direction its triangles wind, so the
  // result does not depend on hash order.
  std::vector<std::vector<uint32_t>> loops;
  std::vector<bool> visited(n, false);
  for (uint32_t start = 0; start < n; ++start) {
    if (neighbours[start].empty() || visited[start]) continue;
    std::vector<uint32_t> loop{start};
    visited[start] = true;
    uint32_t previous = start;
    uint32_t current = forward[start] != UINT32_MAX ? forward[start] : neighbours[start][0];
    while (current != start) {
      loop.push_back(current);
      visited[current] = true;
      const auto& nb = neighbours[current];
      const uint32_t next = nb[0] != previous ? nb[0] : nb[1];
      previous = current;
      current = next;
    }
    loops.push_back(std::move(loop));
  }
  std::stable_sort(loops.begin(), loops.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return loops;
}

size_t cut_bridge(Mesh& mesh, const std::vector<uint32_t>& contour) {
  std::vector<bool> on_contour(mesh.vertex_count(), false);
  for (uint32_t v : contour) {
    if (v >= mesh.vertex_count()) throw Error("cut_bridge: contour vertex " + std::to_string(v) + " out of range");
    on_contour[v] = true;
  }
  const auto bridges = [&](const std::array<uint32_t, 3>& t) {
    return on_contour[t[0]] && on_contour[t[1]] && on_contour[t[2]];
  };
  const size_t before = mesh.triangles.size();
  mesh.triangles.erase(std::remove_if(mesh.triangles.begin(), mesh.triangles.end(), bridges),
                       mesh.triangles.end());
  return before - mesh.triangles.size();
}

}  // namespace likeness::mesh
