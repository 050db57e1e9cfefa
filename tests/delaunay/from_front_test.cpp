// Stage (3) from stage (2)'s own triangles (delaunay_from_front) and the half-edge operations it
// rests on: Lawson's flips reach the Delaunay triangulation from any triangulation, the
// renumbering gives the constructor's numbering, pockets left open are closed, and anything that
// is not a triangulation of the domain is refused (the mesher then triangulates the points).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <set>
#include <vector>

#include "cases.h"
#include "frontmesh/boundary.h"
#include "frontmesh/delaunay.h"
#include "frontmesh/front.h"
#include "frontmesh/geo.h"
#include "frontmesh/halfedge.h"
#include "frontmesh/sizing.h"
#include "mesh/edge_order.h"
#include "support/paths.h"

namespace frontmesh {
namespace {

std::size_t not_locally_delaunay(const HalfEdgeMesh& m) {
  std::size_t bad = 0;
  for (std::uint32_t e = 0; e < 3 * m.triangle_count(); ++e) bad += m.locally_delaunay(e) ? 0 : 1;
  return bad;
}

// A fan over points in convex position (on an ellipse, not cocircular) is as far from Delaunay
// as a triangulation gets: the flips must reach every edge, also the sides of each flipped
// quadrilateral.
TEST(MakeDelaunay, FlipsAFanToDelaunay) {
  for (std::uint64_t seed : {1, 2, 3}) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
    std::vector<double> angles(300);
    for (double& a : angles) a = angle(random);
    std::sort(angles.begin(), angles.end());
    std::vector<Vec2> points;
    for (double a : angles) points.push_back({2.0 * std::cos(a), std::sin(a)});
    std::vector<Triangle> fan;
    for (std::uint32_t i = 1; i + 1 < points.size(); ++i) fan.push_back({0, i, i + 1});
    HalfEdgeMesh m(points, fan);
    ASSERT_GT(not_locally_delaunay(m), 0u);
    EXPECT_GT(m.make_delaunay(), 0u);
    m.check();
    EXPECT_EQ(not_locally_delaunay(m), 0u) << "seed " << seed;
    EXPECT_EQ(m.make_delaunay(), 0u) << "seed " << seed;
  }
}

// sort_triangles numbers a mesh as the constructor numbers its triangles rotated and sorted.
TEST(HalfEdgeMesh, SortTrianglesNumbersAsTheConstructor) {
  testing::Case c = testing::random_holes(3000, 7);
  std::vector<Triangle> triangles = triangulate_incremental(c.points, c.loops);
  std::mt19937_64 random(11);
  std::shuffle(triangles.begin(), triangles.end(), random);
  for (Triangle& t : triangles) std::rotate(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(random() % 3), t.end());
  HalfEdgeMesh renumbered(c.points, triangles);
  renumbered.sort_triangles();
  renumbered.check();
  std::vector<Triangle> sorted = testing::canonical(triangles);
  HalfEdgeMesh built(c.points, sorted);
  ASSERT_EQ(renumbered.triangle_count(), built.triangle_count());
  for (std::uint32_t e = 0; e < 3 * built.triangle_count(); ++e) {
    ASSERT_EQ(renumbered.origin(e), built.origin(e)) << "half-edge " << e;
    ASSERT_EQ(renumbered.twin(e), built.twin(e)) << "half-edge " << e;
  }
  for (std::uint32_t v = 0; v < c.points.size(); ++v) {
    ASSERT_EQ(renumbered.outgoing(v), built.outgoing(v)) << "vertex " << v;
    ASSERT_EQ(renumbered.on_boundary(v), built.on_boundary(v)) << "vertex " << v;
  }
}

struct StageTwo {
  std::vector<Vec2> points;
  std::vector<std::vector<std::uint32_t>> loops;
  InteriorPoints interior;
};

StageTwo stage_two(const char* name, double piece_triangles) {
  Model model = read_geo_file(testing::shared_case(name)).model;
  SizeField size = SizeField::from_model(model);
  BoundaryMesh boundary = discretize_boundary(model, size);
  SurfaceBoundary sb = surface_boundary(model, boundary, model.surfaces().front().id);
  FrontOptions options;
  options.keep_triangles = true;
  options.piece_triangles = piece_triangles;
  StageTwo r{boundary.nodes, sb.loops, place_interior_points(boundary.nodes, sb.loops, size, options)};
  r.points.insert(r.points.end(), r.interior.points.begin(), r.interior.points.end());
  return r;
}

// On the shared cases, with one front and in pieces: the front's triangles are a triangulation
// of the domain, and after the flips the constrained Delaunay one, triangle for triangle as
// triangulate_incremental makes it. The points do not depend on keep_triangles.
TEST(FromFront, TheIncrementalTrianglesFromTheFrontsOwn) {
  for (const char* name : {"naca0012_f5.geo", "naca0012_f6.geo"}) {
    for (double piece_triangles : {0.0, 200.0}) {
      StageTwo s = stage_two(name, piece_triangles);
      SCOPED_TRACE(::testing::Message() << name << ", piece_triangles " << piece_triangles);
      if (piece_triangles > 0) {
        EXPECT_GE(s.interior.stats.pieces, 4);
      } else {
        EXPECT_EQ(s.interior.stats.pieces, 1);
      }
      EXPECT_TRUE(s.interior.triangulation.open.empty());
      EXPECT_EQ(s.interior.triangulation.origin.size(), 3 * s.interior.stats.steps - 3 * s.interior.stats.deferred -
                                                            3 * s.interior.stats.set_aside -
                                                            3 * s.interior.stats.left_to_seams);
      {
        Model model = read_geo_file(testing::shared_case(name)).model;
        SizeField size = SizeField::from_model(model);
        BoundaryMesh boundary = discretize_boundary(model, size);
        FrontOptions plain;
        plain.piece_triangles = piece_triangles;
        EXPECT_EQ(place_interior_points(boundary.nodes, s.loops, size, plain).points, s.interior.points);
      }
      std::vector<Triangle> expected = testing::canonical(triangulate_incremental(s.points, s.loops));
      std::vector<Vec2> points = s.points;
      FromFrontStats stats;
      std::optional<HalfEdgeMesh> m = delaunay_from_front(points, std::move(s.interior.triangulation), s.loops, 1, &stats);
      ASSERT_TRUE(m.has_value());
      EXPECT_TRUE(points.empty());  // moved into the mesh
      m->check();
      EXPECT_GT(stats.flips, 0u);
      EXPECT_EQ(stats.pocket_triangles, 0u);
      EXPECT_EQ(not_locally_delaunay(*m), 0u);
      EXPECT_EQ(m->triangles(), expected);
    }
  }
}

// A triangulation with some triangles taken out, as stage 2 leaves pockets: the open segments
// are their sides not shared with another removed triangle (the pocket on their left), with the
// half-edge across them (kNone on the boundary).
FrontTriangulation with_pockets(const std::vector<Triangle>& triangles, const std::set<std::uint32_t>& removed,
                                std::size_t point_count) {
  HalfEdgeMesh m(std::vector<Vec2>(point_count), triangles);
  FrontTriangulation f;
  std::vector<std::uint32_t> slot(triangles.size(), kNone);
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    if (removed.count(t)) continue;
    slot[t] = static_cast<std::uint32_t>(f.origin.size() / 3);
    f.origin.insert(f.origin.end(), triangles[t].begin(), triangles[t].end());
  }
  auto moved = [&](std::uint32_t e) { return e == kNone || slot[e / 3] == kNone ? kNone : 3 * slot[e / 3] + e % 3; };
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t e = 3 * t + k, twin = m.twin(e);
      if (!removed.count(t)) {
        f.twin.push_back(moved(twin));
      } else if (twin == kNone || !removed.count(twin / 3)) {
        f.open.push_back({m.origin(e), m.target(e), moved(twin)});
      }
    }
  }
  return f;
}

