// Mesh helpers. See mesh.h.
#include "frontmesh/mesh.h"

#include <algorithm>

#include "mesh/edge_order.h"

namespace frontmesh {

void Mesh::compute_neighbours() {
  // The 3T directed edges grouped by their undirected key; twins are in one group. Edge 3 t + k is
  // the one opposite to corner k of triangle t. (A group of more than two pairs its members two by
  // two.)
  auto ends = [this](std::size_t e) {
    const auto& t = triangles[e / 3];
    std::size_t k = e % 3;
    return std::pair<std::uint32_t, std::uint32_t>{t[(k + 1) % 3], t[(k + 2) % 3]};
  };
  neighbours.assign(triangles.size(), {kNone, kNone, kNone});
  detail::for_each_edge_group(3 * triangles.size(), ends, [&](const std::uint32_t* first, const std::uint32_t* last) {
    for (; last - first >= 2; first += 2) {
      std::uint32_t e = first[0], f = first[1];
      neighbours[e / 3][e % 3] = f / 3;
      neighbours[f / 3][f % 3] = e / 3;
    }
  });
}

}  // namespace frontmesh
