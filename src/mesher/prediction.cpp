// The mesher's predicted triangle count. See prediction.h.
#include "mesher/prediction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "frontmesh/delaunay.h"

namespace frontmesh::detail {

LocalSurface local_surface(const Model& model, const BoundaryMesh& boundary, int surface_id) {
  SurfaceBoundary sb = surface_boundary(model, boundary, surface_id);
  LocalSurface local;
  std::vector<std::uint32_t> local_of(boundary.nodes.size(), kNone);
  for (const std::vector<std::uint32_t>& loop : sb.loops) {
    std::vector<std::uint32_t> local_loop;
    for (std::uint32_t v : loop) {
      if (local_of[v] == kNone) {
        local_of[v] = static_cast<std::uint32_t>(local.global.size());
        local.global.push_back(v);
      }
      local_loop.push_back(local_of[v]);
    }
    local.loops.push_back(std::move(local_loop));
  }
  local.points.reserve(local.global.size());
  for (std::uint32_t v : local.global) local.points.push_back(boundary.nodes[v]);
  return local;
}

namespace {

constexpr double kEquilateral = 0.4330127018922193;  // sqrt(3) / 4

// The count density 1 / (sqrt(3)/4 rho^2) of a size (0 where the size is undefined), as the
// integrals below compute it.
double count_density(double h) { return h > 0.0 ? 1.0 / (kEquilateral * h * h) : 0.0; }

using Corners = std::array<Vec2, 3>;

// The four children of (a, b, c), each with its corners in its own order, so that a child's
// centroid is computed the same way by its parent (which samples it) and by itself.
std::array<Corners, 4> children(Vec2 a, Vec2 b, Vec2 c) {
  Vec2 ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
  return {{{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}}};
}
Vec2 centroid(const Corners& t) { return (t[0] + t[1] + t[2]) / 3.0; }
double area_of(Vec2 a, Vec2 b, Vec2 c) { return 0.5 * std::fabs(cross(b - a, c - a)); }
// The four children's rule (from their centroids' densities d) and the test that stops the
// splitting: it agrees with the one-point rule `coarse` to 1 % (or a thousandth of a triangle).
double fine_rule(double area, const std::array<double, 4>& d) { return 0.25 * area * (d[0] + d[1] + d[2] + d[3]); }
bool settled(double fine, double coarse) { return std::fabs(fine - coarse) <= 0.01 * fine + 1e-3; }

// The integral of dA / (sqrt(3)/4 rho^2) over one triangle, by recursive splitting into four
// where the one-point rule and the rule on the four children disagree.
// size(p) gives rho at p (NaN or <= 0 where undefined: no contribution). `centre` is the density
// at the triangle's centroid when the caller has it (a parent's sample for this child).
template <class Size>
double triangle_count_integral(const Size& size, Vec2 a, Vec2 b, Vec2 c, int depth, std::size_t& budget,
                               std::optional<double> centre = std::nullopt) {
  auto density = [&size](Vec2 p) { return count_density(size(p)); };
  const std::array<Corners, 4> kids = children(a, b, c);
  double area = area_of(a, b, c);
  double coarse = area * (centre ? *centre : density(centroid({a, b, c})));
  std::array<double, 4> d;
  for (int j = 0; j < 4; ++j) d[j] = density(centroid(kids[j]));
  double fine = fine_rule(area, d);
  if (depth <= 0 || budget < 4 || settled(fine, coarse)) return fine;
  budget -= 4;
  // The children in turn (the budget they share is spent in this order), summed left to right.
  double sum = triangle_count_integral(size, kids[0][0], kids[0][1], kids[0][2], depth - 1, budget, d[0]);
  for (int j = 1; j < 4; ++j) {
    sum = sum + triangle_count_integral(size, kids[j][0], kids[j][1], kids[j][2], depth - 1, budget, d[j]);
  }
  return sum;
}

// triangle_count_integral over many top triangles at once, the same sums bit for bit, with the
// sizes asked in batches: the trees of the recursion are first grown breadth first (a level's
// centroids evaluated in one call of `sizes(points, roots, n, out)`, roots[i] the top triangle of
// point i), then summed depth first with the recursion's own formulas and budgets. The growth
// stops at a tree's share of the budget (the depth-first sum cannot split more nodes); where the
// sum needs a node the growth did not reach, triangle_count_integral itself takes over (one size
// at a time, through `size(root, p)`).
class CountIntegral {
 public:
  struct Top {
    Vec2 a, b, c;
  };

