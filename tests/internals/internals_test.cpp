// The library's private data structures that the speed work rests on: the linear edge grouping
// and triangle sort, the bounding box, the quadtree's queries (superset of every item that meets
// the box, on graded trees and far from the origin, alone and in one joint descent), the front's
// reuse of segment ids (with their attempt counts), the Delaunay scan of the half-edge mesh, and
// the threads (chunked loops; smoothing and the Delaunay scan give the same mesh on any count).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "front/front_state.h"
#include "front/spatial_index.h"
#include "core/parallel.h"
#include "frontmesh/halfedge.h"
#include "frontmesh/smooth.h"
#include "mesh/edge_order.h"

namespace frontmesh {
namespace {

TEST(EdgeOrder, SameOrderAsSortingTheKeys) {
  std::mt19937_64 random(7);
  for (std::size_t vertices : {1u, 2u, 5u, 40u, 1000u}) {
    std::uniform_int_distribution<std::uint32_t> vertex(0, static_cast<std::uint32_t>(vertices - 1));
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges(3 * vertices + 7);
    for (auto& e : edges) e = {vertex(random), vertex(random)};
    // Some edges twice and three times, in both directions.
    for (std::size_t i = 0; i + 2 < edges.size(); i += 5) {
      edges[i + 1] = {edges[i].second, edges[i].first};
      if (i % 3 == 0) edges[i + 2] = edges[i];
    }
    // A fan: vertex 0 in more edges than the insertion sort takes (> 32 in its bucket), with
    // repeated keys in both directions.
    if (vertices >= 40) {
      for (std::uint32_t k = 0; k < 60; ++k) {
        std::uint32_t v = 1 + (k * 7) % 31;
        edges.push_back(k % 2 ? std::pair{0u, v} : std::pair{v, 0u});
      }
    }
    std::vector<std::uint32_t> got;
    std::vector<std::size_t> group_starts;
    detail::for_each_edge_group(edges.size(), [&](std::size_t i) { return edges[i]; },
                                [&](const std::uint32_t* first, const std::uint32_t* last) {
                                  group_starts.push_back(got.size());
                                  got.insert(got.end(), first, last);
                                });
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
    for (std::uint32_t i = 0; i < edges.size(); ++i) {
      auto [a, b] = edges[i];
      keyed.push_back({(static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b), i});
    }
    std::sort(keyed.begin(), keyed.end());
    ASSERT_EQ(got.size(), keyed.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], keyed[i].second) << "position " << i;
    // A group starts exactly where the key changes.
    std::vector<std::size_t> key_changes;
    for (std::size_t i = 0; i < keyed.size(); ++i) {
      if (i == 0 || keyed[i].first != keyed[i - 1].first) key_changes.push_back(i);
    }
    EXPECT_EQ(group_starts, key_changes);
  }
}

// Random points and segments in a size-graded tree; every query must report at least every point
// inside its box and every segment whose box meets it (and may report more).
void check_queries(Vec2 origin, double extent, std::uint64_t seed) {
  auto size = [&](Vec2 p) {
    double d = std::hypot(p.x - origin.x, p.y - origin.y) / extent;
    return extent * (0.002 + 0.05 * d);
  };
  BBox box;
  box.add({origin.x - extent, origin.y - extent});
  box.add({origin.x + extent, origin.y + extent});
  QuadIndex index(box, size, 2.5);
  ASSERT_GT(index.leaf_count(), 100u);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> coordinate(-extent, extent), unit(0.0, 1.0);
  std::vector<Vec2> points;
  std::vector<std::pair<Vec2, Vec2>> segments;
  for (std::uint32_t i = 0; i < 3000; ++i) {
    Vec2 p{origin.x + coordinate(random), origin.y + coordinate(random)};
    points.push_back(p);
    index.insert_point(i, p);
    // Segments as long as the local size, some far shorter (down to 1e-9 of it).
    double length = size(p) * (i % 7 == 0 ? 1e-9 : 0.2 + unit(random));
    double angle = 6.283185307179586 * unit(random);
    Vec2 q{p.x + length * std::cos(angle), p.y + length * std::sin(angle)};
    segments.push_back({p, q});
    index.insert_segment(i, p, q);
  }
  // Remove a third of both: removed items must not come back.
  std::vector<char> live(points.size(), 1);
  for (std::uint32_t i = 0; i < points.size(); i += 3) {
    index.remove_point(i);
    index.remove_segment(i);
    live[i] = 0;
  }
  for (int query = 0; query < 2000; ++query) {
    Vec2 c = query % 2 ? points[random() % points.size()]
                       : Vec2{origin.x + coordinate(random), origin.y + coordinate(random)};
    double r = size(c) * (query % 5 == 0 ? 1e-7 : 0.5 + 2.0 * unit(random));
    BBox q;
    q.add({c.x - r, c.y - r});
    q.add({c.x + r, c.y + r});
    std::set<std::uint32_t> found_points, found_segments;
    index.for_points(q, [&](std::uint32_t id) { found_points.insert(id); });
    index.for_segments(q, [&](std::uint32_t id) { found_segments.insert(id); });
    // The joint descent finds the same segments, and every point the point query finds.
    std::set<std::uint32_t> joint_points, joint_segments;
    index.for_points_and_segments(
        q, [&](std::uint32_t id) { joint_points.insert(id); }, [&](std::uint32_t id) { joint_segments.insert(id); });
    EXPECT_EQ(joint_segments, found_segments) << "query " << query;
    EXPECT_TRUE(std::includes(joint_points.begin(), joint_points.end(), found_points.begin(), found_points.end()))
        << "query " << query;
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      if (!live[i]) {
        EXPECT_FALSE(found_points.count(i) || found_segments.count(i)) << "removed item " << i;
        continue;
      }
      if (q.contains(points[i])) {
        EXPECT_TRUE(found_points.count(i)) << "point " << i << ", query " << query;
      }
      BBox s;
      s.add(segments[i].first);
      s.add(segments[i].second);
      if (s.overlaps(q)) {
        EXPECT_TRUE(found_segments.count(i)) << "segment " << i << ", query " << query;
      }
    }
  }
}

