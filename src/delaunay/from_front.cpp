// Stage (3) from the triangles stage (2) formed. See delaunay.h (delaunay_from_front).
#include <algorithm>
#include <unordered_map>

#include "frontmesh/delaunay.h"
#include "frontmesh/predicates.h"

namespace frontmesh {

namespace {

std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

// Triangulates the pockets bounded by formed.open (the unmeshed region on the left of those
// segments, holding no point: every point of the front is a corner of a formed triangle) with
// triangulate_incremental, and appends their triangles, paired with each other and with the
// half-edges on the right of the open segments. False when the open segments do not make
// closed loops that triangulator accepts (nothing is appended then).
bool close_pockets(const std::vector<Vec2>& points, FrontTriangulation& formed, std::size_t& pocket_triangles) {
  using Open = FrontTriangulation::Open;
  const std::vector<Open>& open = formed.open;
  std::unordered_map<std::uint32_t, std::uint32_t> local;  // node -> pocket node
  std::vector<std::uint32_t> global;
  std::vector<Vec2> pocket_points;
  auto local_of = [&](std::uint32_t v) {
    auto [it, inserted] = local.emplace(v, static_cast<std::uint32_t>(global.size()));
    if (inserted) {
      global.push_back(v);
      pocket_points.push_back(points[v]);
    }
    return it->second;
  };
  // The loops: from each segment not yet taken, the segments that follow it (any one not taken
  // leaving its end: a front has as many segments in as out at every node) until it closes.
  std::unordered_multimap<std::uint32_t, std::uint32_t> leaving;  // node -> open segment
  std::unordered_map<std::uint64_t, std::uint32_t> right;        // a -> b -> its right half-edge
  for (std::uint32_t i = 0; i < open.size(); ++i) {
    leaving.emplace(open[i].a, i);
    if (!right.emplace(key(open[i].a, open[i].b), open[i].right).second) return false;
  }
  std::vector<char> taken(open.size(), 0);
  std::vector<std::vector<std::uint32_t>> loops;
  for (std::uint32_t first = 0; first < open.size(); ++first) {
    if (taken[first]) continue;
    std::vector<std::uint32_t> loop;
    std::uint32_t s = first;
    for (;;) {
      taken[s] = 1;
      loop.push_back(local_of(open[s].a));
      if (open[s].b == open[first].a) break;
      auto [lo, hi] = leaving.equal_range(open[s].b);
      auto next = std::find_if(lo, hi, [&](const auto& entry) { return !taken[entry.second]; });
      if (next == hi) return false;
      s = next->second;
    }
    loops.push_back(std::move(loop));
  }
  std::vector<Triangle> triangles;
  try {
    triangles = triangulate_incremental(pocket_points, loops);
  } catch (const MeshingError&) {
    return false;
  }
  // Pair the pockets' half-edges: with each other, else with the open segment they lie on.
  std::unordered_map<std::uint64_t, std::uint32_t> half_edge;
  const auto first_edge = static_cast<std::uint32_t>(formed.origin.size());
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    for (std::uint32_t k = 0; k < 3; ++k) {
      half_edge.emplace(key(global[triangles[t][k]], global[triangles[t][(k + 1) % 3]]), first_edge + 3 * t + k);
    }
  }
  std::vector<std::uint32_t> origin, twin;
  std::size_t on_open = 0;
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t a = global[triangles[t][k]], b = global[triangles[t][(k + 1) % 3]];
      origin.push_back(a);
      if (auto inner = half_edge.find(key(b, a)); inner != half_edge.end()) {
        twin.push_back(inner->second);
      } else if (auto outer = right.find(key(a, b)); outer != right.end()) {
        twin.push_back(outer->second);
        ++on_open;
      } else {
        return false;
      }
    }
  }
  if (on_open != open.size()) return false;
  formed.origin.insert(formed.origin.end(), origin.begin(), origin.end());
  formed.twin.insert(formed.twin.end(), twin.begin(), twin.end());
  for (std::uint32_t e = first_edge; e < formed.origin.size(); ++e) {
    const std::uint32_t f = formed.twin[e];
    if (f != kNone && f < first_edge) formed.twin[f] = e;
  }
  formed.open.clear();
  pocket_triangles = triangles.size();
  return true;
}

// The half-edges make a triangulation of the domain the loops bound: every triangle
// counter-clockwise (exact orient2d), every twin pair the same edge both ways, and the
// half-edges without a twin exactly the loops' edges, each once. (Then the triangles cover the
// domain once: on its boundary they cover it once, and across every inner edge the two
// triangles lie on its two sides.) And every point is a corner.
bool is_triangulation(const std::vector<Vec2>& points, const FrontTriangulation& formed,
                      const std::vector<std::vector<std::uint32_t>>& loops) {
  const std::vector<std::uint32_t>& origin = formed.origin;
  const std::vector<std::uint32_t>& twin = formed.twin;
  if (origin.size() % 3 != 0 || twin.size() != origin.size() || !formed.open.empty()) return false;
  auto next = [](std::uint32_t e) { return e % 3 == 2 ? e - 2 : e + 1; };
  std::vector<std::uint64_t> boundary;
  for (const std::vector<std::uint32_t>& loop : loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) boundary.push_back(key(loop[i], loop[(i + 1) % loop.size()]));
  }
  std::sort(boundary.begin(), boundary.end());
  if (std::adjacent_find(boundary.begin(), boundary.end()) != boundary.end()) return false;
  std::vector<char> seen(boundary.size(), 0), corner(points.size(), 0);
  for (std::uint32_t v : origin) {
    if (v >= points.size()) return false;
    corner[v] = 1;
  }
  if (std::find(corner.begin(), corner.end(), 0) != corner.end()) return false;
  for (std::uint32_t e = 0; e < origin.size(); ++e) {
    const std::uint32_t f = twin[e];
    if (f == kNone) {
      auto at = std::lower_bound(boundary.begin(), boundary.end(), key(origin[e], origin[next(e)]));
      if (at == boundary.end() || *at != key(origin[e], origin[next(e)])) return false;
      char& once = seen[static_cast<std::size_t>(at - boundary.begin())];
      if (once) return false;
      once = 1;
    } else if (f >= origin.size() || twin[f] != e || origin[f] != origin[next(e)] || origin[next(f)] != origin[e]) {
      return false;
    }
  }
  if (std::find(seen.begin(), seen.end(), 0) != seen.end()) return false;
  for (std::size_t t = 0; t < origin.size(); t += 3) {
    if (orientation(points[origin[t]], points[origin[t + 1]], points[origin[t + 2]]) != Sign::positive) return false;
  }
  return true;
}

}  // namespace

std::optional<HalfEdgeMesh> delaunay_from_front(std::vector<Vec2>& points, FrontTriangulation formed,
                                                const std::vector<std::vector<std::uint32_t>>& loops, int threads,
                                                FromFrontStats* stats) {
  std::size_t pocket_triangles = 0;
  if (!formed.open.empty() && !close_pockets(points, formed, pocket_triangles)) return std::nullopt;
  if (!is_triangulation(points, formed, loops)) return std::nullopt;
  HalfEdgeMesh mesh(std::move(points), std::move(formed.origin), std::move(formed.twin));
  points.clear();
  std::size_t flips = mesh.make_delaunay(threads);
  mesh.sort_triangles();
  if (stats) {
    stats->pocket_triangles = pocket_triangles;
    stats->flips = flips;
  }
  return mesh;
}

}  // namespace frontmesh
