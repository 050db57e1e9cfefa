// Stage (1): boundary discretization. See boundary.h.
#include "frontmesh/boundary.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "frontmesh/predicates.h"
#include "geometry/quadrature.h"
#include "geometry/validate_grid.h"

namespace frontmesh {

namespace {

// A piece [a, b] of the parameter range with the integral of the integrand over it.
struct Leaf {
  double a, b, integral;
};

// Adaptive Gauss-Legendre integration that keeps its leaves: a leaf is accepted when the rule on
// the whole interval and on its two halves agree to the relative tolerance, or to the absolute
// tolerance `floor` (which is what ends the subdivision at a jump of rho). The leaves tile [a, b]
// in order.
template <class F>
void integrate_leaves(const F& g, double a, double b, double whole, double tol, double floor, int depth,
                      std::vector<Leaf>& leaves) {
  const GaussLegendre8& rule = gauss_legendre8();
  double mid = 0.5 * (a + b);
  double left = rule.apply(g, a, mid), right = rule.apply(g, mid, b);
  double halves = left + right;
  double diff = std::fabs(halves - whole);
  if (depth <= 0 || diff <= tol * std::fabs(halves) || diff <= floor || !(mid > a && mid < b)) {
    leaves.push_back({a, mid, left});
    leaves.push_back({mid, b, right});
    return;
  }
  integrate_leaves(g, a, mid, left, tol, floor, depth - 1, leaves);
  integrate_leaves(g, mid, b, right, tol, floor, depth - 1, leaves);
}

struct SizeIntegral {
  std::vector<Leaf> leaves;
  double total = 0.0;
};

// Integral of |P'(u)| / rho(P(u)) over [0, 1], with its leaves.
SizeIntegral size_integral(const Curve& curve, const SizeField& size, double tolerance) {
  auto g = [&](double u) {
    Vec2 at = curve.eval(u);
    return norm(curve.derivative(u)) / size.on_curve(curve, u, at);
  };
  // Start from each smooth piece split in four, so that features smaller than a piece are seen.
  std::vector<std::pair<double, double>> starts;
  const std::vector<double>& breaks = curve.breaks();
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    for (int i = 0; i < 4; ++i) {
      double a = breaks[k] + (breaks[k + 1] - breaks[k]) * i / 4.0;
      double b = i == 3 ? breaks[k + 1] : breaks[k] + (breaks[k + 1] - breaks[k]) * (i + 1) / 4.0;
      starts.emplace_back(a, b);
    }
  }
  const GaussLegendre8& rule = gauss_legendre8();
  std::vector<double> wholes;
  double estimate = 0.0;
  for (auto [a, b] : starts) {
    wholes.push_back(rule.apply(g, a, b));
    estimate += wholes.back();
  }
  SizeIntegral result;
  double floor = 1e-3 * tolerance * std::fabs(estimate);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    integrate_leaves(g, starts[i].first, starts[i].second, wholes[i], tolerance, floor, 50, result.leaves);
  }
  for (const Leaf& leaf : result.leaves) result.total += leaf.integral;
  return result;
}

