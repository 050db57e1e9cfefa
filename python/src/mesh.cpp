// frontmesh.Mesh and the meshing functions mesh() / mesh_model().
//
// A Mesh owns the C++ MeshResult and never changes after it is made. Its index and coordinate
// arrays are read-only numpy views of the C++ vectors whose base is the Mesh object, so they stay
// valid for as long as any array is alive, whatever happens to the Mesh name. Index arrays are
// int32: the C++ uint32 indices read as int32 are the same numbers (meshes stay far below 2^31
// nodes, checked) and the C++ "no neighbour" (2^32 - 1) reads as -1. Arrays computed on demand
// (quality, node entities, physical tags per element) are fresh copies.
//
// Sizes: an expression string goes to the mesher as Options::size_expression (the command
// line's --size); a number is a constant expression; a callable is sampled in batches on an
// adaptive quadtree (sampled_size.h) before meshing, so the mesher itself never calls Python and
// always runs with the GIL released.
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "frontmesh/io.h"
#include "frontmesh/mesher.h"
#include "frontmesh/quality.h"
#include "run_mesh.h"
#include "sampled_size.h"

namespace frontmesh::python {

namespace {

using namespace pybind11::literals;

struct MeshHandle {
  MeshResult result;
  Options options;
  std::string input_path;  // "" for a built model
  // The size callable's sampling, when there was one.
  bool sampled = false;
  std::size_t size_samples = 0, size_calls = 0;
  int size_levels = 0;
};

static_assert(sizeof(Vec2) == 2 * sizeof(double));
static_assert(sizeof(std::array<std::uint32_t, 3>) == 3 * sizeof(std::uint32_t));
static_assert(sizeof(std::array<std::uint32_t, 2>) == 2 * sizeof(std::uint32_t));

// A read-only view of `data` kept alive by `owner`.
py::array view(py::handle owner, const py::dtype& dtype, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides, const void* data) {
  py::array a = data != nullptr ? py::array(dtype, shape, strides, data, owner)
                                : py::array(dtype, shape, strides);
  a.attr("setflags")("write"_a = false);
  return a;
}

template <class T, class F>
py::array_t<T> column(std::size_t n, F value) {
  py::array_t<T> a(static_cast<py::ssize_t>(n));
  T* out = a.mutable_data();
  for (std::size_t k = 0; k < n; ++k) out[k] = value(k);
  return a;
}

// The first physical tag of every entity (dim, tag); 0 when it is in no group.
int first_physical(const Mesh& mesh, int dim, int tag) {
  for (const MeshEntity& e : mesh.entities) {
    if (e.dim == dim && e.tag == tag) return e.physical_tags.empty() ? 0 : e.physical_tags.front();
  }
  return 0;
}

py::array_t<std::int32_t> element_physical(const Mesh& mesh, int dim,
                                           const std::vector<int>& entity_of) {
  std::vector<std::pair<int, int>> cache;  // (entity tag, first physical tag), small
  return column<std::int32_t>(entity_of.size(), [&](std::size_t k) {
    int tag = entity_of[k];
    for (const auto& [t, p] : cache) {
      if (t == tag) return p;
    }
    int p = first_physical(mesh, dim, tag);
    cache.emplace_back(tag, p);
    return p;
  });
}

Strategy parse_strategy(const std::string& name) {
  if (name == "heap") return Strategy::heap;
  if (name == "random") return Strategy::random;
  if (name == "fifo") return Strategy::fifo;
  throw UsageError(
      fmt::format("unknown strategy \"{}\"; use heap (smallest first), random or fifo", name));
}

Triangulator parse_triangulator(const std::string& name) {
  if (name == "incremental") return Triangulator::incremental;
  if (name == "frontal") return Triangulator::frontal;
  if (name == "front") return Triangulator::front;
  throw UsageError(fmt::format("unknown triangulator \"{}\"; use incremental, frontal or front", name));
}

struct Keywords {
  std::string strategy;
  py::object smooth;
  double size_factor;
  py::object size;
  std::uint64_t seed;
  std::string triangulator;
  bool boundary_only;
  double max_elements;
  py::object time_limit;
  py::object size_from;
  py::object gradation;
  int threads;
  double piece_triangles;
};

Options make_options(const Keywords& k) {
  Options o;
  o.strategy = parse_strategy(k.strategy);
  o.triangulator = parse_triangulator(k.triangulator);
  o.seed = k.seed;
  o.boundary_only = k.boundary_only;
  if (!k.smooth.is_none()) {
    if (!py::isinstance<py::int_>(k.smooth) || py::isinstance<py::bool_>(k.smooth)) {
      throw py::type_error("smooth must be an int (sweeps) or None");
    }
    int sweeps = k.smooth.cast<int>();
    if (sweeps < 0 || sweeps > 1000) {
      throw UsageError(fmt::format("smooth must be between 0 and 1000 sweeps, got {}", sweeps));
    }
    o.smooth = sweeps;
  }
  if (!(k.size_factor > 0.0) || !std::isfinite(k.size_factor)) {
    throw InvalidSizeField(
        fmt::format("the mesh size factor must be positive and finite, got {}", k.size_factor));
  }
  o.size_factor = k.size_factor;
  if (!(k.max_elements > 0.0)) {
    throw UsageError(fmt::format("max_elements must be positive, got {}", k.max_elements));
  }
  o.max_elements = k.max_elements;
  if (!k.time_limit.is_none()) {
    double seconds = k.time_limit.cast<double>();
    if (!(seconds > 0.0) || !std::isfinite(seconds)) {
      throw UsageError(
          fmt::format("time_limit must be a positive number of seconds, got {}", seconds));
    }
    o.time_limit = seconds;
  }
  if (!k.size_from.is_none()) {
    o.size_from = py::module_::import("os").attr("fspath")(k.size_from).cast<std::string>();
  }
  if (!k.gradation.is_none()) {
    double g = k.gradation.cast<double>();
    if (!(g >= 0.0) || !std::isfinite(g)) {
      throw UsageError(fmt::format("gradation must be a finite number >= 0 (0 = off), got {}", g));
    }
    o.gradation = g;
  }
  if (k.threads < 0) throw UsageError(fmt::format("threads must be >= 0 (0 = all cores), got {}", k.threads));
  o.threads = k.threads;
  if (!(k.piece_triangles >= 0.0) || !std::isfinite(k.piece_triangles)) {
    throw UsageError(fmt::format("piece_triangles must be a finite number >= 0 (0 = one front), got {}",
                                 k.piece_triangles));
  }
  o.piece_triangles = k.piece_triangles;
  return o;
}

// Calls the user's vectorised size function on a batch of points.
void call_size_function(const py::object& function, const std::vector<double>& x,
                        const std::vector<double>& y, std::vector<double>& values) {
  const auto n = static_cast<py::ssize_t>(x.size());
  py::array_t<double> xs(n, x.data()), ys(n, y.data());
  py::object returned = function(xs, ys);
  py::array_t<double, py::array::c_style | py::array::forcecast> sizes =
      py::module_::import("numpy").attr("asarray")(returned, "dtype"_a = "float64");
  if (sizes.ndim() == 0) {
    std::fill(values.begin(), values.end(), *sizes.data());
    return;
  }
  if (sizes.ndim() != 1 || sizes.shape(0) != n) {
    throw InvalidSizeField(
        fmt::format("the size callable must return one size per point (an array of the shape of "
                    "x): it returned shape {} "
                    "for {} points",
                    py::str(sizes.attr("shape")).cast<std::string>(), n));
  }
  std::copy(sizes.data(), sizes.data() + n, values.begin());
}

std::shared_ptr<MeshHandle> run(PyModel model,
                                const Keywords& keywords) {  // a copy: meshing runs without the GIL
  auto handle = std::make_shared<MeshHandle>();
  handle->options = make_options(keywords);
  handle->input_path = model.path;
  std::shared_ptr<const Field> field;
  const py::object& size = keywords.size;
  if (size.is_none()) {
    // the model's own size specification
  } else if (py::isinstance<py::str>(size)) {
    handle->options.size_expression = size.cast<std::string>();
  } else if (py::isinstance<py::bool_>(size)) {
    throw py::type_error(
        "size must be None, a number, an expression string or a callable, not a bool");
  } else if (PyCallable_Check(size.ptr())) {
    // Geometry errors first: the callable is not called for a model that cannot be meshed.
    {
      py::gil_scoped_release release;
      validate(model.model);
    }
    SampledSize samples = sample_size_function(
        model.model.bbox(), [&size](const std::vector<double>& x, const std::vector<double>& y,
                                    std::vector<double>& v) { call_size_function(size, x, y, v); });
    handle->sampled = true;
    handle->size_samples = samples.points.size();
    handle->size_calls = samples.calls;
    handle->size_levels = samples.levels;
    if (samples.capped) {
      std::string message = fmt::format(
          "the size callable was sampled at the cap of {} points; the size field may be coarser "
          "than the "
          "callable where it varies fastest",
          samples.points.size());
      if (PyErr_WarnEx(PyExc_RuntimeWarning, message.c_str(), 1) < 0) throw py::error_already_set();
    }
    field = make_sampled_field(
        samples, fmt::format("the size callable (sampled at {} points)", samples.points.size()));
  } else if (PyNumber_Check(size.ptr())) {
    double h = size.cast<double>();
    if (!(h > 0.0) || !std::isfinite(h)) {
      throw InvalidSizeField(
          fmt::format("a constant mesh size must be positive and finite, got {}", h));
    }
    handle->options.size_expression = fmt::format("{:.17g}", h);
  } else {
    throw py::type_error(
        fmt::format("size must be None, a number, an expression string or a callable, not {}",
                    py::str(py::type::of(size).attr("__name__")).cast<std::string>()));
  }
  {
    py::gil_scoped_release release;
    handle->result = mesh_with_field(model.model, handle->options, std::move(field));
  }
  if (handle->result.mesh.node_count() >
      static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw LimitExceeded(
        "the mesh has more nodes than the int32 index arrays of the Python module can number");
  }
  return handle;
}

py::dict stats_dict(const MeshHandle& h) {
  const MeshStats& s = h.result.stats;
  py::dict d("seconds_validate"_a = s.seconds_validate, "seconds_boundary"_a = s.seconds_boundary,
             "seconds_front"_a = s.seconds_front, "seconds_triangulate"_a = s.seconds_triangulate,
             "seconds_smooth"_a = s.seconds_smooth, "seconds_total"_a = s.seconds_total,
             "predicted_triangles"_a = s.predicted_triangles, "boundary_nodes"_a = s.boundary_nodes,
             "interior_points"_a = s.interior_points, "smoothing_sweeps"_a = s.smoothing_sweeps);
  if (h.sampled) {
    d["size_samples"] = h.size_samples;
    d["size_calls"] = h.size_calls;
    d["size_levels"] = h.size_levels;
  }
  return d;
}

py::dict summary_dict(const QualitySummary& q) {
  py::dict d("triangles"_a = q.triangles, "nodes"_a = q.nodes, "edges"_a = q.edges,
             "alpha_min"_a = q.alpha_min, "alpha_mean"_a = q.alpha_mean, "beta_min"_a = q.beta_min,
             "beta_mean"_a = q.beta_mean, "angle_min"_a = q.angle_min, "angle_max"_a = q.angle_max,
             "alpha_histogram"_a =
                 std::vector<std::size_t>(q.alpha_histogram.begin(), q.alpha_histogram.end()),
             "beta_histogram"_a =
                 std::vector<std::size_t>(q.beta_histogram.begin(), q.beta_histogram.end()),
             "has_conformity"_a = q.has_conformity);
  if (q.has_conformity) {
    d["conformity_in_range"] = q.conformity_in_range;
    d["conformity_mean"] = q.conformity_mean;
    d["conformity_min"] = q.conformity_min;
    d["conformity_max"] = q.conformity_max;
  }
  return d;
}

const char* const kMeshDoc =
    R"doc(frontmesh.mesh(source, *, strategy="heap", smooth=None, size_factor=1.0, size=None, seed=1,
               triangulator="front", boundary_only=False, max_elements=2e8, time_limit=None,
               size_from=None, gradation=None, threads=0, piece_triangles=200000) -> Mesh

Meshes a model with the heap-driven advancing front (the command line's pipeline).

Parameters
----------
source : str, os.PathLike or Model
    A .geo file (Gmsh's built-in-kernel subset), a Triangle .poly file (by its extension), or a
    Model (then the same as mesh_model(source, ...)).
strategy : "heap" | "random" | "fifo"
    Which front segment is advanced next: the smallest first (the paper's heap), a random one
    (seeded by `seed`), or first in first out.
smooth : int or None
    Laplacian smoothing sweeps, 0 to 1000 (0 = none). None: the model's Mesh.Smoothing, else 5.
size_factor : float
    Multiplies the mesh size everywhere (Gmsh's -clscale), after clamping to the model's
    Mesh.MeshSizeMin/Max.
size : None, str, float or callable
    Replaces the model's whole size specification (background field and point sizes):
    - str: an expression of x and y in Gmsh's MathEval syntax, e.g. "0.02 + 0.1*sqrt(x^2+y^2)";
    - float: a constant size;
    - callable f(x, y) -> sizes, VECTORISED: it gets two float64 numpy arrays of the same shape
      and returns an array of that shape (or a scalar). It is called a few times (about one call
      per refinement level, each with many points) while it is sampled on an adaptive quadtree
      over the model's bounding box; the mesher then uses the linear interpolation of the
      samples. Cells are split until the interpolation is within 1 % of the size at every cell's
      centre and edge midpoints, or the cell is smaller than 1/8 of the size; the base grid has
      32 cells along the longer side, at most 10 levels and 2,000,000 samples (a RuntimeWarning
      says when the cap was hit). Features narrower than the base cells that no sample sees are
      missed. An exception raised by the callable propagates unchanged; a value that is not
      positive and finite anywhere in the bounding box is an InvalidSizeField error.
seed : int
    Seed for strategy="random".
triangulator : "front" | "incremental" | "frontal"
    Stage 3: stage 2's own triangles flipped to constrained Delaunay (the default, fastest),
    incremental constrained Delaunay, or the advancing-front Delaunay after Lo. All three give
    the same triangulation (for points in general position).
boundary_only : bool
    Stop after the boundary discretization: a Mesh with nodes and boundary edges, no triangles.
max_elements : float
    Refuse (LimitExceeded) a mesh predicted to have more triangles than this.
time_limit : float or None
    Stop with TimeLimitExceeded after this many seconds of meshing (None: no limit).
size_from : str, os.PathLike or None
    A mesh file (MSH 4.1/2.2) with node data "size" (or a first $NodeData): its linear
    interpolation is combined with the model's own size by min (--size-from).
gradation : float or None
    Limit the size's growth to |grad h| <= gradation before meshing (0 = off; None: the
    command line's default, off). docs/sizing.md has the measured effect.
threads : int
    Worker threads (0 = all cores): the surfaces of a multi-surface model, the pieces of stage 2,
    the smoothing and the quality; the mesh is the same whatever the number.
piece_triangles : float
    A surface predicted to need at least twice this many triangles has its interior points placed
    in pieces of at least this many (boxes of equal predicted counts, a power of two of them, at
    most 16), whose fronts advance independently on the threads before one front closes the
    seams between them (--piece-triangles). 0: one front, the paper's method. The mesh depends
    on this value, never on the threads.

Returns
-------
Mesh: points, triangles, boundary_edges, ... (see help(frontmesh.Mesh)).

Raises
------
IoError (unreadable file), ParseError (bad .geo text or expression), InvalidGeometry (open
loops, crossings, missing entities), InvalidSizeField (a size that is not positive and finite),
UsageError (unknown strategy or triangulator, bad smooth), LimitExceeded (max_elements):
all subclasses of InputError, a ValueError. MeshingError (a RuntimeError) when meshing fails,
TimeLimitExceeded (a MeshingError) when time_limit is reached.
Messages are those of the command line, with FILE:LINE:COL where the place is known. Statements
of a .geo file that are ignored come as frontmesh.GeoWarning warnings.

The GIL is released while the mesher runs (a size callable is only called before that).

Example
-------
>>> import frontmesh
>>> m = frontmesh.mesh("examples/naca0012.geo", smooth=5)
>>> m.points.shape, m.triangles.shape
>>> alpha, beta = m.quality()
>>> m.write("naca.msh")
>>> m2 = frontmesh.mesh("examples/naca0012.geo", size=lambda x, y: 0.01 + 0.05 * (x * x + y * y))
)doc";

const char* const kMeshModelDoc =
    R"doc(frontmesh.mesh_model(model, *, strategy="heap", smooth=None, size_factor=1.0, size=None, seed=1,
                     triangulator="front", boundary_only=False, max_elements=2e8, time_limit=None,
               size_from=None, gradation=None, threads=0, piece_triangles=200000) -> Mesh

Meshes a Model built with frontmesh.Model (or read with Model.from_geo). The keywords are those
of frontmesh.mesh (see help(frontmesh.mesh)); the model is copied first, so it may be changed
or used again afterwards.

Example
-------
>>> m = frontmesh.Model()
>>> p = [m.add_point(x, y) for x, y in [(0, 0), (2, 0), (2, 1), (0, 1)]]
>>> s = m.add_surface([m.add_loop([m.add_line(p[k], p[(k + 1) % 4]) for k in range(4)])])
>>> mesh = frontmesh.mesh_model(m, size="0.02 + 0.05*x")
)doc";

const char* const kMeshClassDoc =
    R"doc(A triangular mesh made by frontmesh.mesh() or frontmesh.mesh_model(). Immutable.

Arrays (numpy; index arrays are int32 and count nodes and triangles from 0):
  points            (N, 2) float64   node coordinates
  triangles         (M, 3) int32     node indices, counter-clockwise
  neighbours        (M, 3) int32     neighbours[t, k] = triangle across the edge opposite to
                                     corner k, -1 on the boundary
  triangle_surface  (M,)   int32     surface tag of each triangle
  boundary_edges    (K, 2) int32     boundary line elements, along their curve (increasing u)
  edge_curve        (K,)   int32     curve tag of each boundary edge
  node_entity_dim   (N,)   int32     model entity a node lies on: 0 point, 1 curve, 2 surface
  node_entity_tag   (N,)   int32     ... and its tag
  node_entity_u     (N,)   float64   curve parameter for nodes on curves (0 otherwise)
  point_nodes       (P, 2) int32     (geometry point tag, node) for curve end points
  triangle_physical (M,)   int32     first physical surface tag of each triangle (0 = none)
  edge_physical     (K,)   int32     first physical curve tag of each boundary edge (0 = none)
points, triangles, neighbours, triangle_surface, boundary_edges and edge_curve are read-only
views of the mesh's own memory (they keep the Mesh alive); copy() them to change them. The
others are new arrays at each access.

Other members: physical (dict), physical_names (dict), entities (list), stats (dict), quality(),
summary(), size_at(x, y), write(path), report(), output_warnings(), to_meshio().
)doc";

}  // namespace