// The pockets are triangulated and joined: one triangle, two sharing an edge, one on the
// boundary, two meeting at a single vertex (loops that touch), and the constrained Delaunay
// triangulation comes back.
TEST(FromFront, ClosesPockets) {
  testing::Case c = testing::random_holes(600, 3);
  std::vector<Triangle> triangles = testing::canonical(triangulate_incremental(c.points, c.loops));
  HalfEdgeMesh m(c.points, triangles);
  // An inner triangle (no boundary vertex, and five triangles or more around its first
  // corner), a neighbour of it, a triangle with a boundary edge, and two inner triangles that
  // share one vertex but no edge.
  auto fan_of = [&](std::uint32_t v) {
    std::vector<std::uint32_t> fan;
    m.for_outgoing(v, [&](std::uint32_t e) { fan.push_back(e / 3); });
    return fan;
  };
  std::uint32_t inner = kNone, boundary = kNone;
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    bool on_boundary = false, has_boundary_edge = false;
    for (std::uint32_t k = 0; k < 3; ++k) {
      on_boundary = on_boundary || m.on_boundary(m.origin(3 * t + k));
      has_boundary_edge = has_boundary_edge || m.twin(3 * t + k) == kNone;
    }
    if (!on_boundary && inner == kNone && fan_of(m.origin(3 * t)).size() >= 5) inner = t;
    if (has_boundary_edge && boundary == kNone) boundary = t;
  }
  ASSERT_NE(inner, kNone);
  ASSERT_NE(boundary, kNone);
  const std::uint32_t neighbour = m.twin(3 * inner) / 3;
  // Around the inner triangle's first corner, the triangle two steps on shares only that vertex.
  const std::vector<std::uint32_t> fan = fan_of(m.origin(3 * inner));
  const auto at = static_cast<std::size_t>(std::find(fan.begin(), fan.end(), inner) - fan.begin());
  const std::uint32_t touching = fan[(at + 3) % fan.size()];
  const std::vector<std::set<std::uint32_t>> cases = {
      {inner}, {inner, neighbour}, {boundary}, {inner, touching}, {inner, neighbour, boundary, touching}};
  for (const std::set<std::uint32_t>& removed : cases) {
    FrontTriangulation f = with_pockets(triangles, removed, c.points.size());
    ASSERT_FALSE(f.open.empty());
    std::vector<Vec2> points = c.points;
    FromFrontStats stats;
    std::optional<HalfEdgeMesh> closed = delaunay_from_front(points, std::move(f), c.loops, 1, &stats);
    ASSERT_TRUE(closed.has_value()) << removed.size() << " triangles removed";
    closed->check();
    EXPECT_EQ(stats.pocket_triangles, removed.size());
    EXPECT_EQ(closed->triangles(), triangles) << removed.size() << " triangles removed";
  }
}