// The parameters where the cumulative integral reaches k * total / n, k = 0..n.
std::vector<double> equidistribute(const Curve& curve, const SizeField& size, const SizeIntegral& integral,
                                   int n) {
  auto g = [&](double u) {
    Vec2 at = curve.eval(u);
    return norm(curve.derivative(u)) / size.on_curve(curve, u, at);
  };
  const GaussLegendre8& rule = gauss_legendre8();
  std::vector<double> params(n + 1);
  params[0] = 0.0;
  params[n] = 1.0;
  double step = integral.total / n;
  std::size_t leaf = 0;
  double before = 0.0;  // integral up to the start of `leaf`
  for (int k = 1; k < n; ++k) {
    double target = step * k;
    while (leaf + 1 < integral.leaves.size() && before + integral.leaves[leaf].integral < target) {
      before += integral.leaves[leaf].integral;
      ++leaf;
    }
    const Leaf& l = integral.leaves[leaf];
    double want = target - before;  // inside this leaf
    double lo = l.a, hi = l.b;
    double u = l.integral > 0.0 ? l.a + (l.b - l.a) * std::clamp(want / l.integral, 0.0, 1.0) : 0.5 * (l.a + l.b);
    for (int iteration = 0; iteration < 60; ++iteration) {
      double f = rule.apply(g, l.a, u) - want;
      if (f > 0.0) hi = u; else lo = u;
      double slope = g(u);
      double next = slope > 0.0 ? u - f / slope : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::fabs(next - u) <= 1e-15 || hi - lo <= 1e-15) {
        u = next;
        break;
      }
      u = next;
    }
    // Keep the parameters strictly increasing even where the integrand vanishes.
    params[k] = std::max(u, std::nextafter(params[k - 1], 2.0));
  }
  for (int k = n - 1; k >= 1; --k) {
    if (params[k] >= params[k + 1]) params[k] = std::nextafter(params[k + 1], -1.0);
  }
  return params;
}

std::vector<std::vector<CurveRef>> surface_loops(const Model& model, const PlaneSurface& surface) {
  std::vector<std::vector<CurveRef>> loops;
  for (int loop_id : surface.loops) loops.push_back(model.loop(loop_id, surface.where).curves);
  return loops;
}

}  // namespace

const CurveDiscretization* BoundaryMesh::find(int curve_id) const {
  for (const CurveDiscretization& c : curves) {
    if (c.curve == curve_id) return &c;
  }
  return nullptr;
}

std::size_t BoundaryMesh::segment_count() const {
  std::size_t n = 0;
  for (const CurveDiscretization& c : curves) n += c.params.size() - 1;
  return n;
}

namespace {
std::set<std::size_t> curves_with_meeting_segments(const BoundaryMesh& mesh);
BoundaryMesh build_boundary_mesh(const Model& model, const SizeField& size, const std::vector<SizeIntegral>& integrals,
                                 const std::vector<int>& counts);
}  // namespace

BoundaryMesh discretize_boundary(const Model& model, const SizeField& size, const BoundaryOptions& options) {
  const std::vector<Curve>& curves = model.curves();
  std::vector<SizeIntegral> integrals;
  std::vector<int> counts;
  std::map<int, std::size_t> index;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    integrals.push_back(size_integral(curves[i], size, options.integration_tolerance));
    double total = integrals.back().total;
    if (!std::isfinite(total)) {
      throw InvalidSizeField(fmt::format("the integral of ds / rho along curve {} is not finite", curves[i].id()),
                             curves[i].where());
    }
    int n = static_cast<int>(std::max(1.0, std::round(total)));
    if (curves[i].periodic()) n = std::max(n, options.min_loop_segments);
    counts.push_back(n);
    index.emplace(curves[i].id(), i);
  }
  // A closed loop needs at least min_loop_segments segments: split the curves with the largest
  // I / n further.
  for (const CurveLoop& loop : model.loops()) {
    for (;;) {
      int total = 0;
      for (const CurveRef& ref : loop.curves) total += counts[index.at(ref.curve)];
      if (total >= options.min_loop_segments) break;
      std::size_t best = index.at(loop.curves.front().curve);
      for (const CurveRef& ref : loop.curves) {
        std::size_t i = index.at(ref.curve);
        if (integrals[i].total / counts[i] > integrals[best].total / counts[best]) best = i;
      }
      ++counts[best];
    }
  }

  // Chords of coarse curves may cut through another loop (a hole near a curved boundary, a
  // periodic curve with few points): the curves whose segments meet a segment they should not
  // are split twice as finely until no two non-adjacent segments meet.
  for (int round = 0;; ++round) {
    BoundaryMesh mesh = build_boundary_mesh(model, size, integrals, counts);
    std::set<std::size_t> bad = curves_with_meeting_segments(mesh);
    std::size_t segments = mesh.segment_count();
    if (bad.empty() || round == 30 || segments > 50'000'000) return mesh;
    for (std::size_t i : bad) counts[i] *= 2;
  }
}

