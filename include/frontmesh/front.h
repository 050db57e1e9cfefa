// frontmesh front: stage (2) of the pipeline, interior points by the advancing front technique.
//
// The front starts as the boundary segments, oriented with the domain on their left. Repeatedly
// one front segment AB is taken (by the strategy: the smallest first from the heap of the paper's
// Algorithms 1 and 2, at random, or first in first out) and a point is placed over it where the
// triangle ABP has the size rho asks for at P itself: |AP| = |BP| = d with d = rho(P), solved by
// a damped fixed-point iteration on the perpendicular bisector of AB. P is accepted only if the
// triangle ABP crosses no front segment, contains no front point, and P keeps a fraction of d
// away from every front point and segment; otherwise a nearby front point closes the segment
// instead. The front is updated (AB leaves; AP and PB join unless their reverses are on the
// front, which they then close). A quadtree over the active points and the live segments, with
// leaves following rho, keeps each query local. Only the points are kept, for stage (3) to
// triangulate, unless FrontOptions::keep_triangles asks for the triangles the front formed too
// (then stage (3) may flip those to Delaunay instead: Triangulator::front).
//
// Termination: every step forms a triangle of positive area inside the unmeshed region, or
// defers the segment; a segment deferred too often is set aside (it stays on the front as an
// obstacle). So the loop ends on every valid domain; set-aside pockets are triangulated by
// stage (3) without interior points.
//
// Large domains (FrontOptions::piece_triangles) are meshed in pieces: boxes whose fronts advance
// independently, each only where its steps stay inside its box, then one front closes the seams
// between them (docs/algorithms.md, stage 2). The points do not depend on the number of threads.
#pragma once

#include <cstdint>
#include <vector>

#include "frontmesh/core.h"
#include "frontmesh/sizing.h"

namespace frontmesh {

// Which front segment the advancing front takes next (stage 2).
enum class Strategy {
  heap,    // the smallest segment first, from the indexed binary heap (the paper's method)
  random,  // a segment chosen at random (seeded), the paper's comparison
  fifo,    // first in, first out
};

const char* strategy_name(Strategy s);

struct FrontOptions {
  Strategy strategy = Strategy::heap;
  std::uint64_t seed = 1;            // for Strategy::random
  double point_clearance = 0.65;     // a new point keeps this x d from every front point
  double segment_clearance = 0.45;   // ... and this x d from every front segment
  double size_clearance = 0.8;       // ... with d raised to this x rho(P) where rho(P) is larger
  double snap_radius = 0.55;         // a front point this x d from the ideal point is used instead
  double max_growth = 2.5;           // d is kept within [1/max_growth, max_growth] x |AB| ...
  double min_ratio = 0.62;           // ... and d >= min_ratio x |AB| (so the triangle exists)
  double size_sample_height = 0.5;   // rho is taken at this fraction of the new triangle's height
  int max_attempts = 4;              // a segment failing this many times is set aside
  // Pieces: a domain predicted to need at least twice this many triangles is cut into boxes of
  // at least this many each, as many as the largest power of two that allows (at most
  // kMaxPieces), of equal predicted counts. Their fronts advance independently, on up to
  // `threads` threads; one front then closes the seams between them. The points depend on the
  // pieces, never on the threads. 0: one front (the paper's method).
  double piece_triangles = 200e3;
  int threads = 1;                   // 0 = all cores
  // Record the triangles the fronts form (InteriorPoints::triangulation). The points do not
  // depend on it.
  bool keep_triangles = false;
  const RunMonitor* monitor = nullptr;  // polled in the loop (--time-limit)
};

struct FrontStats {
  std::size_t steps = 0;          // segments taken from the queue
  std::size_t points_added = 0;   // new interior points
  std::size_t closed_with_existing = 0;
  std::size_t deferred = 0;
  std::size_t set_aside = 0;      // segments given up
  std::size_t left_to_seams = 0;  // steps of a piece's front that would have looked beyond it
  int pieces = 1;                 // the fronts before the seams' (1: one front)
  std::size_t seam_steps = 0, seam_points = 0;  // of the seams' front (in the figures above too)
};

inline constexpr int kMaxPieces = 16;

// The triangles the fronts formed, as half-edges (halfedge.h's layout): half-edge e = 3 t + k of
// triangle t runs counter-clockwise from origin[e] to origin[next(e)]; twin[e] is the half-edge
// across it, kNone on the boundary and on the open segments. Node ids: the boundary nodes, then
// InteriorPoints::points.
struct FrontTriangulation {
  std::vector<std::uint32_t> origin, twin;
  // What no front closed (set-aside segments and the pockets they bound): segments a -> b with
  // the unmeshed region on their left and, on their right, the half-edge b -> a (kNone when the
  // segment is a boundary segment).
  struct Open {
    std::uint32_t a, b, right;
  };
  std::vector<Open> open;
};

struct InteriorPoints {
  std::vector<Vec2> points;  // the new points only
  FrontStats stats;
  FrontTriangulation triangulation;  // with FrontOptions::keep_triangles
};

// `points` are the boundary nodes; `loops` the boundary as closed node loops (indices into
// points), oriented with the domain on the left (outer counter-clockwise, holes clockwise).
InteriorPoints place_interior_points(const std::vector<Vec2>& points,
                                     const std::vector<std::vector<std::uint32_t>>& loops,
                                     const SizeField& size, const FrontOptions& options = {});

}  // namespace frontmesh