TEST(EdgeOrder, TrianglesSortedAsByStdSort) {
  std::mt19937_64 random(11);
  for (std::uint32_t nodes : {1u, 3u, 50u, 2000u}) {
    std::uniform_int_distribution<std::uint32_t> node(0, nodes - 1);
    std::vector<std::array<std::uint32_t, 3>> triangles;
    for (int i = 0; i < 5000; ++i) triangles.push_back({node(random), node(random), node(random)});
    // A fan: node 0 starts a hundred more (the bucket sorted by std::sort), some repeated.
    for (std::uint32_t i = 0; i < 100; ++i) triangles.push_back({0, node(random), i % 7});
    std::vector<std::array<std::uint32_t, 3>> expected = triangles;
    std::sort(expected.begin(), expected.end());
    detail::sort_by_first_node(triangles, nodes);
    EXPECT_EQ(triangles, expected) << nodes << " nodes";
  }
  std::vector<std::array<std::uint32_t, 3>> none;
  detail::sort_by_first_node(none, 0);
  EXPECT_TRUE(none.empty());
}

TEST(BBox, AddGrowsTheBoxAndSkipsNaN) {
  BBox box;
  EXPECT_TRUE(box.empty());
  box.add({std::nan(""), 1.0});
  EXPECT_TRUE(box.empty());  // x is still unknown
  EXPECT_EQ(box.lo.y, 1.0);
  EXPECT_EQ(box.hi.y, 1.0);
  box.add({2.0, std::nan("")});
  box.add({-3.0, 5.0});
  EXPECT_FALSE(box.empty());
  EXPECT_EQ(box.lo.x, -3.0);
  EXPECT_EQ(box.hi.x, 2.0);
  EXPECT_EQ(box.lo.y, 1.0);
  EXPECT_EQ(box.hi.y, 5.0);
  box.add({0.5, 2.0});  // inside: nothing changes
  EXPECT_EQ(box.width(), 5.0);
  EXPECT_EQ(box.height(), 4.0);
}

TEST(QuadIndex, QueriesFindEverythingThatMeetsTheBox) { check_queries({0.0, 0.0}, 1.0, 1); }

TEST(QuadIndex, QueriesFindEverythingFarFromTheOrigin) {
  check_queries({1e6, -3e6}, 1.0, 2);
  check_queries({0.0, 0.0}, 1e-6, 3);
}