namespace {

// Curves (indices in model order) with a segment that meets a segment it shares no node with:
// the polylines of the loops must be simple and disjoint, as the curves are. The broad phase of
// validate() (validation::overlapping_pairs) finds the candidate pairs; the test is exact.
std::set<std::size_t> curves_with_meeting_segments(const BoundaryMesh& mesh) {
  struct Segment {
    std::uint32_t a, b;
    std::size_t curve;
  };
  std::vector<Segment> segments;
  std::vector<validation::BoxedSegment> boxed;
  for (std::size_t i = 0; i < mesh.curves.size(); ++i) {
    const CurveDiscretization& d = mesh.curves[i];
    for (std::size_t k = 0; k + 1 < d.nodes.size(); ++k) {
      segments.push_back({d.nodes[k], d.nodes[k + 1], i});
      boxed.push_back({mesh.nodes[d.nodes[k]], mesh.nodes[d.nodes[k + 1]]});
    }
  }
  std::set<std::size_t> bad;
  for (auto [x, y] : validation::overlapping_pairs(boxed)) {
    const Segment& s = segments[x];
    const Segment& t = segments[y];
    if (s.a == t.a || s.a == t.b || s.b == t.a || s.b == t.b) continue;
    if (segments_intersect(mesh.nodes[s.a], mesh.nodes[s.b], mesh.nodes[t.a], mesh.nodes[t.b])) {
      bad.insert(s.curve);
      bad.insert(t.curve);
    }
  }
  return bad;
}

BoundaryMesh build_boundary_mesh(const Model& model, const SizeField& size, const std::vector<SizeIntegral>& integrals,
                                 const std::vector<int>& counts) {
  const std::vector<Curve>& curves = model.curves();
  BoundaryMesh mesh;
  // Geometry points first: the ends of curves, in model point order.
  std::set<int> end_points;
  for (const Curve& c : curves) {
    if (!c.periodic()) {
      end_points.insert(c.start_point());
      end_points.insert(c.end_point());
    }
  }
  std::map<int, std::uint32_t> point_node;
  for (const Point& p : model.points()) {
    if (!end_points.count(p.id)) continue;
    point_node.emplace(p.id, static_cast<std::uint32_t>(mesh.nodes.size()));
    mesh.point_nodes.emplace_back(p.id, static_cast<std::uint32_t>(mesh.nodes.size()));
    mesh.nodes.push_back(p.xy);
    mesh.node_entity.push_back({0, p.id, 0.0});
  }
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Curve& c = curves[i];
    CurveDiscretization d;
    d.curve = c.id();
    d.size_integral = integrals[i].total;
    d.params = equidistribute(c, size, integrals[i], counts[i]);
    int n = counts[i];
    d.nodes.resize(n + 1);
    std::size_t first_interior = 1;
    if (c.periodic()) {
      first_interior = 0;
    } else {
      d.nodes[0] = point_node.at(c.start_point());
      d.nodes[n] = point_node.at(c.end_point());
    }
    for (std::size_t k = first_interior; k < static_cast<std::size_t>(n); ++k) {
      d.nodes[k] = static_cast<std::uint32_t>(mesh.nodes.size());
      mesh.nodes.push_back(c.eval(d.params[k]));
      mesh.node_entity.push_back({1, c.id(), d.params[k]});
    }
    if (c.periodic()) d.nodes[n] = d.nodes[0];
    mesh.curves.push_back(std::move(d));
  }
  return mesh;
}

}  // namespace

