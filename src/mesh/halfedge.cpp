// HalfEdgeMesh. See halfedge.h.
#include "frontmesh/halfedge.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/parallel.h"
#include "frontmesh/predicates.h"
#include "mesh/edge_order.h"
#include "predicates/batch.h"

namespace frontmesh {

HalfEdgeMesh::HalfEdgeMesh(std::vector<Vec2> points, std::vector<std::array<std::uint32_t, 3>> triangles)
    : points_(std::move(points)) {
  origin_.resize(triangles.size() * 3);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) origin_[3 * t + k] = triangles[t][k];
  }
  std::vector<std::array<std::uint32_t, 3>>().swap(triangles);
  twin_.assign(origin_.size(), kNone);
  // Pair half-edges: grouped by their undirected key, twins are one group.
  auto ends = [this](std::size_t e) {
    return std::pair<std::uint32_t, std::uint32_t>{origin_[e], origin_[next(static_cast<std::uint32_t>(e))]};
  };
  detail::for_each_edge_group(origin_.size(), ends, [&](const std::uint32_t* first, const std::uint32_t* last) {
    if (last - first > 2) {
      auto [a, b] = ends(*first);
      throw InternalError(fmt::format("triangulation edge ({}, {}) is in {} triangles", std::min(a, b),
                                      std::max(a, b), last - first));
    }
    if (last - first == 2) {
      std::uint32_t e = first[0], f = first[1];
      if (origin_[e] == origin_[f]) {
        throw InternalError(fmt::format("triangulation edge ({}, {}) is used twice in the same direction",
                                        origin_[e], origin_[next(e)]));
      }
      twin_[e] = f;
      twin_[f] = e;
    }
  });
  rebuild_outgoing();
}

HalfEdgeMesh::HalfEdgeMesh(std::vector<Vec2> points, std::vector<std::uint32_t> origin, std::vector<std::uint32_t> twin)
    : points_(std::move(points)), origin_(std::move(origin)), twin_(std::move(twin)) {
  FRONTMESH_ASSERT(origin_.size() % 3 == 0 && twin_.size() == origin_.size());
  rebuild_outgoing();
}

void HalfEdgeMesh::sort_triangles() {
  const auto count = static_cast<std::uint32_t>(triangle_count());
  // Each triangle rotated to start at its smallest node: a counting sort on that node, then each
  // bucket sorted on the other two. The keys are contiguous (the sort reads no other array) and
  // hold the other two nodes and the triangle; the bucket gives the first.
  struct Key {
    std::uint32_t b, c;
    std::uint32_t t;
    bool operator<(const Key& o) const { return b != o.b ? b < o.b : c < o.c; }
  };
  std::vector<std::uint32_t> start(points_.size() + 1, 0);
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::uint32_t* c = &origin_[3 * t];
    ++start[std::min({c[0], c[1], c[2]}) + 1];
  }
  for (std::size_t v = 0; v + 1 < start.size(); ++v) start[v + 1] += start[v];
  std::vector<Key> keys(count);
  std::vector<std::uint8_t> rotation(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::uint32_t* c = &origin_[3 * t];
    const std::uint8_t r = c[0] < c[1] ? (c[0] < c[2] ? 0 : 2) : (c[1] < c[2] ? 1 : 2);
    rotation[t] = r;
    keys[start[c[r]]++] = {c[(r + 1) % 3], c[(r + 2) % 3], t};  // start[v] ends as bucket v's end
  }
  // Old half-edge 3 t + k becomes 3 position(t) + (k - rotation(t)) mod 3.
  std::vector<std::uint32_t> moved(origin_.size());
  std::uint32_t begin = 0;
  for (std::uint32_t v = 0; v + 1 < start.size(); ++v) {
    const std::uint32_t end = start[v];
    detail::sort_bucket(keys.data() + begin, end - begin, std::less<Key>());
    for (std::uint32_t at = begin; at < end; ++at) {
      const std::uint32_t t = keys[at].t, r = rotation[t];
      moved[3 * t + r] = 3 * at;
      moved[3 * t + (r + 1) % 3] = 3 * at + 1;
      moved[3 * t + (r + 2) % 3] = 3 * at + 2;
    }
    begin = end;
  }
  std::vector<std::uint8_t>().swap(rotation);
  begin = 0;
  for (std::uint32_t v = 0; v + 1 < start.size(); ++v) {
    for (std::uint32_t at = begin; at < start[v]; ++at) {
      origin_[3 * at] = v;
      origin_[3 * at + 1] = keys[at].b;
      origin_[3 * at + 2] = keys[at].c;
    }
    begin = start[v];
  }
  std::vector<Key>().swap(keys);
  std::vector<std::uint32_t>().swap(start);
  // The twins in the old order: one scattered read and one scattered write per half-edge.
  std::vector<std::uint32_t> twin(twin_.size());
  for (std::uint32_t e = 0; e < twin_.size(); ++e) {
    const std::uint32_t f = twin_[e];
    twin[moved[e]] = f == kNone ? kNone : moved[f];
  }
  twin_.swap(twin);
  rebuild_outgoing();
}

