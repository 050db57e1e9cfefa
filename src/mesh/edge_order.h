// The edges of a triangulation grouped by their undirected key (private to the library).
//
// for_each_edge_group(count, ends, f) calls f(first, last) for every group of directed edges
// (a, b) with the same {min(a, b), max(a, b)}, in increasing order of that key; [first, last) are
// the edge ids of the group, increasing. That is the order a full sort on the 64-bit key would
// give, found by a counting sort on min(a, b) followed by sorting each bucket on (max, id): buckets
// hold as many edges as a vertex has neighbours, so the whole costs linear time and 4 bytes per
// edge plus 4 per vertex.
//
// sort_by_first_node(triangles, node_count) sorts node triples into lexicographic order (what
// std::sort gives) the same way: a counting sort on the first node, then each bucket by the
// other two.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <type_traits>
#include <utility>
#include <vector>

namespace frontmesh::detail {

// Sorts a bucket of a counting sort: a few items (a vertex's degree) by insertion, a large one
// (a fan) by std::sort.
template <class T, class Less>
void sort_bucket(T* first, std::size_t n, Less less) {
  if (n > 32) {
    std::sort(first, first + n, less);
    return;
  }
  for (std::size_t i = 1; i < n; ++i) {
    T x = first[i];
    std::size_t j = i;
    for (; j > 0 && less(x, first[j - 1]); --j) first[j] = first[j - 1];
    first[j] = x;
  }
}

// The counting sort behind for_each_edge_group: edge ids by their smaller end ("buckets"). Ranges
// of buckets may be visited apart, from different threads at once (each sorts and reads only its
// own part of the order). ends(i) returns the pair (a, b) of edge i, i < count.
template <class Ends>
class EdgeBuckets {
 public:
  EdgeBuckets(std::size_t count, Ends ends) : ends_(ends) {
    std::size_t buckets = 0;
    for (std::size_t i = 0; i < count; ++i) {
      auto [a, b] = ends_(i);
      buckets = std::max<std::size_t>(buckets, std::min(a, b) + std::size_t{1});
    }
    start_.assign(buckets + 1, 0);
    for (std::size_t i = 0; i < count; ++i) {
      auto [a, b] = ends_(i);
      ++start_[std::min(a, b) + 1];
    }
    for (std::size_t v = 0; v < buckets; ++v) start_[v + 1] += start_[v];
    order_.resize(count);
    std::vector<std::uint32_t> cursor(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < count; ++i) {
      auto [a, b] = ends_(i);
      order_[cursor[std::min(a, b)]++] = static_cast<std::uint32_t>(i);
    }
  }

  std::size_t bucket_count() const { return start_.size() - 1; }

  // f(first, last) for the groups of the buckets [first_bucket, last_bucket), in key order.
  template <class Group>
  void for_each_group(std::size_t first_bucket, std::size_t last_bucket, Group&& f) {
    auto larger = [&](std::uint32_t e) {
      auto [a, b] = ends_(e);
      return std::max(a, b);
    };
    for (std::size_t v = first_bucket; v < last_bucket; ++v) {
      std::uint32_t* bucket = order_.data() + start_[v];
      const std::size_t n = start_[v + 1] - start_[v];
      // Order the bucket on the larger end, ties by id (std::stable_sort would allocate a buffer
      // per bucket).
      sort_bucket(bucket, n, [&](std::uint32_t x, std::uint32_t y) {
        return std::pair(larger(x), x) < std::pair(larger(y), y);
      });
      const std::uint32_t* first = bucket;
      const std::uint32_t* last = bucket + n;
      while (first != last) {
        const std::uint32_t* end = first + 1;
        while (end != last && larger(*end) == larger(*first)) ++end;
        f(first, end);
        first = end;
      }
    }
  }

 private:
  Ends ends_;
  std::vector<std::uint32_t> start_;  // bucket v holds order_[start_[v], start_[v + 1])
  std::vector<std::uint32_t> order_;
};

template <class Ends, class Group>
void for_each_edge_group(std::size_t count, Ends&& ends, Group&& f) {
  EdgeBuckets<std::decay_t<Ends>> buckets(count, ends);
  buckets.for_each_group(0, buckets.bucket_count(), f);
}

// Triangles in lexicographic order in linear time: a counting sort on the first node, then each
// bucket (the triangles a node starts: a few where each triangle starts at its smallest node) by
// sort_bucket. Needs a second copy of the triangles
// while it runs. Every first node must be < node_count.
inline void sort_by_first_node(std::vector<std::array<std::uint32_t, 3>>& triangles, std::size_t node_count) {
  using Triangle = std::array<std::uint32_t, 3>;
  std::vector<std::uint32_t> first(node_count + 1, 0);  // bucket v is [first[v], first[v + 1])
  for (const Triangle& t : triangles) ++first[t[0] + 1];
  for (std::size_t v = 0; v < node_count; ++v) first[v + 1] += first[v];
  std::vector<Triangle> sorted(triangles.size());
  for (const Triangle& t : triangles) sorted[first[t[0]]++] = t;  // now first[v] is bucket v's end
  std::uint32_t begin = 0;
  for (std::size_t v = 0; v < node_count; ++v) {
    sort_bucket(sorted.data() + begin, first[v] - begin, std::less<Triangle>());
    begin = first[v];
  }
  triangles.swap(sorted);
}

}  // namespace frontmesh::detail
