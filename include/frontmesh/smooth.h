// frontmesh smooth: stage (4) of the pipeline, Laplacian smoothing with Delaunay flips.
//
// A sweep visits the interior vertices in order and moves each towards the centroid of its
// neighbours (Gauss-Seidel; on large meshes block by block, in an order of the blocks that lets
// threads share a pass). A move is taken whole if no triangle of the vertex's star inverts
// (exact orient2d) and the star's worst alpha does not drop; otherwise half of it is tried, then
// a quarter, else the vertex stays. After the sweeps, and after the ascent passes that follow
// them, Lawson's flips restore the Delaunay property (edges without a twin, the boundary, never
// flip), and after each worst-case pass around the vertices it moved. Boundary vertices never move.
#pragma once

#include <cstddef>

#include "frontmesh/halfedge.h"

namespace frontmesh {
class SizeField;
}

namespace frontmesh {

enum class SmoothTarget {
  centroid,     // the centroid of the neighbours (plain Laplacian)
  odt,       // the area-weighted mean of the star's circumcentres (optimal Delaunay triangulation)
  cvt,       // the centroid of the vertex's Voronoi cell (Lloyd)
};

struct SmoothOptions {
  SmoothTarget target = SmoothTarget::centroid;
  const SizeField* size = nullptr;  // density for SmoothTarget::cvt (1 / rho^4); may be null
  int sweeps = 5;             // number of sweeps (0 = none)
  bool delaunay_flips = true; // restore the Delaunay property (after the sweeps, the ascent, each worst-case pass)
  // Then, for vertices whose star's worst alpha is below the threshold, move to the position
  // that maximises it (compass search), for up to this many passes.
  int optimisation_passes = 8;
  // Gradient ascent of each star's mean alpha (after the sweeps, before the worst-case passes).
  int ascent_passes = 6;
  // Gradient steps per visit of an ascent pass. One: the neighbours move between visits anyway,
  // and four gave the same quality (the means of alpha and beta within 0.0003, their minima
  // within 0.002, on both shared cases and at 1e5 and 1e6 triangles) at about twice the star
  // evaluations.
  int ascent_steps = 1;
  // An ascent move shorter than this x the vertex's shortest edge does not make its neighbours
  // active for the next pass.
  double settle_distance = 0.01;
  double optimisation_threshold = 0.85;
  // Read the interior stars from a copy of their neighbour rings (one contiguous array) rather
  // than walking the half-edges; the same result either way, faster (smooth.cpp, Rings).
  bool star_rings = true;
  const RunMonitor* monitor = nullptr;  // polled per vertex (--time-limit)
  // Threads for the passes (0 = all cores). Blocks of vertices that share no edge move at once,
  // so the mesh is the same for every count (smooth.cpp, Passes).
  int threads = 1;
};

struct SmoothStats {
  int sweeps = 0;
  std::size_t moves = 0;     // whole moves
  std::size_t reduced = 0;   // shortened moves
  std::size_t skipped = 0;   // vertices left in place
  std::size_t flips = 0;
  std::size_t optimised = 0;  // vertices moved by the optimisation passes
  std::size_t ascended = 0;   // vertex moves of the ascent passes
};

SmoothStats smooth(HalfEdgeMesh& mesh, const SmoothOptions& options = {});

}  // namespace frontmesh