SurfaceBoundary surface_boundary(const Model& model, const BoundaryMesh& boundary, int surface_id) {
  const PlaneSurface& surface = model.surface(surface_id);
  SurfaceBoundary result;
  result.surface = surface_id;
  for (const std::vector<CurveRef>& refs : surface_loops(model, surface)) {
    std::vector<std::uint32_t> nodes;
    std::vector<int> edge_curve;
    for (const CurveRef& ref : refs) {
      const CurveDiscretization* d = boundary.find(ref.curve);
      FRONTMESH_ASSERT(d != nullptr);
      std::size_t n = d->nodes.size() - 1;
      for (std::size_t k = 0; k < n; ++k) {
        nodes.push_back(ref.reversed ? d->nodes[n - k] : d->nodes[k]);
        edge_curve.push_back(ref.curve);
      }
    }
    // Orientation: outer loop counter-clockwise, holes clockwise (shoelace signed area).
    double area = 0.0;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      Vec2 p = boundary.nodes[nodes[k]], q = boundary.nodes[nodes[(k + 1) % nodes.size()]];
      area += cross(p, q);
    }
    bool want_ccw = result.loops.empty();
    if ((area > 0.0) != want_ccw) {
      // Reverse the loop: edge k (nodes k -> k+1) becomes an edge of the reversed sequence.
      std::reverse(nodes.begin(), nodes.end());
      std::reverse(edge_curve.begin(), edge_curve.end());
      // After reversing, edge i goes nodes[i] -> nodes[i+1], which was edge (size-2-i) before.
      std::rotate(edge_curve.begin(), edge_curve.begin() + 1, edge_curve.end());
    }
    result.loops.push_back(std::move(nodes));
    result.edge_curve.push_back(std::move(edge_curve));
  }
  return result;
}

Mesh boundary_mesh_to_mesh(const Model& model, const BoundaryMesh& boundary) {
  Mesh mesh;
  mesh.points = boundary.nodes;
  mesh.node_entity = boundary.node_entity;
  mesh.point_nodes = boundary.point_nodes;
  for (const CurveDiscretization& d : boundary.curves) {
    for (std::size_t k = 0; k + 1 < d.nodes.size(); ++k) {
      mesh.edges.push_back({d.nodes[k], d.nodes[k + 1]});
      mesh.edge_curve.push_back(d.curve);
    }
  }
  // Entities: geometry points that are nodes, all curves, all surfaces.
  auto physical_tags = [&model](int dim, int tag) {
    std::vector<int> tags;
    for (const PhysicalGroup& g : model.physicals()) {
      if (g.dim == dim && std::find(g.entities.begin(), g.entities.end(), tag) != g.entities.end()) {
        tags.push_back(g.tag);
      }
    }
    return tags;
  };
  for (auto [point_id, node] : boundary.point_nodes) {
    MeshEntity e;
    e.dim = 0;
    e.tag = point_id;
    e.point = boundary.nodes[node];
    e.box.add(e.point);
    e.physical_tags = physical_tags(0, point_id);
    mesh.entities.push_back(std::move(e));
  }
  for (const Curve& c : model.curves()) {
    MeshEntity e;
    e.dim = 1;
    e.tag = c.id();
    const CurveDiscretization* d = boundary.find(c.id());
    for (std::uint32_t v : d->nodes) e.box.add(boundary.nodes[v]);
    if (!c.periodic()) e.bounding = {c.start_point(), -c.end_point()};
    e.physical_tags = physical_tags(1, c.id());
    mesh.entities.push_back(std::move(e));
  }
  for (const PlaneSurface& s : model.surfaces()) {
    MeshEntity e;
    e.dim = 2;
    e.tag = s.id;
    for (int loop_id : s.loops) {
      for (const CurveRef& ref : model.loop(loop_id).curves) {
        e.bounding.push_back(ref.signed_id());
        const CurveDiscretization* d = boundary.find(ref.curve);
        for (std::uint32_t v : d->nodes) e.box.add(boundary.nodes[v]);
      }
    }
    e.physical_tags = physical_tags(2, s.id);
    mesh.entities.push_back(std::move(e));
  }
  for (const PhysicalGroup& g : model.physicals()) mesh.physicals.push_back({g.dim, g.tag, g.name});
  return mesh;
}

}  // namespace frontmesh