  // Adds each top triangle's integral to `total`, in order (as `total += integral` per triangle).
  // The top triangles are taken kGroup at a time, so that the grown trees stay small (a few
  // thousand nodes on the shared cases) while a level still makes batches of hundreds of points.
  template <class Sizes, class Size>
  static void add(double& total, const std::vector<Top>& tops, int depth, std::size_t share, Sizes&& sizes,
                  Size&& size) {
    constexpr std::size_t kGroup = 128;
    std::vector<std::uint32_t> shifted;  // a batch's roots in the callers' numbering
    for (std::size_t first = 0; first < tops.size(); first += kGroup) {
      const std::uint32_t offset = static_cast<std::uint32_t>(first);
      const std::size_t count = std::min(kGroup, tops.size() - first);
      // The group's tree roots are numbered from 0; the callers' from the first top triangle.
      auto group_sizes = [&](const Vec2* p, const std::uint32_t* roots, std::size_t n, double* out) {
        shifted.assign(roots, roots + n);
        for (std::uint32_t& r : shifted) r += offset;
        sizes(p, shifted.data(), n, out);
      };
      CountIntegral integral;
      integral.grow(tops.data() + first, count, depth, share, group_sizes);
      for (std::uint32_t r = 0; r < count; ++r) {
        std::size_t mine = share;
        auto one = [&size, r, offset](Vec2 p) { return size(r + offset, p); };
        total += integral.sum(r, mine, one);
      }
    }
  }

 private:
  struct Node {
    Vec2 a, b, c;
    double centre = 0.0;  // density at the centroid
    std::array<double, 4> d{};  // densities at the children's centroids
    std::uint32_t child = kNone;  // the first of four, or kNone
    std::uint32_t root = 0;
    int depth = 0;
  };

  template <class Sizes>
  void grow(const Top* tops, std::size_t count, int depth, std::size_t share, Sizes& sizes) {
    std::vector<Vec2> points;
    std::vector<std::uint32_t> roots;
    std::vector<double> values;
    auto evaluate = [&] {
      values.resize(points.size());
      sizes(points.data(), roots.data(), points.size(), values.data());
      for (double& v : values) v = count_density(v);
    };
    // The top triangles' own centroids.
    nodes_.reserve(count);
    for (std::uint32_t r = 0; r < count; ++r) {
      nodes_.push_back({tops[r].a, tops[r].b, tops[r].c, 0.0, {}, kNone, r, depth});
      points.push_back(centroid({tops[r].a, tops[r].b, tops[r].c}));
      roots.push_back(r);
    }
    evaluate();
    for (std::size_t i = 0; i < count; ++i) nodes_[i].centre = values[i];
    std::vector<std::size_t> splits(count, 0);  // per tree
    std::size_t first = 0, last = nodes_.size();  // the level being evaluated
    while (first < last) {
      points.clear();
      roots.clear();
      for (std::size_t k = first; k < last; ++k) {
        const Node& n = nodes_[k];
        for (const Corners& t : children(n.a, n.b, n.c)) points.push_back(centroid(t));
        roots.insert(roots.end(), 4, n.root);
      }
      evaluate();
      for (std::size_t k = first; k < last; ++k) {
        for (int j = 0; j < 4; ++j) nodes_[k].d[j] = values[4 * (k - first) + j];
      }
      // The next level: the nodes the depth-first sum would split, within each tree's share and
      // the group's node limit.
      for (std::size_t k = first; k < last; ++k) {
        if (!would_split(nodes_[k]) || 4 * (splits[nodes_[k].root] + 1) > share || nodes_.size() + 4 > kMaxNodes) {
          continue;
        }
        ++splits[nodes_[k].root];
        const Node n = nodes_[k];
        nodes_[k].child = static_cast<std::uint32_t>(nodes_.size());
        for (int j = 0; const Corners& t : children(n.a, n.b, n.c)) {
          nodes_.push_back({t[0], t[1], t[2], n.d[j++], {}, kNone, n.root, n.depth - 1});
        }
      }
      first = last;
      last = nodes_.size();
    }
  }

