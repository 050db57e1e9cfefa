// The mesher's predicted triangle count and the per-surface numbering it shares with the mesher
// (private to the library).
#pragma once

#include <cstdint>
#include <vector>

#include "frontmesh/boundary.h"
#include "frontmesh/geometry.h"
#include "frontmesh/sizing.h"

namespace frontmesh::detail {

// A surface's boundary nodes renumbered from 0 (in loop order), with the map back.
struct LocalSurface {
  std::vector<std::uint32_t> global;  // local node -> global node
  std::vector<Vec2> points;
  std::vector<std::vector<std::uint32_t>> loops;
};

LocalSurface local_surface(const Model& model, const BoundaryMesh& boundary, int surface_id);

// How predicted_triangles asks for the sizes: in batches (the trees grown breadth first for 128
// top triangles at a time, at most 65,536 nodes of about 100 bytes, then summed depth first) or
// one at a time (the plain recursion); both give the same count, bit for bit.
enum class SizeQueries { batched, one_by_one };

// The predicted triangle count, the integral of dA / (sqrt(3)/4 rho^2), integrated over the
// triangulation of each surface's boundary nodes by recursive splitting into four where the
// one-point rule and the rule on the four children disagree (relative 1 %), with at most about
// four million size evaluations in all. With `point_sizes` (the raw lc per boundary node), the
// point sizes' extension is interpolated linearly in those very triangles, as the extension field
// will be: the count is known before that field (whose point location structure is costly for
// huge meshes) is built.
double predicted_triangles(const Model& model, const BoundaryMesh& boundary, const SizeField& size,
                           const std::vector<double>* point_sizes = nullptr,
                           SizeQueries queries = SizeQueries::batched);

}  // namespace frontmesh::detail
