// QuadIndex. See spatial_index.h.
#include "front/spatial_index.h"

#include <algorithm>
#include <cmath>

namespace frontmesh {

namespace {

template <class V>
[[gnu::noinline]] void grow_to_hold(V& v, std::size_t id) {
  v.resize(std::max<std::size_t>(id + 1, v.size() * 2), kNone);
}

// The test inline, the rare growth out of line.
template <class V>
inline void ensure(V& v, std::size_t id) {
  if (id >= v.size()) [[unlikely]] grow_to_hold(v, id);
}

}  // namespace

void QuadIndex::set_root(BBox box) {
  if (box.empty()) box.add(Vec2{0, 0});
  double half = 0.5 * std::max(box.width(), box.height());
  if (!(half > 0.0)) half = std::max(1.0, std::fabs(box.lo.x) + std::fabs(box.lo.y));
  half *= 1.01;  // points on the box edge stay strictly inside the root
  root_centre_ = {0.5 * (box.lo.x + box.hi.x), 0.5 * (box.lo.y + box.hi.y)};
  root_half_ = half;
  nodes_.reserve(1024);
  nodes_.emplace_back();
}

QuadIndex::QuadIndex(BBox box, const std::function<double(Vec2)>& size, double cell_factor, int max_depth,
                     BBox interest) {
  set_root(box);
  Samples unknown;
  for (auto& row : unknown) row.fill(-INFINITY);
  build(0, root_centre_, root_half_, 0, size, cell_factor, std::min(max_depth, kMaxDepth), interest, unknown);
}

QuadIndex::QuadIndex(BBox box, const std::vector<Vec2>& points, int bucket, int max_depth) {
  set_root(box);
  std::vector<std::uint32_t> ids(points.size());
  for (std::uint32_t i = 0; i < ids.size(); ++i) ids[i] = i;
  build_buckets(0, root_centre_, root_half_, 0, points, ids, 0, ids.size(), bucket, std::min(max_depth, kMaxDepth));
}

void QuadIndex::build_buckets(std::uint32_t node, Vec2 centre, double half, int depth,
                              const std::vector<Vec2>& points, std::vector<std::uint32_t>& ids,
                              std::size_t begin, std::size_t end, int bucket, int max_depth) {
  depth_ = std::max(depth_, depth);
  if (depth >= max_depth || end - begin <= static_cast<std::size_t>(bucket)) {
    ++leaf_count_;
    return;
  }
  const std::uint32_t first = split(node);
  // Partition ids[begin, end) into the four quadrants, in the order locate() uses.
  auto quadrant = [&](std::uint32_t id) {
    return (points[id].x >= centre.x ? 1 : 0) + (points[id].y >= centre.y ? 2 : 0);
  };
  std::size_t bounds[5];
  bounds[0] = begin;
  std::size_t cursor = begin;
  for (int q = 0; q < 4; ++q) {
    auto middle = std::stable_partition(ids.begin() + static_cast<std::ptrdiff_t>(cursor),
                                        ids.begin() + static_cast<std::ptrdiff_t>(end),
                                        [&](std::uint32_t id) { return quadrant(id) == q; });
    cursor = static_cast<std::size_t>(middle - ids.begin());
    bounds[q + 1] = cursor;
  }
  double q = 0.5 * half;
  const Vec2 centres[4] = {{centre.x - q, centre.y - q}, {centre.x + q, centre.y - q},
                           {centre.x - q, centre.y + q}, {centre.x + q, centre.y + q}};
  for (int k = 0; k < 4; ++k) {
    build_buckets(first + k, centres[k], q, depth + 1, points, ids, bounds[k], bounds[k + 1], bucket, max_depth);
  }
}

void QuadIndex::build(std::uint32_t node, Vec2 centre, double half, int depth, const std::function<double(Vec2)>& size,
                      double cell_factor, int max_depth, const BBox& interest, Samples samples) {
  depth_ = std::max(depth_, depth);
  if (centre.x + half < interest.lo.x || centre.x - half > interest.hi.x || centre.y + half < interest.lo.y ||
      centre.y - half > interest.hi.y) {
    ++leaf_count_;
    return;
  }
  // samples[i + 1][j + 1] is the size at centre + (i, j) half for i, j in {-1, 0, 1}, or -inf
  // where it is not known yet. A parent passes each child the four it has (the corner on the
  // parent's corner, the two on the parent's edge midpoints, the one on its centre), so a cell
  // costs five evaluations instead of nine. The tree's shape decides only how fast the queries
  // run, never their answers.
  double smallest = INFINITY;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double& h = samples[i][j];
      if (std::isinf(h) && h < 0) h = size({centre.x + (i - 1) * half, centre.y + (j - 1) * half});
      if (h > 0.0 && std::isfinite(h)) smallest = std::min(smallest, h);
    }
  }
  if (depth >= max_depth || !(2.0 * half > cell_factor * smallest)) {
    ++leaf_count_;
    return;
  }
  const std::uint32_t first = split(node);
  double q = 0.5 * half;
  for (int k = 0; k < 4; ++k) {
    int ex = (k & 1) ? 1 : -1, ey = (k & 2) ? 1 : -1;
    // The child's sample (i, j) lies at centre + ((ex + i) / 2, (ey + j) / 2) half: on the
    // parent's grid when both sums are even.
    Samples child;
    for (int i = -1; i <= 1; ++i) {
      for (int j = -1; j <= 1; ++j) {
        bool known = (ex + i) % 2 == 0 && (ey + j) % 2 == 0;
        child[i + 1][j + 1] = known ? samples[(ex + i) / 2 + 1][(ey + j) / 2 + 1] : -INFINITY;
      }
    }
    build(first + static_cast<std::uint32_t>(k), {centre.x + ex * q, centre.y + ey * q}, q, depth + 1, size,
          cell_factor, max_depth, interest, child);
  }
}

