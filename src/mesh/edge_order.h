// The edges of a triangulation grouped by their undirected key (private to the library).
//
// for_each_edge_group(count, ends, f) calls f(first, last) for every group of directed edges
// (a, b) with the same {min(a, b), max(a, b)}, in increasing order of that key; [first, last) are
// the edge ids of the group, increasing. That is the order a full sort on the 64-bit key would
// give, found by a counting sort on min(a, b) followed by sorting each bucket on (max, id): buckets
// hold as many edges as a vertex has neighbours, so the whole costs linear time and 4 bytes per
// edge plus 4 per vertex.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace frontmesh::detail {

// ends(i) returns the pair (a, b) of edge i, i < count.
template <class Ends, class Group>
void for_each_edge_group(std::size_t count, Ends&& ends, Group&& f) {
  std::size_t buckets = 0;
  for (std::size_t i = 0; i < count; ++i) {
    auto [a, b] = ends(i);
    buckets = std::max<std::size_t>(buckets, std::min(a, b) + std::size_t{1});
  }
  std::vector<std::uint32_t> start(buckets + 1, 0);
  for (std::size_t i = 0; i < count; ++i) {
    auto [a, b] = ends(i);
    ++start[std::min(a, b) + 1];
  }
  for (std::size_t v = 0; v < buckets; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> order(count);
  {
    std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < count; ++i) {
      auto [a, b] = ends(i);
      order[cursor[std::min(a, b)]++] = static_cast<std::uint32_t>(i);
    }
  }
  auto larger = [&](std::uint32_t e) {
    auto [a, b] = ends(e);
    return std::max(a, b);
  };
  for (std::size_t v = 0; v < buckets; ++v) {
    const std::uint32_t* first = order.data() + start[v];
    const std::uint32_t* last = order.data() + start[v + 1];
    // Order the bucket on the larger end, ties by id. Buckets hold a few edges (a vertex's
    // degree), sorted by insertion; std::stable_sort would allocate a buffer per bucket. Large
    // ones (a fan) take std::sort on (larger end, id).
    std::uint32_t* bucket = order.data() + start[v];
    const std::size_t n = start[v + 1] - start[v];
    if (n > 32) {
      std::sort(bucket, bucket + n, [&](std::uint32_t x, std::uint32_t y) {
        return std::pair(larger(x), x) < std::pair(larger(y), y);
      });
    } else {
      for (std::size_t i = 1; i < n; ++i) {  // the ids come in increasing order: stable is enough
        std::uint32_t e = bucket[i];
        auto key = larger(e);
        std::size_t j = i;
        for (; j > 0 && larger(bucket[j - 1]) > key; --j) bucket[j] = bucket[j - 1];
        bucket[j] = e;
      }
    }
    while (first != last) {
      const std::uint32_t* end = first + 1;
      while (end != last && larger(*end) == larger(*first)) ++end;
      f(first, end);
      first = end;
    }
  }
}

}  // namespace frontmesh::detail