void HalfEdgeMesh::rebuild_outgoing() {
  outgoing_.assign(points_.size(), kNone);
  boundary_vertex_.assign(points_.size(), 0);
  for (std::uint32_t e = 0; e < origin_.size(); ++e) {
    std::uint32_t v = origin_[e];
    if (outgoing_[v] == kNone) outgoing_[v] = e;
    if (twin_[e] == kNone) {
      boundary_vertex_[v] = 1;
      boundary_vertex_[origin_[next(e)]] = 1;
    }
  }
  // For a boundary vertex start the counter-clockwise walk at its outgoing boundary half-edge
  // (the most clockwise one), so that for_outgoing sees the whole fan.
  for (std::uint32_t e = 0; e < origin_.size(); ++e) {
    if (twin_[e] == kNone) outgoing_[origin_[e]] = e;
  }
}

std::vector<std::array<std::uint32_t, 3>> HalfEdgeMesh::triangles() const {
  std::vector<std::array<std::uint32_t, 3>> out(triangle_count());
  for (std::size_t t = 0; t < out.size(); ++t) out[t] = {origin_[3 * t], origin_[3 * t + 1], origin_[3 * t + 2]};
  return out;
}

std::vector<std::array<std::uint32_t, 3>> HalfEdgeMesh::triangle_neighbours() const {
  // Half-edge 3 t + j runs from corner j to corner j + 1: it is the edge opposite to corner j + 2.
  // (Sized by the twins: take() calls it after releasing the origins.)
  std::vector<std::array<std::uint32_t, 3>> out(twin_.size() / 3);
  for (std::uint32_t t = 0; t < out.size(); ++t) {
    for (std::uint32_t j = 0; j < 3; ++j) {
      const std::uint32_t f = twin_[3 * t + j];
      out[t][(j + 2) % 3] = f == kNone ? kNone : f / 3;
    }
  }
  return out;
}

HalfEdgeMesh::Parts HalfEdgeMesh::take() {
  Parts parts;
  parts.triangles = triangles();
  std::vector<std::uint32_t>().swap(origin_);
  std::vector<std::uint32_t>().swap(outgoing_);
  std::vector<std::uint8_t>().swap(boundary_vertex_);
  parts.neighbours = triangle_neighbours();
  std::vector<std::uint32_t>().swap(twin_);
  parts.points = std::move(points_);
  points_.clear();
  return parts;
}

