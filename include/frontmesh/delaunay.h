// frontmesh delaunay: stage (3) of the pipeline, the constrained Delaunay triangulation of the
// boundary nodes and the interior points.
//
// triangulate_frontal() is the advancing-front Delaunay triangulation after S.H. Lo, "Delaunay
// triangulation of non-convex planar domains" (IJNME 28, 1989): the front starts as the boundary
// (the domain on the left of every segment) and, segment by segment (smallest first), the
// triangle is formed with the point on the left that is visible from the segment and whose circle
// through the segment contains no other visible point. The choice uses the exact predicates: a
// candidate x beats the current best c when incircle(a, b, c, x) > 0; among cocircular points the
// first found is kept, which is deterministic. Boundary segments are never crossed, so the result
// is the constrained Delaunay triangulation of the points (unique for points in general position).
//
// Preconditions: the loops are simple, do not cross each other, and are oriented with the domain
// on their left (as SurfaceBoundary provides); every other point lies strictly inside the domain.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "frontmesh/core.h"
#include "frontmesh/front.h"
#include "frontmesh/halfedge.h"

namespace frontmesh {

using Triangle = std::array<std::uint32_t, 3>;

struct FrontalStats {
  std::size_t triangles = 0;
  std::size_t searches_widened = 0;  // candidate searches that had to look further
};

// Triangles (counter-clockwise) over `points`, bounded by `loops`. Throws MeshingError if the
// front cannot be closed (which means the preconditions do not hold).
std::vector<Triangle> triangulate_frontal(const std::vector<Vec2>& points,
                                          const std::vector<std::vector<std::uint32_t>>& loops,
                                          FrontalStats* stats = nullptr, const RunMonitor* monitor = nullptr);

// --- incremental constrained Delaunay triangulation ----------------------------------------------
//
// triangulate_incremental() meets the same contract as triangulate_frontal() (same preconditions,
// the same constrained Delaunay triangulation; for points in general position the same triangle
// set) by the classic incremental method:
//  1. An enclosing triangle with three extra vertices of finite coordinates, placed a margin of
//     about one bounding-box size outside the points (and checked with the exact orient2d to hold
//     every point strictly inside). Finite, ordinary doubles keep every predicate exact with no
//     symbolic cases. Step 2 builds the exact Delaunay triangulation of the points plus these
//     three vertices, which differs from that of the points alone only in triangles near the
//     convex hull whose circle reaches an extra vertex. That does not matter: after step 3 every
//     unconstrained edge is locally Delaunay, so the triangles inside the loops (where the extra
//     vertices never are) form the constrained Delaunay triangulation of the domain, which that
//     local property characterizes.
//  2. Points inserted in a biased randomized insertion order (BRIO, Amenta-Choi-Rote 2003) with
//     every round sorted along a Hilbert curve; each is located by a remembering stochastic walk
//     (Devillers-Pion-Teillaud 2002) from the triangle of the previous insertion, then splits its
//     triangle (or, exactly on an edge, the two triangles of that edge) and Lawson's flips with
//     the exact incircle restore the Delaunay property (Guibas-Stolfi). A point equal to an
//     earlier one is a precondition violation: MeshingError naming both points.
//  3. Each loop edge missing from the triangulation is inserted by flipping the edges it crosses
//     (Sloan 1993), then Lawson's flips restore the Delaunay property around it; loop edges are
//     marked constrained and never flip. A point exactly on a loop edge, or crossing loops, are
//     precondition violations (MeshingError naming them).
//  4. A flood fill that stops at constrained edges, from the enclosing triangle's sides and from
//     the right side of every loop edge, finds the triangles outside the domain (beyond the outer
//     loop, inside holes, at the extra vertices); they are dropped and the rest is returned. A
//     loop edge whose left side is reached has misoriented loops (MeshingError).
// Working storage is the flat half-edge layout of halfedge.h (origin[3t+k], twin[e]) sized from
// the input once; points are copied in insertion order for locality. Deterministic: the BRIO
// rounds and the walk's coin flips come from fixed seeds.
struct IncrementalStats {
  std::size_t triangles = 0;            // triangles returned
  std::size_t walk_steps = 0;           // triangles crossed by the point-location walks
  std::size_t flips = 0;                // Lawson flips while inserting points
  std::size_t points_on_edges = 0;      // points that fell exactly on an edge (edge splits)
  std::size_t constraints_missing = 0;  // loop edges the points' Delaunay triangulation lacked
  std::size_t constraint_flips = 0;     // flips inserting those edges and restoring the property
};

// Triangles (counter-clockwise) over `points`, bounded by `loops`, as triangulate_frontal().
std::vector<Triangle> triangulate_incremental(const std::vector<Vec2>& points,
                                              const std::vector<std::vector<std::uint32_t>>& loops,
                                              IncrementalStats* stats = nullptr);

// --- the advancing front's own triangles ---------------------------------------------------------
//
// delaunay_from_front() makes the same constrained Delaunay triangulation from the triangles
// stage (2) formed (FrontOptions::keep_triangles), already paired into half-edges there:
//  1. The pockets no front closed (FrontTriangulation::open, usually none) are triangulated by
//     triangulate_incremental and joined to the rest.
//  2. The whole is checked to be a triangulation of the domain (every triangle counter-clockwise
//     by the exact orient2d, twins consistent, the half-edges without a twin exactly the loops'
//     edges, once each, every point a corner).
//  3. Lawson's flips with the exact incircle until every edge not on the boundary is locally
//     Delaunay, which makes it the constrained Delaunay triangulation (for points in general
//     position the one triangulate_incremental gives).
//  4. The triangles renumbered as HalfEdgeMesh's constructor numbers them, rotated and sorted
//     (HalfEdgeMesh::sort_triangles).
// The points are moved into the mesh. std::nullopt, with the points left as they were, when
// step 1 or 2 fails; the caller then triangulates the points itself.
struct FromFrontStats {
  std::size_t pocket_triangles = 0;  // triangles of step 1
  std::size_t flips = 0;             // of step 3
};

std::optional<HalfEdgeMesh> delaunay_from_front(std::vector<Vec2>& points, FrontTriangulation formed,
                                                const std::vector<std::vector<std::uint32_t>>& loops,
                                                int threads = 1, FromFrontStats* stats = nullptr);

}  // namespace frontmesh
