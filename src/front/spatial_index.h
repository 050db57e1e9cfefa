// A quadtree over points and segments whose leaves follow the mesh size (private to the library).
//
// The tree is built once over the domain's box: a cell is split while its side is larger than
// `cell_factor` times the smallest size sampled in it (centre, corners, edge midpoints). Leaves
// are therefore about as large as a few mesh elements wherever the mesh is fine or coarse, so a
// query of radius ~ rho around a point touches O(1) leaves on graded meshes too.
//
// Points and segments are kept in intrusive doubly linked lists per leaf (no allocation per
// item, O(1) insertion and removal). A segment lives in the leaf of its midpoint; every tree node
// records the largest half-extent ("reach") of the segments below it, so a box query visits a
// node only if its box grown by that reach meets the query box. Reaches only grow, which is
// conservative.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "frontmesh/core.h"
#include "frontmesh/mesh.h"

namespace frontmesh {

class QuadIndex {
 public:
  static constexpr int kMaxDepth = 40;  // deeper requests are cut to this
  static constexpr int kDefaultDepth = 22;
  // size(p) may return NaN or a non-positive value where the size is undefined (outside the
  // domain): such samples are ignored. Cells that do not meet `interest` are not split (the
  // queries look only inside it; items outside are kept all the same).
  QuadIndex(BBox box, const std::function<double(Vec2)>& size, double cell_factor = 2.0,
            int max_depth = kDefaultDepth, BBox interest = everywhere());
  static BBox everywhere() {
    BBox b;
    b.lo = {-INFINITY, -INFINITY};
    b.hi = {INFINITY, INFINITY};
    return b;
  }
  // Leaves holding at most `bucket` of the given points (stage 3, where the points are known).
  QuadIndex(BBox box, const std::vector<Vec2>& points, int bucket = 6, int max_depth = 24);

  std::size_t leaf_count() const { return leaf_count_; }

  // Points, by dense id.
  void insert_point(std::uint32_t id, Vec2 p);
  void remove_point(std::uint32_t id);
  bool has_point(std::uint32_t id) const { return id < point_leaf_.size() && point_leaf_[id] != kNone; }

  // Segments, by dense id.
  void insert_segment(std::uint32_t id, Vec2 a, Vec2 b);
  void remove_segment(std::uint32_t id);

  // Calls f(id) for every point that may lie in the box (a superset: whole leaves).
  template <class F>
  void for_points(const BBox& box, F&& f) const {
    visit(box, false, [&](std::uint32_t node) {
      for (std::uint32_t id = nodes_[node].point_head; id != kNone; id = point_next_[id]) f(id);
    });
  }

  // Calls f(id) for every segment whose box may meet the query box (a superset).
  template <class F>
  void for_segments(const BBox& box, F&& f) const {
    visit(box, true, [&](std::uint32_t node) {
      for (std::uint32_t id = nodes_[node].segment_head; id != kNone; id = segment_next_[id]) f(id);
    });
  }

  // Both in one descent: point(id) for every point that may lie in the box and segment(id) for
  // every segment whose box may meet it (supersets, as above, from the leaves of the segment
  // query, which include those of the point query).
  template <class P, class S>
  void for_points_and_segments(const BBox& box, P&& point, S&& segment) const {
    visit(box, true, [&](std::uint32_t node) {
      for (std::uint32_t id = nodes_[node].point_head; id != kNone; id = point_next_[id]) point(id);
      for (std::uint32_t id = nodes_[node].segment_head; id != kNone; id = segment_next_[id]) segment(id);
    });
  }

 private:
  struct Node {
    std::uint32_t child = kNone;  // first of four children (SW, SE, NW, NE), or kNone for a leaf
    std::uint32_t point_head = kNone;
    std::uint32_t segment_head = kNone;
    float reach = 0.0f;  // largest segment half-extent in the subtree
  };

