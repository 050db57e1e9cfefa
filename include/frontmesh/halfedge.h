// frontmesh halfedge: the working triangulation, three half-edges per triangle in flat arrays.
//
//   half-edge e = 3 t + k  (k = 0, 1, 2) runs from origin(e) to origin(next(e)) inside
//   triangle t, counter-clockwise; twin(e) is the opposite half-edge in the neighbouring
//   triangle, or kNone on the boundary of the triangulated region (a constrained edge).
//
//                 c                    next(e) = e + 1 (or e - 2 when k = 2)
//               /   \                  prev(e) = e - 1 (or e + 2 when k = 0)
//        prev(e)     next(e)
//             /  t    \                Around a vertex v, e <- twin(prev(e)) turns
//            a -- e -> b               counter-clockwise through its outgoing half-edges.
//             \  t'   /
//              twin(e)
//                 d
//
// No pointers between elements, no allocation per element; the integer e gives the neighbour
// and its edge at once, so flips need no search (the delaunator layout).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "frontmesh/core.h"
#include "frontmesh/mesh.h"

namespace frontmesh {

class HalfEdgeMesh {
 public:
  HalfEdgeMesh() = default;
  // Builds the twins from counter-clockwise triangles (an edge in more than two triangles, or
  // twice in the same direction, is an InternalError). The triangles are taken by value and freed
  // once copied, before the twins are paired: a caller that moves them in does not hold them
  // through the construction's peak.
  HalfEdgeMesh(std::vector<Vec2> points, std::vector<std::array<std::uint32_t, 3>> triangles);
  // From half-edges already paired, in this layout (origin[3 t + k], twin[e] or kNone). The
  // caller vouches for them; check() verifies.
  HalfEdgeMesh(std::vector<Vec2> points, std::vector<std::uint32_t> origin, std::vector<std::uint32_t> twin);

  // Renumbers the triangles as the constructor from triangles numbers them when they come
  // rotated to start at their smallest node and in lexicographic order (what
  // detail::sort_by_first_node gives): the same mesh with the same numbering as built that way,
  // without pairing the twins again.
  void sort_triangles();

  static constexpr std::uint32_t next(std::uint32_t e) { return e % 3 == 2 ? e - 2 : e + 1; }
  static constexpr std::uint32_t prev(std::uint32_t e) { return e % 3 == 0 ? e + 2 : e - 1; }

  std::size_t triangle_count() const { return origin_.size() / 3; }
  std::size_t vertex_count() const { return points_.size(); }
  std::uint32_t origin(std::uint32_t e) const { return origin_[e]; }
  std::uint32_t target(std::uint32_t e) const { return origin_[next(e)]; }
  std::uint32_t twin(std::uint32_t e) const { return twin_[e]; }
  // One outgoing half-edge of v (for a boundary vertex: its outgoing boundary half-edge, the most
  // clockwise one, so a counter-clockwise walk covers the whole fan), or kNone for a vertex in no
  // triangle.
  std::uint32_t outgoing(std::uint32_t v) const { return outgoing_[v]; }
  bool on_boundary(std::uint32_t v) const { return boundary_vertex_[v] != 0; }

  Vec2 point(std::uint32_t v) const { return points_[v]; }
  void move(std::uint32_t v, Vec2 p) { points_[v] = p; }
  const std::vector<Vec2>& points() const { return points_; }

  // Counter-clockwise triangles.
  std::vector<std::array<std::uint32_t, 3>> triangles() const;
  // For triangles(): [t][k] is the triangle across the edge opposite to corner k, or kNone where
  // that edge has no twin (Mesh::neighbours' convention), read off the twins.
  std::vector<std::array<std::uint32_t, 3>> triangle_neighbours() const;

  // The points, triangles() and triangle_neighbours(), moved out: each array of the mesh is
  // released as soon as it has been read, so the peak is the mesh and one array of triangles
  // (as for triangles() alone). The mesh is left empty.
  struct Parts {
    std::vector<Vec2> points;
    std::vector<std::array<std::uint32_t, 3>> triangles, neighbours;
  };
  Parts take();

  // Flips the edge of e (it must have a twin): triangles (a, b, c) and (b, a, d) become
  // (c, a, d) and (d, b, c). The caller makes sure the quadrilateral a d b c is convex.
  void flip(std::uint32_t e);
  // Edge e is locally Delaunay: no twin, or the opposite point d is not strictly inside the
  // circle of (a, b, c) (exact in-circle test).
  bool locally_delaunay(std::uint32_t e) const;
  // Lawson's flips until every edge is locally Delaunay; edges without a twin never flip.
  // Returns the number of flips. The edges are tested on up to `threads` threads (0 = all
  // cores); the result does not depend on the count.
  // When `flipped` is given, the four corners of each flip are appended to it (the vertices whose
  // stars changed; a vertex may appear more than once).
  std::size_t make_delaunay(int threads = 1, std::vector<std::uint32_t>* flipped = nullptr);
  // The same, starting from the edges of the stars of the given vertices only (after moving
  // them: a move can only spoil the edges of the moved vertex's star). When they are more than
  // an eighth of the vertices, every edge is tested instead (make_delaunay).
  std::size_t make_delaunay_around(const std::vector<std::uint32_t>& vertices, int threads = 1,
                                   std::vector<std::uint32_t>* flipped = nullptr);

  // Calls f(e) for every outgoing half-edge of v, counter-clockwise.
  template <class F>
  void for_outgoing(std::uint32_t v, F&& f) const {
    std::uint32_t start = outgoing_[v];
    if (start == kNone) return;
    std::uint32_t e = start;
    do {
      f(e);
      std::uint32_t t = twin_[prev(e)];
      if (t == kNone) break;
      e = t;
    } while (e != start);
  }

  // Structural invariants (twins symmetric, triangles counter-clockwise under exact orient2d);
  // throws InternalError with the first violation. For tests and debug checks.
  void check() const;

 private:
  void rebuild_outgoing();
  std::size_t lawson(std::vector<std::uint32_t>& stack, std::vector<std::uint32_t>* flipped);
  std::vector<Vec2> points_;
  std::vector<std::uint32_t> origin_, twin_, outgoing_;
  std::vector<std::uint8_t> boundary_vertex_;
};

}  // namespace frontmesh
