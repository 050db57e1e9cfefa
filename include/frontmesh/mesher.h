// frontmesh mesher: the whole pipeline in one call.
//
//   validate -> size field -> (1) boundary -> (2) interior points by the advancing front ->
//   (3) triangulation -> (4) smoothing -> Mesh
//
// Each stage is also callable on its own (boundary.h, front.h, delaunay.h, smooth.h).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "frontmesh/front.h"
#include "frontmesh/geometry.h"
#include "frontmesh/mesh.h"
#include "frontmesh/sizing.h"

namespace frontmesh {

// Which triangulator makes stage (3); all give the constrained Delaunay triangulation.
enum class Triangulator {
  frontal,      // advancing-front Delaunay after S.H. Lo (the paper's stage 3)
  incremental,  // incremental insertion in Hilbert/BRIO order with Lawson flips
  front,        // stage (2)'s own triangles flipped to Delaunay (delaunay_from_front; default)
};

const char* triangulator_name(Triangulator t);

struct Options {
  Strategy strategy = Strategy::heap;  // --strategy
  std::uint64_t seed = 1;              // --seed, for Strategy::random
  Triangulator triangulator = Triangulator::front;  // --triangulator
  int smooth = -1;                     // --smooth N sweeps; -1 = the model's Mesh.Smoothing, else the default
  bool boundary_only = false;          // --boundary-only: stop after stage (1)
  double size_factor = 1.0;            // --size-factor: multiplies rho everywhere
  std::optional<std::string> size_expression;  // --size "EXPR": replaces the size specification
  std::shared_ptr<const Field> size_field;     // API (Python callables): replaces it too
  std::optional<std::string> size_from;        // --size-from FILE.msh: background mesh size, min'ed in
  std::optional<double> gradation;     // --gradation G: |grad h| <= G (0 = off; none: kDefaultGradation)
  int threads = 0;                     // --threads N: surfaces meshed in parallel (0 = all cores)
  // --piece-triangles T: stage (2) in pieces of at least T predicted triangles each
  // (from 2 T up), advanced independently (on threads) before one front closes the seams; 0 =
  // one front. The mesh depends on T, never on the threads. See FrontOptions::piece_triangles.
  double piece_triangles = 200e3;
  double max_elements = 200e6;         // --max-elements: refuse meshes predicted to be larger
  // Refuse, before meshing, a mesh whose predicted peak memory (predicted triangles times
  // kBytesPerTriangle) exceeds this many GiB; 0 = the memory available on the machine now
  // (MemAvailable, or the cgroup's limit when lower).
  double max_memory_gib = 0.0;         // --max-memory
  double time_limit = 0.0;             // --time-limit in seconds (0 = none): TimeLimitExceeded
  std::function<void(const Progress&)> progress;  // called from the stages' loops, at most every 0.2 s
};

// Peak memory per triangle of a whole run (measured: docs/benchmarks.md), for the refusal above.
inline constexpr double kBytesPerTriangle = 150.0;

// Times in seconds per stage, and counts, for the report.
struct MeshStats {
  double seconds_validate = 0, seconds_boundary = 0, seconds_front = 0, seconds_triangulate = 0,
         seconds_smooth = 0, seconds_total = 0;
  double predicted_triangles = 0;  // integral of dA / (sqrt(3)/4 rho^2)
  std::size_t boundary_nodes = 0, interior_points = 0;
  int smoothing_sweeps = 0;
  int front_pieces = 1;  // stage (2)'s pieces in the surface with the most (1: one front)
};

struct MeshResult {
  Mesh mesh;
  MeshStats stats;
  SizeField size;  // the size field the mesh was made for (for conformity and reports)
};

// Validates the model and meshes every plane surface (or only the curves, with boundary_only).
// Throws InputError subclasses for bad input and MeshingError when meshing fails.
MeshResult mesh(const Model& model, const Options& options = {});

}  // namespace frontmesh
