// Mesh helpers. See mesh.h.
#include "frontmesh/mesh.h"

#include <algorithm>

#include "mesh/edge_order.h"

namespace frontmesh {

namespace {

// Pairs the edges edge_of(0), ..., edge_of(count - 1) (edge 3 t + k is the one opposite to corner
// k of triangle t, and edge_of increases) that join the same two nodes: grouped by that undirected
// key, a group's members two by two in edge order (a group of more than two pairs its members
// two by two).
template <class EdgeOf>
void pair_edges(Mesh& mesh, std::size_t count, EdgeOf edge_of) {
  auto ends = [&](std::size_t i) {
    const std::size_t e = edge_of(i);
    const auto& t = mesh.triangles[e / 3];
    const std::size_t k = e % 3;
    return std::pair<std::uint32_t, std::uint32_t>{t[(k + 1) % 3], t[(k + 2) % 3]};
  };
  detail::for_each_edge_group(count, ends, [&](const std::uint32_t* first, const std::uint32_t* last) {
    for (; last - first >= 2; first += 2) {
      const std::size_t e = edge_of(first[0]), f = edge_of(first[1]);
      mesh.neighbours[e / 3][e % 3] = static_cast<std::uint32_t>(f / 3);
      mesh.neighbours[f / 3][f % 3] = static_cast<std::uint32_t>(e / 3);
    }
  });
}

}  // namespace

void Mesh::compute_neighbours() {
  neighbours.assign(triangles.size(), {kNone, kNone, kNone});
  pair_edges(*this, 3 * triangles.size(), [](std::size_t i) { return i; });
}

void Mesh::complete_neighbours() {
  std::vector<std::uint32_t> open;
  for (std::uint32_t t = 0; t < neighbours.size(); ++t) {
    for (std::uint32_t k = 0; k < 3; ++k) {
      if (neighbours[t][k] == kNone) open.push_back(3 * t + k);
    }
  }
  pair_edges(*this, open.size(), [&open](std::size_t i) { return std::size_t{open[i]}; });
}

}  // namespace frontmesh
