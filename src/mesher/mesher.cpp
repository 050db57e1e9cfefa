// The pipeline. See mesher.h.
#include "frontmesh/mesher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "core/parallel.h"
#include "delaunay/incremental_order.h"
#include "mesh/edge_order.h"
#include "mesher/prediction.h"
#include "frontmesh/boundary.h"
#include "frontmesh/delaunay.h"
#include "frontmesh/front.h"
#include "frontmesh/halfedge.h"
#include "frontmesh/smooth.h"

namespace frontmesh {

namespace {

using detail::local_surface;
using detail::LocalSurface;
using detail::predicted_triangles;

constexpr int kDefaultSmoothing = 5;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Gmsh's Mesh.MeshSizeExtendFromBoundary: the point sizes at the boundary nodes, interpolated
// linearly on the triangulation of the boundary nodes of each surface.
// The raw point size at each boundary node (nodes without one: the largest size given, so they
// do not refine).
std::vector<double> boundary_point_sizes(const Model& model, const BoundaryMesh& boundary, const SizeField& size) {
  std::vector<double> values(boundary.nodes.size(), 0.0);
  for (std::size_t v = 0; v < boundary.nodes.size(); ++v) {
    const NodeEntity& e = boundary.node_entity[v];
    values[v] = e.dim == 0 ? size.point_size(e.tag) : size.point_size_on_curve(model.curve(e.tag), e.u);
  }
  double largest = *std::max_element(values.begin(), values.end());
  for (double& v : values) {
    if (!(v > 0.0)) v = largest;
  }
  return values;
}

std::shared_ptr<const Field> boundary_extension(const Model& model, const BoundaryMesh& boundary,
                                                std::vector<double> values) {
  std::vector<Triangle> triangles;
  for (const PlaneSurface& surface : model.surfaces()) {
    LocalSurface local = local_surface(model, boundary, surface.id);
    for (const Triangle& t : triangulate_incremental(local.points, local.loops)) {
      triangles.push_back({local.global[t[0]], local.global[t[1]], local.global[t[2]]});
    }
  }
  return make_mesh_field(boundary.nodes, triangles, std::move(values), "the point sizes extended from the boundary");
}

// What one surface's stages (2)-(4) produce, in the surface's local numbering: the boundary
// nodes first (global[v] their global number), then the interior points.
struct SurfaceResult {
  std::vector<std::uint32_t> global;
  std::size_t boundary_count = 0;
  std::vector<Vec2> points;
  std::vector<Triangle> triangles;
  // Per triangle, the triangle of this surface across each edge (Mesh::neighbours' convention,
  // local ids, kNone on the surface's boundary); empty when there were no half-edges to read
  // (not smoothed, and not from the front's own triangles).
  std::vector<Triangle> neighbours;
  std::size_t interior_points = 0;
  int front_pieces = 1;
  double seconds_front = 0, seconds_triangulate = 0, seconds_smooth = 0;
};

struct SurfaceJob {
  const Model& model;
  const BoundaryMesh& boundary;
  const Options& options;
  int sweeps;
  FrontOptions front_options;
  int stage_threads;  // threads inside a surface's stages: --threads when one surface runs at a time
};

SurfaceResult mesh_surface(const SurfaceJob& job, const PlaneSurface& surface, const SizeField& size,
                           const RunMonitor& monitor) {
  LocalSurface local = local_surface(job.model, job.boundary, surface.id);
  SurfaceResult r;
  r.global = std::move(local.global);
  r.boundary_count = r.global.size();
  std::vector<Vec2>& points = local.points;

  auto stage = std::chrono::steady_clock::now();
  FrontOptions front_options = job.front_options;
  front_options.monitor = &monitor;
  front_options.threads = job.stage_threads;
  front_options.keep_triangles = job.options.triangulator == Triangulator::front;
  InteriorPoints interior = place_interior_points(points, local.loops, size, front_options);
  r.seconds_front = seconds_since(stage);
  r.interior_points = interior.points.size();
  r.front_pieces = interior.stats.pieces;
  // Interior points in Hilbert order: neighbours in the mesh are near each other in memory,
  // which the later stages (and solvers reading the mesh) run faster on.
  std::vector<std::uint32_t> order = detail::insertion_order(interior.points, 0, false);
  points.reserve(points.size() + order.size());
  for (std::uint32_t i : order) points.push_back(interior.points[i]);
  r.global.resize(points.size(), kNone);
  FrontTriangulation formed = std::move(interior.triangulation);
  if (job.options.triangulator == Triangulator::front) {
    // The formed triangles' nodes in the new order.
    std::vector<std::uint32_t> renumbered(order.size());
    for (std::uint32_t at = 0; at < order.size(); ++at) renumbered[order[at]] = static_cast<std::uint32_t>(r.boundary_count + at);
    auto renumber = [&](std::uint32_t& v) {
      if (v >= r.boundary_count) v = renumbered[v - r.boundary_count];
    };
    for (std::uint32_t& v : formed.origin) renumber(v);
    for (FrontTriangulation::Open& o : formed.open) {
      renumber(o.a);
      renumber(o.b);
    }
  }
  interior = {};
  std::vector<std::uint32_t>().swap(order);

  stage = std::chrono::steady_clock::now();
  monitor.check("the triangulation", points.size());
  // Triangulator::front: the half-edge mesh itself, unless its triangles do not check out (then,
  // as for incremental, the points are triangulated again).
  std::optional<HalfEdgeMesh> from_front;
  if (job.options.triangulator == Triangulator::front) {
    from_front = delaunay_from_front(points, std::move(formed), local.loops, job.stage_threads);
  }
  if (!from_front) {
    r.triangles = job.options.triangulator == Triangulator::frontal
                      ? triangulate_frontal(points, local.loops, nullptr, &monitor)
                      : triangulate_incremental(points, local.loops);
    // Triangles by their smallest node, then the next: the same locality for the half-edges.
    for (Triangle& t : r.triangles) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    detail::sort_by_first_node(r.triangles, points.size());
  }
  r.seconds_triangulate = seconds_since(stage);

  stage = std::chrono::steady_clock::now();
  if (from_front && job.sweeps == 0) {
    HalfEdgeMesh::Parts parts = from_front->take();
    r.triangles = std::move(parts.triangles);
    r.neighbours = std::move(parts.neighbours);
    points = std::move(parts.points);
  } else if (job.sweeps > 0) {
    // The points and triangles live in the half-edge copy while it is smoothed (a lower peak).
    HalfEdgeMesh working = from_front ? std::move(*from_front) : HalfEdgeMesh(std::move(points), std::move(r.triangles));
    from_front.reset();
    r.triangles = {};
    SmoothOptions smooth_options;
    smooth_options.sweeps = job.sweeps;
    smooth_options.monitor = &monitor;
    smooth_options.size = &size;
    smooth_options.threads = job.stage_threads;
    smooth(working, smooth_options);
    HalfEdgeMesh::Parts smoothed = working.take();
    r.triangles = std::move(smoothed.triangles);
    r.neighbours = std::move(smoothed.neighbours);
    points = std::move(smoothed.points);
  }
  r.seconds_smooth = seconds_since(stage);
  r.points = std::move(points);
  return r;
}

// Appends part to out (moved when out is empty) and releases part: each part is freed once
// merged, for a lower peak.
template <class T>
void append_released(std::vector<T>& out, std::vector<T>& part) {
  if (out.empty()) {
    out = std::move(part);
  } else {
    out.insert(out.end(), part.begin(), part.end());
  }
  std::vector<T>().swap(part);
}

// Bytes the process may still use: MemAvailable from /proc/meminfo, lowered to the cgroup's
// memory.max less its current use when that is smaller. 0 when unknown (no refusal then).
double available_memory_bytes() {
  double available = 0.0;
  if (std::FILE* f = std::fopen("/proc/meminfo", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f)) {
      unsigned long long kib = 0;
      if (std::sscanf(line, "MemAvailable: %llu kB", &kib) == 1) available = 1024.0 * static_cast<double>(kib);
    }
    std::fclose(f);
  }
  auto read_number = [](const char* path) -> double {
    double value = 0.0;
    if (std::FILE* f = std::fopen(path, "r")) {
      unsigned long long n = 0;
      if (std::fscanf(f, "%llu", &n) == 1) value = static_cast<double>(n);  // "max" reads as nothing
      std::fclose(f);
    }
    return value;
  };
  double cgroup_max = read_number("/sys/fs/cgroup/memory.max");
  if (cgroup_max > 0.0) {
    double room = cgroup_max - read_number("/sys/fs/cgroup/memory.current");
    if (room > 0.0 && (available == 0.0 || room < available)) available = room;
  }
  return available;
}

void refuse_if_too_large(const Options& options, double predicted_triangles) {
  constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
  double needed = predicted_triangles * kBytesPerTriangle;
  bool from_machine = !(options.max_memory_gib > 0.0);
  double limit = from_machine ? available_memory_bytes() : options.max_memory_gib * kGiB;
  if (limit > 0.0 && needed > limit) {
    throw LimitExceeded(fmt::format(
        "the mesh would need about {:.3g} GiB of memory ({:.3g} predicted triangles at about {:.0f} bytes each), "
        "more than the {:.3g} GiB {}; use a larger size (e.g. --size-factor){}",
        needed / kGiB, predicted_triangles, kBytesPerTriangle, limit / kGiB,
        from_machine ? "available on this machine" : "allowed by --max-memory",
        from_machine ? "" : " or raise --max-memory"));
  }
}

}  // namespace