void bind_mesh(py::module_& m) {
  py::class_<MeshHandle, std::shared_ptr<MeshHandle>> mesh(m, "Mesh", kMeshClassDoc);
  const py::dtype f64 = py::dtype::of<double>(), i32 = py::dtype::of<std::int32_t>();
  mesh.def_property_readonly(
          "points",
          [f64](py::object self) {
            const Mesh& me = self.cast<const MeshHandle&>().result.mesh;
            return view(self, f64, {static_cast<py::ssize_t>(me.points.size()), 2}, {16, 8},
                        me.points.data());
          },
          "(N, 2) float64 node coordinates (read-only view).")
      .def_property_readonly(
          "triangles",
          [i32](py::object self) {
            const Mesh& me = self.cast<const MeshHandle&>().result.mesh;
            return view(self, i32, {static_cast<py::ssize_t>(me.triangles.size()), 3}, {12, 4},
                        me.triangles.data());
          },
          "(M, 3) int32 node indices of the triangles, counter-clockwise (read-only view).")
      .def_property_readonly(
          "neighbours",
          [i32](py::object self) {
            const Mesh& me = self.cast<const MeshHandle&>().result.mesh;
            return view(self, i32, {static_cast<py::ssize_t>(me.neighbours.size()), 3}, {12, 4},
                        me.neighbours.data());
          },
          "(M, 3) int32: the triangle across the edge opposite to each corner, -1 on the boundary.")
      .def_property_readonly(
          "triangle_surface",
          [i32](py::object self) {
            const Mesh& me = self.cast<const MeshHandle&>().result.mesh;
            return view(self, i32, {static_cast<py::ssize_t>(me.triangle_surface.size())}, {4},
                        me.triangle_surface.data());
          },
          "(M,) int32 surface tag of each triangle.")
      .def_property_readonly(
          "boundary_edges",
          [i32](py::object self) {
            const Mesh& me = self.cast<const MeshHandle&>().result.mesh;
            return view(self, i32, {static_cast<py::ssize_t>(me.edges.size()), 2}, {8, 4},
                        me.edges.data());
          },
          "(K, 2) int32 boundary line elements, oriented along their curve.")
      .def_property_readonly(
          "edge_curve",
          [i32](py::object self) {
            const Mesh& me = self.cast<const MeshHandle&>().result.mesh;
            return view(self, i32, {static_cast<py::ssize_t>(me.edge_curve.size())}, {4},
                        me.edge_curve.data());
          },
          "(K,) int32 curve tag of each boundary edge.")
      .def_property_readonly(
          "node_entity_dim",
          [](const MeshHandle& h) {
            const Mesh& me = h.result.mesh;
            return column<std::int32_t>(me.node_entity.size(),
                                        [&](std::size_t k) { return int{me.node_entity[k].dim}; });
          },
          "(N,) int32 dimension of the entity each node lies on (0 point, 1 curve, 2 surface).")
      .def_property_readonly(
          "node_entity_tag",
          [](const MeshHandle& h) {
            const Mesh& me = h.result.mesh;
            return column<std::int32_t>(me.node_entity.size(),
                                        [&](std::size_t k) { return me.node_entity[k].tag; });
          },
          "(N,) int32 tag of the entity each node lies on.")
      .def_property_readonly(
          "node_entity_u",
          [](const MeshHandle& h) {
            const Mesh& me = h.result.mesh;
            return column<double>(me.node_entity.size(),
                                  [&](std::size_t k) { return me.node_entity[k].u; });
          },
          "(N,) float64 curve parameter of nodes on curves (0 for the others).")
      .def_property_readonly(
          "point_nodes",
          [](const MeshHandle& h) {
            const Mesh& me = h.result.mesh;
            py::array_t<std::int32_t> a(
                {static_cast<py::ssize_t>(me.point_nodes.size()), py::ssize_t{2}});
            auto w = a.mutable_unchecked<2>();
            for (std::size_t k = 0; k < me.point_nodes.size(); ++k) {
              w(k, 0) = me.point_nodes[k].first;
              w(k, 1) = static_cast<std::int32_t>(me.point_nodes[k].second);
            }
            return a;
          },
          "(P, 2) int32 (geometry point tag, node index) of the points that are nodes.")
      .def_property_readonly(
          "triangle_physical",
          [](const MeshHandle& h) {
            return element_physical(h.result.mesh, 2, h.result.mesh.triangle_surface);
          },
          "(M,) int32 first physical surface tag of each triangle's surface, 0 when in none.")
      .def_property_readonly(
          "edge_physical",
          [](const MeshHandle& h) {
            return element_physical(h.result.mesh, 1, h.result.mesh.edge_curve);
          },
          "(K,) int32 first physical curve tag of each boundary edge's curve, 0 when in none.")
      .def_property_readonly(
          "physical",
          [](const MeshHandle& h) {
            const Mesh& me = h.result.mesh;
            py::dict groups;
            for (const MeshPhysical& p : me.physicals) {
              std::vector<int> entities;
              for (const MeshEntity& e : me.entities) {
                if (e.dim == p.dim && std::find(e.physical_tags.begin(), e.physical_tags.end(),
                                                p.tag) != e.physical_tags.end()) {
                  entities.push_back(e.tag);
                }
              }
              groups[py::make_tuple(p.dim, p.tag)] = py::dict(
                  "dim"_a = p.dim, "tag"_a = p.tag, "name"_a = p.name, "entities"_a = entities);
            }
            return groups;
          },
          R"doc(The physical groups: {(dim, tag): {"dim": d, "tag": t, "name": str ("" when unnamed),
"entities": [entity tags]}}, in the model's order. Per element: triangle_physical, edge_physical.)doc")
      .def_property_readonly(
          "physical_names",
          [](const MeshHandle& h) {
            py::dict names;
            for (const MeshPhysical& p : h.result.mesh.physicals) {
              if (!p.name.empty()) names[py::str(p.name)] = py::make_tuple(p.dim, p.tag);
            }
            return names;
          },
          "{name: (dim, tag)} for the named physical groups.")
      .def_property_readonly(
          "entities",
          [](const MeshHandle& h) {
            py::list out;
            for (const MeshEntity& e : h.result.mesh.entities) {
              out.append(py::dict("dim"_a = e.dim, "tag"_a = e.tag, "bounding"_a = e.bounding,
                                  "physical_tags"_a = e.physical_tags));
            }
            return out;
          },
          R"doc(The model entities the mesh lies on: [{"dim", "tag", "bounding", "physical_tags"}], points,
then curves, then surfaces; "bounding" is a curve's (start, -end) point tags and a surface's signed
curve tags, as in MSH 4.1 $Entities.)doc")
      .def_property_readonly(
          "stats", &stats_dict,
          R"doc(Timings in seconds per stage (seconds_validate, seconds_boundary, seconds_front,
seconds_triangulate, seconds_smooth, seconds_total) and counts (predicted_triangles,
boundary_nodes, interior_points, smoothing_sweeps; with a size callable also size_samples,
size_calls, size_levels).)doc")
      .def_property_readonly(
          "node_count", [](const MeshHandle& h) { return h.result.mesh.node_count(); },
          "N, the number of nodes.")
      .def_property_readonly(
          "triangle_count", [](const MeshHandle& h) { return h.result.mesh.triangle_count(); },
          "M, the number of triangles.")
      .def(
          "quality",
          [](const MeshHandle& h) {
            std::vector<double> alpha, beta;
            {
              py::gil_scoped_release release;
              alpha = triangle_alphas(h.result.mesh);
              beta = triangle_betas(h.result.mesh);
            }
            return py::make_tuple(
                py::array_t<double>(static_cast<py::ssize_t>(alpha.size()), alpha.data()),
                py::array_t<double>(static_cast<py::ssize_t>(beta.size()), beta.data()));
          },
          R"doc((alpha, beta): two (M,) float64 arrays of the paper's triangle qualities,
alpha = 2 sqrt(3) |AB x AC| / (|AB|^2 + |BC|^2 + |CA|^2) and beta = 2 r / R; both are 1 for the
equilateral triangle and tend to 0 for degenerate ones.)doc")
      .def(
          "summary",
          [](const MeshHandle& h) {
            // A size field may keep a walk hint (not thread-safe): measure with a copy.
            SizeField size = h.result.size;
            QualitySummary q;
            {
              py::gil_scoped_release release;
              q = measure_quality(h.result.mesh, &size, h.options.threads);
            }
            return summary_dict(q);
          },
          R"doc(The quality summary the command line and the JSON report print: triangles, nodes, edges,
alpha_min/mean, beta_min/mean, angle_min/max (degrees), 20-bin alpha/beta histograms over [0, 1],
and the size conformity (edge length / size at its midpoint): conformity_in_range (fraction in
[1/sqrt 2, sqrt 2]), conformity_mean/min/max.)doc")
      .def(
          "size_at",
          [](const MeshHandle& h, py::object x, py::object y) {
            py::module_ np = py::module_::import("numpy");
            py::tuple both =
                np.attr("broadcast_arrays")(np.attr("asarray")(x, "dtype"_a = "float64"),
                                            np.attr("asarray")(y, "dtype"_a = "float64"));
            py::array_t<double, py::array::c_style | py::array::forcecast> xs(both[0]), ys(both[1]);
            py::array_t<double> out(std::vector<py::ssize_t>(xs.shape(), xs.shape() + xs.ndim()));
            double* w = out.mutable_data();
            for (py::ssize_t k = 0; k < xs.size(); ++k)
              w[k] = h.result.size(Vec2{xs.data()[k], ys.data()[k]});
            return out;
          },
          "x"_a, "y"_a,
          R"doc(The mesh size rho the mesh was made for, at points (x, y) (arrays, broadcast together): the
field after clamping and size_factor. Raises InvalidSizeField where it is not positive and finite.)doc")
      .def(
          "write",
          [](const MeshHandle& h, py::object path, std::optional<std::string> format, bool binary,
             int first_index) {
            std::string file = py::module_::import("os").attr("fspath")(path).cast<std::string>();
            WriteOptions w;
            w.format = format ? format_from_name(*format) : format_from_path(file);
            w.binary = binary;
            w.first_index = first_index;
            std::vector<std::string> warnings;
            {
              py::gil_scoped_release release;
              write_mesh(h.result.mesh, file, w);
              warnings = output_warnings(h.result.mesh);
            }
            for (const std::string& message : warnings) warn_output(message);
            return w.format == MeshFormat::triangle ? triangle_paths(file)
                                                    : std::vector<std::string>{file};
          },
          "path"_a, "format"_a = py::none(), "binary"_a = false, "first_index"_a = 1,
          R"doc(Writes the mesh; returns the list of files written.

path : str or os.PathLike. The format comes from the extension (.msh: MSH 4.1, .vtu: VTK,
    .node/.ele/.poly: Triangle's three files) unless `format` is "msh41", "msh22", "vtu" or
    "triangle".
binary : binary MSH, or appended raw binary VTU (not for Triangle files).
first_index : number of the first node/triangle/segment in Triangle files (0 or 1).

The file is written to a temporary file and renamed, so a failure leaves nothing behind.
Physical groups and entity tags go into the file (docs/formats.md). Notes for solvers (e.g.
triangles in no physical group) come as frontmesh.OutputWarning warnings.
Raises UsageError (unknown extension or format, binary Triangle files) and IoError.)doc")
      .def(
          "report",
          [](const MeshHandle& h, std::optional<py::object> path) {
            // With the GIL held: the report evaluates the mesh's size field, which may keep a
            // walk hint and must not be used by two threads at once (the workers use copies).
            ReportInput input(h.result, h.options, h.input_path, FRONTMESH_VERSION);
            QualitySummary quality = measure_quality(h.result.mesh, &h.result.size, h.options.threads);
            input.quality = &quality;  // measured once for the file and the text
            if (path) {
              write_report(py::module_::import("os").attr("fspath")(*path).cast<std::string>(),
                           input);
            }
            return report_json(input);
          },
          "path"_a = py::none(),
          R"doc(The JSON report of the command line's --report (counts, quality, conformity, timings, options,
input hash, version) as a str; also written to `path` when given (atomically).)doc")
      .def(
          "output_warnings", [](const MeshHandle& h) { return output_warnings(h.result.mesh); },
          "What a solver reading this mesh from a file should know (e.g. triangles in no physical "
          "group).")
      .def("__repr__", [](const MeshHandle& h) {
        const Mesh& me = h.result.mesh;
        return fmt::format("<frontmesh.Mesh: {} nodes, {} triangles, {} boundary edges>",
                           me.node_count(), me.triangle_count(), me.edges.size());
      });

  m.def(
      "mesh",
      [](py::object source, std::string strategy, py::object smooth, double size_factor,
         py::object size, std::uint64_t seed, std::string triangulator, bool boundary_only,
         double max_elements, py::object time_limit, py::object size_from, py::object gradation,
         int threads, double piece_triangles) {
        Keywords k{std::move(strategy),   std::move(smooth),    size_factor,         std::move(size),
                   seed,                  std::move(triangulator), boundary_only,    max_elements,
                   std::move(time_limit), std::move(size_from), std::move(gradation), threads,
                   piece_triangles};
        if (py::isinstance<PyModel>(source)) return run(source.cast<PyModel>(), k);
        py::object path = py::module_::import("os").attr("fspath")(source);
        return run(read_model_file(path.cast<std::string>()), k);
      },
      "source"_a, py::kw_only(), "strategy"_a = "heap", "smooth"_a = py::none(),
      "size_factor"_a = 1.0, "size"_a = py::none(), "seed"_a = 1, "triangulator"_a = "front",
      "boundary_only"_a = false, "max_elements"_a = 200e6, "time_limit"_a = py::none(),
      "size_from"_a = py::none(), "gradation"_a = py::none(), "threads"_a = 0,
      "piece_triangles"_a = 200e3, kMeshDoc);
  m.def(
      "mesh_model",
      [](const PyModel& model, std::string strategy, py::object smooth, double size_factor,
         py::object size, std::uint64_t seed, std::string triangulator, bool boundary_only,
         double max_elements, py::object time_limit, py::object size_from, py::object gradation,
         int threads, double piece_triangles) {
        Keywords k{std::move(strategy),   std::move(smooth),    size_factor,         std::move(size),
                   seed,                  std::move(triangulator), boundary_only,    max_elements,
                   std::move(time_limit), std::move(size_from), std::move(gradation), threads,
                   piece_triangles};
        return run(model, k);
      },
      "model"_a, py::kw_only(), "strategy"_a = "heap", "smooth"_a = py::none(),
      "size_factor"_a = 1.0, "size"_a = py::none(), "seed"_a = 1, "triangulator"_a = "front",
      "boundary_only"_a = false, "max_elements"_a = 200e6, "time_limit"_a = py::none(),
      "size_from"_a = py::none(), "gradation"_a = py::none(), "threads"_a = 0,
      "piece_triangles"_a = 200e3, kMeshModelDoc);
}

}  // namespace frontmesh::python