TEST(FrontState, RemovedSegmentIdsAreReusedExceptWithFifo) {
  for (Strategy strategy : {Strategy::heap, Strategy::random, Strategy::fifo}) {
    std::vector<Vec2> points;
    for (int i = 0; i < 64; ++i) points.push_back({std::cos(0.1 * i), std::sin(0.1 * i)});
    BBox box;
    for (Vec2 p : points) box.add(p);
    QuadIndex index(box, [](Vec2) { return 0.1; });
    FrontState front(points, index, strategy, 1);
    std::vector<std::uint32_t> ids;
    for (std::uint32_t round = 0; round < 50; ++round) {
      for (std::uint32_t i = 0; i + 1 < points.size(); ++i) ids.push_back(front.add(i, i + 1));
      for (std::uint32_t s : ids) {
        // Every segment starts without failed attempts, also one with a reused id.
        EXPECT_EQ(front.failed_attempt(s), 1) << "segment " << s << " round " << round;
        EXPECT_EQ(front.failed_attempt(s), 2);
      }
      for (std::uint32_t s : ids) front.remove(s);
      ids.clear();
      EXPECT_EQ(front.live_count(), 0u);
    }
    if (strategy == Strategy::fifo) {
      EXPECT_EQ(front.segment_capacity(), 50u * 63u);
    } else {
      EXPECT_EQ(front.segment_capacity(), 63u);
    }
    // A reused id carries its new segment.
    std::uint32_t s = front.add(5, 9);
    EXPECT_TRUE(front.alive(s));
    EXPECT_EQ(front.a(s), 5u);
    EXPECT_EQ(front.b(s), 9u);
    EXPECT_EQ(front.find(5, 9), s);
    EXPECT_EQ(front.find(4, 5), kNone);
  }
}

TEST(HalfEdgeMesh, DelaunayScanFlipsOnlyWhatFails) {
  // The quadrilateral (0,0) (1,0) (1,1) (0,1.2) split along the diagonal that is not Delaunay.
  std::vector<Vec2> points{{0, 0}, {1, 0}, {1, 1}, {0, 1.2}, {2, 0.5}};
  HalfEdgeMesh mesh(points, {{0, 1, 3}, {1, 2, 3}, {1, 4, 2}});
  bool was_delaunay = true;
  for (std::uint32_t e = 0; e < 9; ++e) was_delaunay = was_delaunay && mesh.locally_delaunay(e);
  ASSERT_FALSE(was_delaunay);
  EXPECT_EQ(mesh.make_delaunay(), 1u);
  EXPECT_EQ(mesh.make_delaunay(), 0u);
  for (std::uint32_t e = 0; e < 9; ++e) EXPECT_TRUE(mesh.locally_delaunay(e)) << "half-edge " << e;
  mesh.check();
}

// A jittered grid of n x n vertices split into triangles along alternating diagonals (many of
// them not Delaunay).
HalfEdgeMesh jittered_grid(std::uint32_t n, double jitter) {
  std::vector<Vec2> points;
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> shift(-jitter, jitter);
  for (std::uint32_t j = 0; j < n; ++j) {
    for (std::uint32_t i = 0; i < n; ++i) {
      bool edge = i == 0 || j == 0 || i + 1 == n || j + 1 == n;
      points.push_back({i + (edge ? 0.0 : shift(random)), j + (edge ? 0.0 : shift(random))});
    }
  }
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (std::uint32_t j = 0; j + 1 < n; ++j) {
    for (std::uint32_t i = 0; i + 1 < n; ++i) {
      std::uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      if ((i + j) % 2) {
        triangles.push_back({a, b, d});
        triangles.push_back({a, d, c});
      } else {
        triangles.push_back({a, b, c});
        triangles.push_back({b, d, c});
      }
    }
  }
  return HalfEdgeMesh(std::move(points), triangles);
}

// The edge tests run in chunks on threads; the flips, in edge order, do not depend on the count.
TEST(HalfEdgeMesh, DelaunayScanGivesTheSameMeshOnThreads) {
  HalfEdgeMesh reference = jittered_grid(200, 0.3);  // 237,606 half-edges: several chunks
  std::size_t flips = reference.make_delaunay(1);
  EXPECT_GT(flips, 1000u);
  for (std::uint32_t e = 0; e < 3 * reference.triangle_count(); ++e) ASSERT_TRUE(reference.locally_delaunay(e)) << e;
  for (int threads : {2, 3, 0}) {
    HalfEdgeMesh mesh = jittered_grid(200, 0.3);
    EXPECT_EQ(mesh.make_delaunay(threads), flips) << threads;
    EXPECT_EQ(mesh.triangles(), reference.triangles()) << threads;
  }
}

// The outgoing half-edges' targets of every vertex, in for_outgoing's order.
std::vector<std::vector<std::uint32_t>> stars(const HalfEdgeMesh& mesh) {
  std::vector<std::vector<std::uint32_t>> out(mesh.vertex_count());
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    mesh.for_outgoing(v, [&](std::uint32_t e) { out[v].push_back(mesh.target(e)); });
  }
  return out;
}

