// The edges of a triangulation grouped by their undirected key (private to the library).
//
// order_edges_by_key returns the ids 0 .. count-1 of directed edges (a, b) ordered by
// (min(a, b), max(a, b), id): the order a full sort on the 64-bit key would give, so the two
// half-edges of an edge end up adjacent. It is a counting sort on min(a, b) followed by sorting
// each bucket on (max, id); buckets hold as many edges as a vertex has neighbours, so the whole
// costs linear time and 4 bytes per edge plus 4 per vertex.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace frontmesh::detail {

// ends(i) returns the pair (a, b) of edge i; every vertex id is below vertex_count.
template <class Ends>
std::vector<std::uint32_t> order_edges_by_key(std::size_t count, std::size_t vertex_count, Ends&& ends) {
  std::vector<std::uint32_t> start(vertex_count + 1, 0);
  for (std::size_t i = 0; i < count; ++i) {
    auto [a, b] = ends(i);
    ++start[std::min(a, b) + 1];
  }
  for (std::size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> order(count);
  {
    std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < count; ++i) {
      auto [a, b] = ends(i);
      order[cursor[std::min(a, b)]++] = static_cast<std::uint32_t>(i);
    }
  }
  for (std::size_t v = 0; v < vertex_count; ++v) {
    auto first = order.begin() + start[v], last = order.begin() + start[v + 1];
    if (last - first < 2) continue;
    // Ids are increasing within the bucket already; order on the larger end, ties by id.
    std::stable_sort(first, last, [&](std::uint32_t x, std::uint32_t y) {
      auto [xa, xb] = ends(x);
      auto [ya, yb] = ends(y);
      return std::max(xa, xb) < std::max(ya, yb);
    });
  }
  return order;
}

}  // namespace frontmesh::detail