// What is not a triangulation of the domain is refused, and the points are left as they were.
TEST(FromFront, RefusesWhatIsNotATriangulation) {
  testing::Case c = testing::random_holes(400, 5);
  std::vector<Triangle> triangles = testing::canonical(triangulate_incremental(c.points, c.loops));
  HalfEdgeMesh m(c.points, triangles);
  auto refused = [&](FrontTriangulation f, const char* what) {
    std::vector<Vec2> points = c.points;
    EXPECT_FALSE(delaunay_from_front(points, std::move(f), c.loops).has_value()) << what;
    EXPECT_EQ(points, c.points) << what;
  };
  FrontTriangulation whole = with_pockets(triangles, {}, c.points.size());
  {
    std::vector<Vec2> points = c.points;
    ASSERT_TRUE(delaunay_from_front(points, whole, c.loops).has_value());
  }
  // A hole without open segments: twinless half-edges off the boundary.
  FrontTriangulation holed = with_pockets(triangles, {5}, c.points.size());
  holed.open.clear();
  refused(holed, "a missing triangle");
  // A pocket holding a point: the star of an inner vertex taken out.
  std::uint32_t inner = kNone;
  for (std::uint32_t v = 0; v < c.points.size() && inner == kNone; ++v) {
    if (!m.on_boundary(v)) inner = v;
  }
  std::set<std::uint32_t> star;
  m.for_outgoing(inner, [&](std::uint32_t e) { star.insert(e / 3); });
  refused(with_pockets(triangles, star, c.points.size()), "a point inside a pocket");
  // A triangle turned clockwise.
  FrontTriangulation turned = whole;
  std::swap(turned.origin[0], turned.origin[1]);
  refused(turned, "a clockwise triangle");
  // A twin pointing at the wrong half-edge.
  FrontTriangulation crossed = whole;
  std::uint32_t e = 0;
  while (crossed.twin[e] == kNone) ++e;
  const std::uint32_t f = crossed.twin[e];
  crossed.twin[e] = kNone;
  crossed.twin[f] = kNone;
  refused(crossed, "an inner edge without twins");
  // The loops' edges must all be there: a loop edge missing from the half-edges.
  std::vector<std::vector<std::uint32_t>> other = c.loops;
  std::reverse(other[0].begin(), other[0].end());
  std::vector<Vec2> points = c.points;
  EXPECT_FALSE(delaunay_from_front(points, whole, other).has_value()) << "the outer loop reversed";
}

}  // namespace
}  // namespace frontmesh