  // triangle_count_integral's rules and test (the budget aside).
  static double fine_of(const Node& n) { return fine_rule(area_of(n.a, n.b, n.c), n.d); }
  static bool converged(const Node& n) { return settled(fine_of(n), area_of(n.a, n.b, n.c) * n.centre); }
  static bool would_split(const Node& n) { return n.depth > 0 && !converged(n); }

  template <class Size>
  double sum(std::uint32_t k, std::size_t& budget, Size& size) const {
    const Node& n = nodes_[k];
    double fine = fine_of(n);
    if (n.depth <= 0 || budget < 4 || converged(n)) return fine;
    budget -= 4;
    // The children in turn, summed left to right as the recursion does; beyond what was grown,
    // the recursion itself, from the children's known centroid densities.
    const std::array<Corners, 4> kids = children(n.a, n.b, n.c);
    auto child = [&](std::uint32_t j) {
      if (n.child != kNone) return sum(n.child + j, budget, size);
      return triangle_count_integral(size, kids[j][0], kids[j][1], kids[j][2], n.depth - 1, budget, n.d[j]);
    };
    double s = child(0);
    for (std::uint32_t j = 1; j < 4; ++j) s = s + child(j);
    return s;
  }

  // At most this many nodes are grown per group (about 7 MB); beyond, the depth-first sum asks
  // the sizes one at a time. The NACA case stays below it (at 1e6: 16,300 nodes per group on
  // average, 39,600 at most).
  static constexpr std::size_t kMaxNodes = std::size_t{1} << 16;

  std::vector<Node> nodes_;
};

}  // namespace

double predicted_triangles(const Model& model, const BoundaryMesh& boundary, const SizeField& size,
                           const std::vector<double>* point_sizes, SizeQueries queries) {
  double total = 0.0;
  std::size_t budget = 4'000'000;  // rho evaluations at most, whatever the size of the mesh
  for (const PlaneSurface& surface : model.surfaces()) {
    LocalSurface local = local_surface(model, boundary, surface.id);
    std::vector<Triangle> triangles = triangulate_incremental(local.points, local.loops);
    std::size_t share = std::max<std::size_t>(budget / std::max<std::size_t>(triangles.size(), 1), 16);
    std::vector<CountIntegral::Top> tops;
    // Per top triangle, the point sizes at its corners and twice its area (the interpolation).
    struct Corners {
      double la, lb, lc, twice_area;
    };
    std::vector<Corners> corners;
    for (const Triangle& t : triangles) {
      Vec2 a = local.points[t[0]], b = local.points[t[1]], c = local.points[t[2]];
      tops.push_back({a, b, c});
      if (point_sizes) {
        corners.push_back({(*point_sizes)[local.global[t[0]]], (*point_sizes)[local.global[t[1]]],
                           (*point_sizes)[local.global[t[2]]], cross(b - a, c - a)});
      }
    }
    // The point size at p interpolated in top triangle r (as the extension field will).
    auto point_lc = [&](std::uint32_t r, Vec2 p) {
      const Corners& k = corners[r];
      const CountIntegral::Top& t = tops[r];
      if (k.twice_area == 0.0) return std::min({k.la, k.lb, k.lc});
      double wb = cross(p - t.a, t.c - t.a) / k.twice_area, wc = cross(t.b - t.a, p - t.a) / k.twice_area;
      return (1.0 - wb - wc) * k.la + wb * k.lb + wc * k.lc;
    };
    std::vector<double> lcs;
    auto sizes = [&](const Vec2* p, const std::uint32_t* roots, std::size_t n, double* out) {
      if (!point_sizes) return size.at_or_nan(p, nullptr, n, out);
      lcs.resize(n);
      for (std::size_t i = 0; i < n; ++i) lcs[i] = point_lc(roots[i], p[i]);
      size.at_or_nan(p, lcs.data(), n, out);
    };
    auto one = [&](std::uint32_t r, Vec2 p) {
      return point_sizes ? size.at_or_nan(p, point_lc(r, p)) : size.at_or_nan(p);
    };
    if (queries == SizeQueries::batched) {
      CountIntegral::add(total, tops, 24, share, sizes, one);
      continue;
    }
    for (std::uint32_t r = 0; r < tops.size(); ++r) {
      std::size_t mine = share;
      total += triangle_count_integral([&one, r](Vec2 p) { return one(r, p); }, tops[r].a, tops[r].b, tops[r].c, 24,
                                       mine);
    }
  }
  return total;
}

}  // namespace frontmesh::detail