// make_delaunay reports the four corners of each flip; every vertex whose star walk changed is
// among them (the smoothing's rings rely on it: smooth.cpp, Rings). Also for the flips started
// from a few vertices only.
TEST(HalfEdgeMesh, FlipsReportTheVerticesWhoseStarsChanged) {
  for (bool around : {false, true}) {
    HalfEdgeMesh mesh = jittered_grid(60, 0.3);
    const std::vector<std::vector<std::uint32_t>> before = stars(mesh);
    std::vector<std::uint32_t> flipped;
    std::vector<std::uint32_t> some;
    for (std::uint32_t v = 0; v < mesh.vertex_count(); v += 97) some.push_back(v);
    const std::size_t flips = around ? mesh.make_delaunay_around(some, 1, &flipped) : mesh.make_delaunay(1, &flipped);
    EXPECT_GT(flips, around ? 10u : 500u);
    EXPECT_EQ(flipped.size(), 4 * flips);
    const std::vector<std::vector<std::uint32_t>> after = stars(mesh);
    std::vector<bool> reported(mesh.vertex_count(), false);
    for (std::uint32_t v : flipped) reported[v] = true;
    std::size_t changed = 0;
    for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
      if (before[v] == after[v]) continue;
      ++changed;
      EXPECT_TRUE(reported[v]) << "vertex " << v << " changed its star but was not reported";
    }
    EXPECT_GT(changed, 0u);
  }
}

// take() moves out the points, the triangles and their neighbours read off the twins: those of
// Mesh::compute_neighbours on the same triangles, after flips too; the mesh is left empty.
TEST(HalfEdgeMesh, TakeGivesTheTrianglesAndTheirNeighbours) {
  HalfEdgeMesh mesh = jittered_grid(40, 0.3);
  EXPECT_GT(mesh.make_delaunay(), 0u);
  const std::vector<Vec2> points = mesh.points();
  const std::vector<std::array<std::uint32_t, 3>> triangles = mesh.triangles();
  HalfEdgeMesh::Parts parts = mesh.take();
  EXPECT_EQ(parts.points, points);
  EXPECT_EQ(parts.triangles, triangles);
  Mesh reference;
  reference.triangles = triangles;
  reference.compute_neighbours();
  EXPECT_EQ(parts.neighbours, reference.neighbours);
  std::size_t open = 0;
  for (const auto& n : parts.neighbours) open += static_cast<std::size_t>(std::count(n.begin(), n.end(), kNone));
  EXPECT_EQ(open, 4u * 39u);  // the grid's boundary edges
  EXPECT_EQ(mesh.triangle_count(), 0u);
  EXPECT_EQ(mesh.vertex_count(), 0u);
}

// complete_neighbours pairs the edges left open and keeps the rest: after every pair across
// the grid's middle column is opened, it gives compute_neighbours' table again; on a table of
// kNone only it is compute_neighbours.
TEST(Mesh, CompleteNeighboursPairsTheOpenEdges) {
  Mesh mesh;
  mesh.triangles = jittered_grid(30, 0.3).triangles();
  mesh.compute_neighbours();
  const auto reference = mesh.neighbours;
  std::size_t opened = 0;
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::uint32_t& n : mesh.neighbours[t]) {
      if (n != kNone && (t / 2) % 29 < 15 && (n / 2) % 29 >= 15) {  // t left of the middle, n right
        for (std::uint32_t& back : mesh.neighbours[n]) {
          if (back == t) back = kNone;
        }
        n = kNone;
        ++opened;
      }
    }
  }
  EXPECT_GT(opened, 20u);
  mesh.complete_neighbours();
  EXPECT_EQ(mesh.neighbours, reference);
  mesh.neighbours.assign(mesh.triangles.size(), {kNone, kNone, kNone});
  mesh.complete_neighbours();
  EXPECT_EQ(mesh.neighbours, reference);
}

// Smoothing moves blocks of vertices that share no edge at once: the same mesh on any number of
// threads. 25,600 vertices make seven blocks.
TEST(Smooth, SameMeshWhateverTheThreadCount) {
  HalfEdgeMesh reference = jittered_grid(160, 0.35);
  SmoothOptions options;
  options.threads = 1;
  SmoothStats stats = smooth(reference, options);
  EXPECT_GT(stats.moves, 10000u);
  EXPECT_GT(stats.ascended, 1000u);
  reference.check();
  for (std::uint32_t e = 0; e < 3 * reference.triangle_count(); ++e) ASSERT_TRUE(reference.locally_delaunay(e)) << e;
  for (int threads : {2, 3, 0}) {
    HalfEdgeMesh mesh = jittered_grid(160, 0.35);
    options.threads = threads;
    SmoothStats s = smooth(mesh, options);
    EXPECT_EQ(s.moves, stats.moves) << threads;
    EXPECT_EQ(s.flips, stats.flips) << threads;
    EXPECT_EQ(mesh.points(), reference.points()) << threads;
    EXPECT_EQ(mesh.triangles(), reference.triangles()) << threads;
  }
}