std::uint32_t QuadIndex::split(std::uint32_t node) {
  const std::uint32_t first = static_cast<std::uint32_t>(nodes_.size());
  nodes_[node].child = first;
  nodes_.resize(nodes_.size() + 4);
  parent_.push_back(node);
  return first;
}

std::uint32_t QuadIndex::locate(Vec2 p) {
  if (p.x >= located_.lo.x && p.x < located_.hi.x && p.y >= located_.lo.y && p.y < located_.hi.y) {
    return located_.leaf;
  }
  std::uint32_t node = 0;
  Vec2 centre = root_centre_;
  double half = root_half_;
  Vec2 lo{-INFINITY, -INFINITY}, hi{INFINITY, INFINITY};
  for (;;) {
    const Node& n = nodes_[node];
    if (n.child == kNone) break;
    double q = 0.5 * half;
    int east = p.x >= centre.x ? 1 : 0;
    int north = p.y >= centre.y ? 1 : 0;
    // The bounds keep the tightest split on each side, so lo <= p < hi holds exactly for the
    // points this descent sends here.
    if (east) lo.x = std::max(lo.x, centre.x); else hi.x = std::min(hi.x, centre.x);
    if (north) lo.y = std::max(lo.y, centre.y); else hi.y = std::min(hi.y, centre.y);
    node = n.child + static_cast<std::uint32_t>(east + 2 * north);
    centre = {centre.x + (east ? q : -q), centre.y + (north ? q : -q)};
    half = q;
  }
  // A point with a NaN coordinate is never remembered (no comparison holds for it).
  located_ = {node, lo, hi};
  return node;
}

void QuadIndex::insert_point(std::uint32_t id, Vec2 p) {
  ensure(point_next_, id);
  ensure(point_prev_, id);
  ensure(point_leaf_, id);
  FRONTMESH_ASSERT(point_leaf_[id] == kNone);
  std::uint32_t leaf = locate(p);
  Node& n = nodes_[leaf];
  point_next_[id] = n.point_head;
  point_prev_[id] = kNone;
  if (n.point_head != kNone) point_prev_[n.point_head] = id;
  n.point_head = id;
  point_leaf_[id] = leaf;
}

void QuadIndex::remove_point(std::uint32_t id) {
  FRONTMESH_ASSERT(has_point(id));
  Node& n = nodes_[point_leaf_[id]];
  std::uint32_t next = point_next_[id], prev = point_prev_[id];
  if (prev != kNone) point_next_[prev] = next; else n.point_head = next;
  if (next != kNone) point_prev_[next] = prev;
  point_leaf_[id] = kNone;
}

void QuadIndex::insert_segment(std::uint32_t id, Vec2 a, Vec2 b) {
  ensure(segment_next_, id);
  ensure(segment_prev_, id);
  ensure(segment_leaf_, id);
  FRONTMESH_ASSERT(segment_leaf_[id] == kNone);
  Vec2 mid = 0.5 * (a + b);
  std::uint32_t leaf = locate(mid);
  float reach = static_cast<float>(0.5 * std::max(std::fabs(b.x - a.x), std::fabs(b.y - a.y)) * 1.0001 + 1e-300);
  // From the leaf up: a node's reach is never below a descendant's (every update raises a whole
  // path from the root), so the first node already reaching that far ends the update.
  for (std::uint32_t x = leaf; x != kNone && nodes_[x].reach < reach; x = parent(x)) nodes_[x].reach = reach;
  Node& n = nodes_[leaf];
  segment_next_[id] = n.segment_head;
  segment_prev_[id] = kNone;
  if (n.segment_head != kNone) segment_prev_[n.segment_head] = id;
  n.segment_head = id;
  segment_leaf_[id] = leaf;
}

void QuadIndex::remove_segment(std::uint32_t id) {
  FRONTMESH_ASSERT(id < segment_leaf_.size() && segment_leaf_[id] != kNone);
  Node& n = nodes_[segment_leaf_[id]];
  std::uint32_t next = segment_next_[id], prev = segment_prev_[id];
  if (prev != kNone) segment_next_[prev] = next; else n.segment_head = next;
  if (next != kNone) segment_prev_[next] = prev;
  segment_leaf_[id] = kNone;
}

}  // namespace frontmesh