void HalfEdgeMesh::flip(std::uint32_t e) {
  std::uint32_t f = twin_[e];
  FRONTMESH_ASSERT(f != kNone);
  std::uint32_t e1 = next(e), e2 = prev(e), f1 = next(f), f2 = prev(f);
  std::uint32_t a = origin_[e], b = origin_[f], c = origin_[e2], d = origin_[f2];
  std::uint32_t te1 = twin_[e1], te2 = twin_[e2], tf1 = twin_[f1], tf2 = twin_[f2];
  // (a, b, c), (b, a, d)  ->  (c, a, d) in e's slots, (d, b, c) in f's slots.
  origin_[e] = c; origin_[e1] = a; origin_[e2] = d;
  origin_[f] = d; origin_[f1] = b; origin_[f2] = c;
  auto link = [this](std::uint32_t x, std::uint32_t y) {
    twin_[x] = y;
    if (y != kNone) twin_[y] = x;
  };
  link(e, te2);   // c -> a
  link(e1, tf1);  // a -> d
  link(e2, f2);   // d -> c  /  c -> d
  link(f, tf2);   // d -> b
  link(f1, te1);  // b -> c
  // Keep the outgoing half-edges valid (and boundary vertices starting after their boundary).
  auto fix = [this](std::uint32_t v, std::uint32_t candidate) {
    if (!boundary_vertex_[v]) {
      outgoing_[v] = candidate;
      return;
    }
    std::uint32_t o = outgoing_[v];
    if (origin_[o] != v || twin_[o] != kNone) {
      // Find the outgoing boundary half-edge again by turning clockwise from the candidate.
      std::uint32_t x = candidate;
      while (twin_[x] != kNone) x = next(twin_[x]);
      outgoing_[v] = x;
    }
  };
  fix(a, e1);
  fix(b, f1);
  fix(c, e);
  fix(d, f);
}

bool HalfEdgeMesh::locally_delaunay(std::uint32_t e) const {
  std::uint32_t f = twin_[e];
  if (f == kNone) return true;
  Vec2 a = points_[origin_[e]], b = points_[origin_[next(e)]], c = points_[origin_[prev(e)]];
  Vec2 d = points_[origin_[prev(f)]];
  return in_circle(a, b, c, d) != Sign::positive;
}

std::size_t HalfEdgeMesh::make_delaunay(int threads, std::vector<std::uint32_t>* flipped) {
  // Only the edges that fail start the flips (usually few or none). The tests read the mesh
  // only, so chunks of edges are tested on threads; the failing edges are then flipped in edge
  // order, the same whatever the number of threads.
  constexpr std::size_t kChunk = std::size_t{1} << 16;
  const std::size_t chunks = detail::chunk_count(origin_.size(), kChunk);
  std::vector<std::vector<std::uint32_t>> failing(chunks);
  // The tests of a chunk go in blocks to detail::incircle_signs (the signs of in_circle, as
  // locally_delaunay asks them), and the failing edges are kept in edge order.
  detail::for_chunks(chunks, detail::worker_count(threads, chunks), [&](std::size_t c, std::size_t) {
    constexpr std::size_t kBlock = 256;
    alignas(16) double coordinates[8][kBlock];
    std::uint32_t edges[kBlock];
    Sign signs[kBlock];
    std::size_t m = 0;
    auto test_block = [&] {
      detail::incircle_signs({coordinates[0], coordinates[1], coordinates[2], coordinates[3], coordinates[4],
                              coordinates[5], coordinates[6], coordinates[7]},
                             m, signs);
      for (std::size_t i = 0; i < m; ++i) {
        if (signs[i] == Sign::positive) failing[c].push_back(edges[i]);
      }
      m = 0;
    };
    const std::uint32_t first = static_cast<std::uint32_t>(c * kChunk);
    const std::uint32_t last = static_cast<std::uint32_t>(std::min(origin_.size(), (c + 1) * kChunk));
    // A block of half-edges at a time: first the ones to test (an edge on its smaller half-edge),
    // picked without a branch (which half of a pair comes first is as good as random, so a branch
    // on it is mispredicted about every other time); then their quads.
    for (std::uint32_t begin = first; begin < last; begin += kBlock) {
      const std::uint32_t end = std::min<std::uint32_t>(last, begin + kBlock);
      for (std::uint32_t e = begin; e < end; ++e) {
        const std::uint32_t f = twin_[e];
        edges[m] = e;
        // The twin's apex, read by the second loop, is far in memory: asked for now.
        __builtin_prefetch(&origin_[prev(f != kNone ? f : e)]);
        m += static_cast<std::size_t>((f != kNone) & (f > e));
      }
      for (std::size_t i = 0; i < m; ++i) {
        const std::uint32_t e = edges[i], f = twin_[e];
        // As locally_delaunay(e): d, opposite to e's edge in f's triangle, against the circle of e's.
        const Vec2 a = points_[origin_[e]], b = points_[origin_[next(e)]], apex = points_[origin_[prev(e)]];
        const Vec2 d = points_[origin_[prev(f)]];
        coordinates[0][i] = a.x;
        coordinates[1][i] = a.y;
        coordinates[2][i] = b.x;
        coordinates[3][i] = b.y;
        coordinates[4][i] = apex.x;
        coordinates[5][i] = apex.y;
        coordinates[6][i] = d.x;
        coordinates[7][i] = d.y;
      }
      test_block();
    }
  });
  std::vector<std::uint32_t> stack;
  for (const std::vector<std::uint32_t>& f : failing) stack.insert(stack.end(), f.begin(), f.end());
  return lawson(stack, flipped);
}