const char* triangulator_name(Triangulator t) {
  switch (t) {
    case Triangulator::frontal: return "frontal";
    case Triangulator::incremental: return "incremental";
    case Triangulator::front: return "front";
  }
  return "?";
}

MeshResult mesh(const Model& model, const Options& options) {
  auto start = std::chrono::steady_clock::now();
  RunMonitor monitor(options.time_limit, options.progress);
  MeshResult result;
  validate(model);
  SizeOverrides overrides;
  overrides.factor = options.size_factor;
  overrides.expression = options.size_expression;
  overrides.field = options.size_field;
  overrides.size_from = options.size_from;
  overrides.gradation = options.gradation;
  SizeField size = SizeField::from_model(model, overrides);
  result.stats.seconds_validate = seconds_since(start);

  auto stage = std::chrono::steady_clock::now();
  BoundaryMesh boundary = discretize_boundary(model, size);
  result.stats.seconds_boundary = seconds_since(stage);
  result.stats.boundary_nodes = boundary.nodes.size();
  if (options.boundary_only) {
    result.mesh = boundary_mesh_to_mesh(model, boundary);
    result.size = std::move(size);
    result.stats.seconds_total = seconds_since(start);
    return result;
  }

  Mesh& out = result.mesh;
  out = boundary_mesh_to_mesh(model, boundary);
  int sweeps = options.smooth >= 0 ? options.smooth : (model.smoothing >= 0 ? model.smoothing : kDefaultSmoothing);
  result.stats.smoothing_sweeps = sweeps;
  FrontOptions front_options;
  front_options.strategy = options.strategy;
  front_options.seed = options.seed;
  front_options.piece_triangles = options.piece_triangles;
  front_options.monitor = &monitor;
  // The predicted size of the mesh, checked against --max-elements and the memory before any
  // work is done (with point sizes: before their extension is built, which is costly for huge
  // meshes. The extension interpolates the same point sizes on the same triangulation of the
  // boundary nodes, so only a gradation, which lowers sizes, needs the count again.)
  auto refuse_if_predicted_too_large = [&](double predicted) {
    if (predicted > options.max_elements) {
      throw LimitExceeded(fmt::format(
          "the mesh would have about {:.3g} triangles (the integral of dA / (sqrt(3)/4 rho^2) over the domain), "
          "more than --max-elements {:.3g}; use a larger size (e.g. --size-factor) or raise --max-elements",
          predicted, options.max_elements));
    }
    refuse_if_too_large(options, predicted);
  };
  double predicted = -1.0;
  if (size.needs_boundary_extension()) {
    std::vector<double> point_sizes = boundary_point_sizes(model, boundary, size);
    predicted = predicted_triangles(model, boundary, size, &point_sizes);
    refuse_if_predicted_too_large(predicted);
    size.set_boundary_extension(boundary_extension(model, boundary, std::move(point_sizes)));
  }
  if (predicted < 0.0 || size.gradation() > 0.0) {
    predicted = predicted_triangles(model, boundary, size);
    refuse_if_predicted_too_large(predicted);
  }
  result.stats.predicted_triangles = predicted;
  // Stages (2)-(4) per surface: independent, so on --threads workers, each with its own copy of
  // the size field (a field may keep a walk hint) and of the monitor (only the first reports
  // progress). The results are merged in surface order: the mesh does not depend on the threads.
  const std::vector<PlaneSurface>& surfaces = model.surfaces();
  std::vector<SurfaceResult> parts(surfaces.size());
  const std::size_t workers = detail::worker_count(options.threads, surfaces.size());
  SurfaceJob job{model, boundary, options, sweeps, front_options, workers == 1 ? options.threads : 1};
  std::vector<SizeField> sizes(workers - 1, size);  // worker w > 0 uses sizes[w - 1]
  std::vector<RunMonitor> monitors(workers - 1, monitor.without_progress());
  detail::for_chunks(surfaces.size(), workers, [&](std::size_t i, std::size_t worker) {
    parts[i] = worker == 0 ? mesh_surface(job, surfaces[i], size, monitor)
                           : mesh_surface(job, surfaces[i], sizes[worker - 1], monitors[worker - 1]);
  });
  std::size_t interior_nodes = 0;
  for (const SurfaceResult& part : parts) interior_nodes += part.points.size() - part.boundary_count;
  // The neighbours within each surface come from its half-edges when every surface has them;
  // only the edges the surfaces share are then paired here.
  const bool neighbours_from_parts = std::all_of(parts.begin(), parts.end(), [](const SurfaceResult& part) {
    return part.neighbours.size() == part.triangles.size();
  });
  out.points.reserve(out.points.size() + interior_nodes);
  out.node_entity.reserve(out.node_entity.size() + interior_nodes);
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    SurfaceResult& part = parts[i];
    std::vector<std::uint32_t>& global = part.global;
    for (std::size_t v = part.boundary_count; v < part.points.size(); ++v) {
      global[v] = static_cast<std::uint32_t>(out.points.size());
      out.points.push_back(part.points[v]);
      out.node_entity.push_back({2, surfaces[i].id, 0.0});
    }
    std::vector<Vec2>().swap(part.points);  // each part is released once merged: a lower peak
    // Smoothing may not move boundary nodes, so the shared nodes agree between surfaces.
    for (Triangle& t : part.triangles) t = {global[t[0]], global[t[1]], global[t[2]]};
    const std::uint32_t base = static_cast<std::uint32_t>(out.triangles.size());
    append_released(out.triangles, part.triangles);
    if (neighbours_from_parts) {
      for (Triangle& n : part.neighbours) {
        for (std::uint32_t& t : n) t = t == kNone ? kNone : t + base;
      }
      append_released(out.neighbours, part.neighbours);
    } else {
      std::vector<Triangle>().swap(part.neighbours);
    }
    std::vector<std::uint32_t>().swap(global);
    out.triangle_surface.resize(out.triangles.size(), surfaces[i].id);
    result.stats.seconds_front += part.seconds_front;
    result.stats.seconds_triangulate += part.seconds_triangulate;
    result.stats.seconds_smooth += part.seconds_smooth;
    result.stats.interior_points += part.interior_points;
    result.stats.front_pieces = std::max(result.stats.front_pieces, part.front_pieces);
  }
  // Surfaces do not overlap (validate), so an edge inside a surface is in no other triangle: the
  // open edges are the only ones left to pair, and the table is compute_neighbours' (tested).
  if (neighbours_from_parts) {
    out.complete_neighbours();
  } else {
    out.compute_neighbours();
  }
  result.size = std::move(size);
  result.stats.seconds_total = seconds_since(start);
  return result;
}

}  // namespace frontmesh