  // The sizes at a cell's centre, corners and edge midpoints; -inf: not evaluated yet.
  using Samples = std::array<std::array<double, 3>, 3>;
  void build(std::uint32_t node, Vec2 centre, double half, int depth, const std::function<double(Vec2)>& size,
             double cell_factor, int max_depth, const BBox& interest, Samples samples);
  void build_buckets(std::uint32_t node, Vec2 centre, double half, int depth, const std::vector<Vec2>& points,
                     std::vector<std::uint32_t>& ids, std::size_t begin, std::size_t end, int bucket, int max_depth);
  void set_root(BBox box);
  // The leaf holding p. The last leaf found is remembered with its bounds (the split lines of
  // its ancestors that the descent compared p with), so a point in it is answered without a
  // descent, with the same leaf: the insertions of a front step are close together.
  std::uint32_t locate(Vec2 p);
  // The parent of a node (kNone for the root): one per group of four children.
  std::uint32_t parent(std::uint32_t node) const { return node == 0 ? kNone : parent_[(node - 1) / 4]; }
  // Makes node's four children (at the end of nodes_).
  std::uint32_t split(std::uint32_t node);

  // Calls leaf(node) for the leaves whose box (grown by its reach for segment queries) meets the
  // box, depth first, SW SE NW NE, within the deepest node that holds all of them. Iterative: an
  // explicit stack of pending nodes (at most three siblings per level wait), no recursion.
  template <class Leaf>
  void visit(const BBox& box, bool segments, Leaf&& leaf) const {
    struct Pending {
      double x, y, half;
      std::uint32_t node;
    };
    // First the deepest node known to hold every item that can meet the box: from the root,
    // while the box grown by the node's reach lies within one child (an item outside that child
    // has its midpoint outside the grown box, so it cannot reach the box), go down to it.
    // A segment is filed under its midpoint, so a segment query grows the cells by the reach, and
    // by a pad of a few ulps of the coordinates for the rounding of the midpoint and of the sums.
    const double pad = segments ? 1e-13 * std::max({std::fabs(box.lo.x), std::fabs(box.hi.x), std::fabs(box.lo.y),
                                                    std::fabs(box.hi.y), root_half_})
                                : 0.0;
    Pending start{root_centre_.x, root_centre_.y, root_half_, 0};
    for (;;) {
      const Node& n = nodes_[start.node];
      if (n.child == kNone) break;
      double grow = segments ? static_cast<double>(n.reach) + pad : 0.0;
      int east = box.lo.x - grow >= start.x ? 1 : (box.hi.x + grow < start.x ? 0 : -1);
      int north = box.lo.y - grow >= start.y ? 1 : (box.hi.y + grow < start.y ? 0 : -1);
      if (east < 0 || north < 0) break;
      double q = 0.5 * start.half;
      start = {start.x + (east ? q : -q), start.y + (north ? q : -q), q,
               n.child + static_cast<std::uint32_t>(east + 2 * north)};
    }
    Pending stack[3 * kMaxDepth + 1];
    int top = 0;
    stack[top++] = start;
    while (top > 0) {
      Pending at = stack[--top];
      const Node& n = nodes_[at.node];
      double h = at.half + (segments ? static_cast<double>(n.reach) + pad : 0.0);
      if (box.lo.x > at.x + h || box.hi.x < at.x - h || box.lo.y > at.y + h || box.hi.y < at.y - h) continue;
      if (n.child == kNone) {
        leaf(at.node);
        continue;
      }
      double q = 0.5 * at.half;
      stack[top++] = {at.x + q, at.y + q, q, n.child + 3};
      stack[top++] = {at.x - q, at.y + q, q, n.child + 2};
      stack[top++] = {at.x + q, at.y - q, q, n.child + 1};
      stack[top++] = {at.x - q, at.y - q, q, n.child + 0};
    }
  }

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> parent_;  // by group of four children: nodes 1-4, 5-8, ...
  struct Located {
    std::uint32_t leaf = kNone;
    Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};  // holds p when lo <= p < hi (none yet)
  } located_;
  Vec2 root_centre_;
  double root_half_ = 1.0;
  std::size_t leaf_count_ = 0;
  int depth_ = 0;

  std::vector<std::uint32_t> point_next_, point_prev_, point_leaf_;
  std::vector<std::uint32_t> segment_next_, segment_prev_, segment_leaf_;
};

}  // namespace frontmesh