std::size_t HalfEdgeMesh::make_delaunay_around(const std::vector<std::uint32_t>& vertices, int threads,
                                               std::vector<std::uint32_t>* flipped) {
  // Many vertices: every edge is tested, in memory order (faster than the stars' edges then).
  if (8 * vertices.size() > vertex_count()) return make_delaunay(threads, flipped);
  // Each edge once: neighbouring stars share their spokes and rims. An edge is marked on its
  // smaller half-edge.
  std::vector<std::uint8_t> queued(origin_.size(), 0);
  std::vector<std::uint32_t> stack;
  stack.reserve(6 * vertices.size());
  auto push = [&](std::uint32_t e) {
    std::uint32_t f = twin_[e];
    if (f == kNone) return;
    std::uint32_t key = std::min(e, f);
    if (queued[key]) return;
    queued[key] = 1;
    stack.push_back(e);
  };
  for (std::uint32_t v : vertices) {
    for_outgoing(v, [&](std::uint32_t e) {
      push(e);
      push(next(e));
    });
  }
  return lawson(stack, flipped);
}

std::size_t HalfEdgeMesh::lawson(std::vector<std::uint32_t>& stack, std::vector<std::uint32_t>* flipped) {
  std::size_t flips = 0;
  while (!stack.empty()) {
    std::uint32_t e = stack.back();
    stack.pop_back();
    if (locally_delaunay(e)) continue;
    std::uint32_t f = twin_[e];
    if (flipped) flipped->insert(flipped->end(), {origin_[e], origin_[f], origin_[prev(e)], origin_[prev(f)]});
    flip(e);
    ++flips;
    // The quadrilateral's four sides, which the flip may have spoilt: c -> a and a -> d in e's
    // slots, d -> b and b -> c in f's (prev(e) and prev(f) hold the new diagonal).
    for (std::uint32_t x : {e, next(e), f, next(f)}) {
      if (twin_[x] != kNone) stack.push_back(x);
    }
  }
  return flips;
}

void HalfEdgeMesh::check() const {
  for (std::uint32_t e = 0; e < origin_.size(); ++e) {
    std::uint32_t f = twin_[e];
    if (f != kNone && (twin_[f] != e || origin_[f] != origin_[next(e)] || origin_[next(f)] != origin_[e])) {
      throw InternalError(fmt::format("half-edge {} and its twin {} do not match", e, f));
    }
  }
  for (std::uint32_t t = 0; t < triangle_count(); ++t) {
    Vec2 a = points_[origin_[3 * t]], b = points_[origin_[3 * t + 1]], c = points_[origin_[3 * t + 2]];
    if (orientation(a, b, c) != Sign::positive) {
      throw InternalError(fmt::format("triangle {} ({}, {}, {}) is not counter-clockwise", t, origin_[3 * t],
                                      origin_[3 * t + 1], origin_[3 * t + 2]));
    }
  }
}

}  // namespace frontmesh