// The stars read from the rings (the default) and walked on the half-edges give the same mesh, bit
// for bit, on a start that flips many edges (so many rings are dropped on the way), on one
// thread and on several.
TEST(Smooth, RingsGiveTheSameMeshAsWalkingTheStars) {
  for (int threads : {1, 2}) {
    SmoothOptions options;
    options.threads = threads;
    options.star_rings = false;
    HalfEdgeMesh walked = jittered_grid(160, 0.35);
    SmoothStats reference = smooth(walked, options);
    EXPECT_GT(reference.flips, 1000u);
    options.star_rings = true;
    HalfEdgeMesh ringed = jittered_grid(160, 0.35);
    SmoothStats stats = smooth(ringed, options);
    EXPECT_EQ(stats.moves, reference.moves);
    EXPECT_EQ(stats.ascended, reference.ascended);
    EXPECT_EQ(stats.flips, reference.flips);
    EXPECT_EQ(ringed.points(), walked.points()) << threads;
    EXPECT_EQ(ringed.triangles(), walked.triangles()) << threads;
  }
}

// A star of more triangles than the smoothing's capacity (64) gets no ring and is left where it
// is, by the rings as by the walks: a centre in 100 triangles, inside a ring of 100 interior
// vertices (small stars, with rings), inside a boundary ring. Without flips, which would take
// most of the centre's thin triangles away; with them, rings and walks give the same mesh.
TEST(Smooth, StarsBeyondTheCapacityStayPut) {
  auto wheel = [] {
    constexpr std::uint32_t n = 100;
    std::vector<Vec2> points{{0.0, 0.0}};
    for (std::uint32_t ring = 1; ring <= 2; ++ring) {
      for (std::uint32_t i = 0; i < n; ++i) {
        const double angle = 6.283185307179586 * (i + 0.3 * (ring == 1) * (i % 3)) / n;
        points.push_back({ring * std::cos(angle), ring * std::sin(angle)});
      }
    }
    auto inner = [&](std::uint32_t i) { return 1 + i % n; };
    auto outer = [&](std::uint32_t i) { return 1 + n + i % n; };
    std::vector<std::array<std::uint32_t, 3>> triangles;
    for (std::uint32_t i = 0; i < n; ++i) {
      triangles.push_back({0, inner(i), inner(i + 1)});
      triangles.push_back({inner(i), outer(i), outer(i + 1)});
      triangles.push_back({inner(i), outer(i + 1), inner(i + 1)});
    }
    return HalfEdgeMesh(std::move(points), std::move(triangles));
  };
  for (bool rings : {true, false}) {
    HalfEdgeMesh mesh = wheel();
    const std::vector<Vec2> before = mesh.points();
    SmoothOptions options;
    options.star_rings = rings;
    options.delaunay_flips = false;
    SmoothStats stats = smooth(mesh, options);
    mesh.check();
    EXPECT_EQ(mesh.point(0), before[0]) << rings;  // the centre, in 100 triangles
    EXPECT_GT(stats.moves, 0u) << rings;           // the inner ring moved
    for (std::uint32_t v = 101; v < 201; ++v) EXPECT_EQ(mesh.point(v), before[v]);  // boundary
  }
  HalfEdgeMesh ringed = wheel(), walked = wheel();
  SmoothOptions options;
  EXPECT_GT(smooth(ringed, options).flips, 50u);
  options.star_rings = false;
  smooth(walked, options);
  EXPECT_EQ(ringed.points(), walked.points());
  EXPECT_EQ(ringed.triangles(), walked.triangles());
}

// for_chunks runs every chunk once and rethrows the error of the lowest chunk that failed.
TEST(Parallel, EveryChunkOnceAndTheLowestErrorRethrown) {
  for (std::size_t workers : {1u, 2u, 5u}) {
    std::vector<int> runs(100, 0);
    detail::for_chunks(runs.size(), workers, [&](std::size_t c, std::size_t worker) {
      EXPECT_LT(worker, workers);
      ++runs[c];
    });
    EXPECT_EQ(runs, std::vector<int>(100, 1)) << workers;
    try {
      detail::for_chunks(100, workers, [&](std::size_t c, std::size_t) {
        if (c == 37 || c == 80) throw std::runtime_error(std::to_string(c));
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "37") << workers;
    }
  }
}

}  // namespace
}  // namespace frontmesh
