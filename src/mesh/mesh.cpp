// Mesh helpers. See mesh.h.
#include "frontmesh/mesh.h"

#include <algorithm>

#include "mesh/edge_order.h"

namespace frontmesh {

void Mesh::compute_neighbours() {
  // The 3T directed edges grouped by their undirected key; twins end up adjacent. Edge 3 t + k is
  // the one opposite to corner k of triangle t.
  std::size_t vertex_count = points.size();
  for (const auto& t : triangles) {
    for (std::uint32_t v : t) vertex_count = std::max<std::size_t>(vertex_count, v + std::size_t{1});
  }
  auto ends = [this](std::size_t e) {
    const auto& t = triangles[e / 3];
    std::size_t k = e % 3;
    return std::pair<std::uint32_t, std::uint32_t>{t[(k + 1) % 3], t[(k + 2) % 3]};
  };
  std::vector<std::uint32_t> order = detail::order_edges_by_key(3 * triangles.size(), vertex_count, ends);
  auto key = [&](std::uint32_t e) {
    auto [a, b] = ends(e);
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
  };
  neighbours.assign(triangles.size(), {kNone, kNone, kNone});
  for (std::size_t i = 0; i + 1 < order.size(); ++i) {
    std::uint32_t e = order[i], f = order[i + 1];
    if (key(e) == key(f)) {
      neighbours[e / 3][e % 3] = f / 3;
      neighbours[f / 3][f % 3] = e / 3;
      ++i;
    }
  }
}

}  // namespace frontmesh
