// Segment predicates (closed intersection, proper crossing) on their special cases, cross-checked
// on random near-degenerate segments against a GMP evaluation; and the per-thread stage counters.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "frontmesh/predicates.h"
#include "oracle.h"

namespace frontmesh {
namespace {

using testing::uniform_int;
using testing::uniform_point;

TEST(Segments, ProperCrossing) {
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_TRUE(segments_cross_properly({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_TRUE(segments_cross_properly({2, 0}, {0, 2}, {0, 0}, {2, 2}));
}

TEST(Segments, Disjoint) {
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));  // parallel
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 1}, {3, 0}, {2, 1}));  // lines cross outside
  EXPECT_FALSE(segments_cross_properly({0, 0}, {1, 1}, {3, 0}, {2, 1}));
  // Boxes apart by one ulp, and boxes that touch at a corner while the segments do not: both are
  // apart (the first is decided by the boxes alone, the second by the orientations).
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 1}, {std::nextafter(1.0, 2.0), 1}, {2, 3}));
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 1}, {1, 0}, {2, -1}));
  EXPECT_TRUE(segments_intersect({0, 0}, {1, 1}, {1, 1}, {2, 0}));  // the boxes' corner is on both
}

TEST(Segments, TouchingAtEndPoints) {
  EXPECT_TRUE(segments_intersect({0, 0}, {1, 0}, {1, 0}, {2, 3}));
  EXPECT_FALSE(segments_cross_properly({0, 0}, {1, 0}, {1, 0}, {2, 3}));
  EXPECT_TRUE(segments_intersect({0, 0}, {1, 1}, {1, 1}, {2, 2}));  // collinear, sharing one end
  EXPECT_FALSE(segments_cross_properly({0, 0}, {1, 1}, {1, 1}, {2, 2}));
}

TEST(Segments, TJunction) {
  // r lies inside pq; rs leaves it sideways.
  EXPECT_TRUE(segments_intersect({0, 0}, {4, 0}, {2, 0}, {2, 5}));
  EXPECT_FALSE(segments_cross_properly({0, 0}, {4, 0}, {2, 0}, {2, 5}));
  EXPECT_TRUE(segments_intersect({2, 0}, {2, 5}, {0, 0}, {4, 0}));
  EXPECT_FALSE(segments_cross_properly({2, 0}, {2, 5}, {0, 0}, {4, 0}));
  // A T that just misses: the stem stops one ulp short of the bar.
  EXPECT_FALSE(segments_intersect({0, 0}, {4, 0}, {2, std::nextafter(0.0, 1.0)}, {2, 5}));
}

TEST(Segments, CollinearOverlapping) {
  EXPECT_TRUE(segments_intersect({0, 0}, {3, 3}, {1, 1}, {5, 5}));
  EXPECT_TRUE(segments_intersect({0, 0}, {3, 3}, {5, 5}, {1, 1}));   // reversed
  EXPECT_TRUE(segments_intersect({0, 0}, {4, 0}, {1, 0}, {2, 0}));   // containment
  EXPECT_TRUE(segments_intersect({0, 0}, {0, 4}, {0, 3}, {0, -1}));  // vertical
  EXPECT_FALSE(segments_cross_properly({0, 0}, {3, 3}, {1, 1}, {5, 5}));
  EXPECT_TRUE(segments_intersect({0.1, 0.1}, {0.3, 0.3}, {0.3, 0.3}, {0.7, 0.7}));
}

TEST(Segments, CollinearDisjoint) {
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 1}, {2, 2}, {3, 3}));
  EXPECT_FALSE(segments_intersect({0, 0}, {0, 1}, {0, 2}, {0, 3}));
  EXPECT_FALSE(segments_intersect({3, 3}, {2, 2}, {1, 1}, {0, 0}));
}

TEST(Segments, DegenerateSegments) {
  EXPECT_TRUE(segments_intersect({1, 1}, {1, 1}, {0, 0}, {2, 2}));   // a point on a segment
  EXPECT_FALSE(segments_intersect({1, 1}, {1, 1}, {0, 0}, {2, 0}));  // a point off it
  EXPECT_FALSE(segments_intersect({3, 3}, {3, 3}, {0, 0}, {2, 2}));  // on the line, beyond the end
  EXPECT_TRUE(segments_intersect({1, 1}, {1, 1}, {1, 1}, {1, 1}));
  EXPECT_FALSE(segments_intersect({1, 1}, {1, 1}, {1, 2}, {1, 2}));
  EXPECT_FALSE(segments_cross_properly({1, 1}, {1, 1}, {0, 0}, {2, 2}));
}

// Exact reference: parametrize both segments and solve with rationals.
bool exact_segments_intersect(Vec2 p, Vec2 q, Vec2 r, Vec2 s) {
  const auto o = [](Vec2 a, Vec2 b, Vec2 c) {
    return static_cast<int>(testing::exact_orientation(a, b, c));
  };
  const int d1 = o(p, q, r);
  const int d2 = o(p, q, s);
  const int d3 = o(r, s, p);
  const int d4 = o(r, s, q);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  const auto within = [](Vec2 a, Vec2 b, Vec2 c) {  // c on the line ab: inside the box of ab?
    return std::fmin(a.x, b.x) <= c.x && c.x <= std::fmax(a.x, b.x) && std::fmin(a.y, b.y) <= c.y &&
           c.y <= std::fmax(a.y, b.y);
  };
  return (d1 == 0 && within(p, q, r)) || (d2 == 0 && within(p, q, s)) ||
         (d3 == 0 && within(r, s, p)) || (d4 == 0 && within(r, s, q));
}

TEST(Segments, AgreeWithExactReferenceOnNearDegenerateInput) {
  std::mt19937_64 rng(5);
  int intersecting = 0;
  for (int i = 0; i < 20000; ++i) {
    // End points on a coarse grid, some moved by an ulp: touching, overlapping and near misses.
    const auto grid = [&] {
      // (1..5) * 0.1, not 0: an ulp step from zero would leave the predicates' documented range.
      Vec2 v(uniform_int(rng, 1, 5) * 0.1, uniform_int(rng, 1, 5) * 0.1);
      if (uniform_int(rng, 0, 3) == 0)
        v = testing::step_ulps(v, uniform_int(rng, -1, 1), uniform_int(rng, -1, 1));
      return v;
    };
    const Vec2 p = grid();
    const Vec2 q = grid();
    const Vec2 r = grid();
    const Vec2 s = grid();
    const bool expected = exact_segments_intersect(p, q, r, s);
    intersecting += expected ? 1 : 0;
    ASSERT_EQ(segments_intersect(p, q, r, s), expected)
        << p.x << "," << p.y << " " << q.x << "," << q.y << " " << r.x << "," << r.y << " " << s.x
        << "," << s.y;
    const auto o = [](Vec2 a, Vec2 b, Vec2 c) {
      return static_cast<int>(testing::exact_orientation(a, b, c));
    };
    const bool proper = o(p, q, r) * o(p, q, s) < 0 && o(r, s, p) * o(r, s, q) < 0;
    ASSERT_EQ(segments_cross_properly(p, q, r, s), proper);
  }
  EXPECT_GT(intersecting, 1000);
  EXPECT_LT(intersecting, 19000);
}

TEST(Counters, OffByDefaultAndCountsStagesWhenOn) {
  reset_predicate_counters();
  orient2d({0, 0}, {1, 0}, {0, 1});
  EXPECT_EQ(predicate_counters().orient_fast, 0u) << "counting must be off by default";

  enable_predicate_counters(true);
  reset_predicate_counters();
  orient2d({0, 0}, {1, 0}, {0, 1});  // clear-cut: the filter decides
  orient2d({0, 0}, {1, 1}, {2, 2});  // collinear: needs the exact stages
  incircle({0, 0}, {1, 0}, {0, 1}, {0.2, 0.2});
  incircle({0, 0}, {1, 0}, {0, 1}, {1, 1});  // cocircular
  incircle({0, 0}, {1, 0}, {0, 1}, {1, 1});
  const PredicateCounters counts = predicate_counters();
  EXPECT_EQ(counts.orient_fast, 1u);
  EXPECT_EQ(counts.orient_exact, 1u);
  EXPECT_EQ(counts.incircle_fast, 1u);
  EXPECT_EQ(counts.incircle_exact, 2u);

  reset_predicate_counters();
  EXPECT_EQ(predicate_counters().orient_exact, 0u);
  enable_predicate_counters(false);
  orient2d({0, 0}, {1, 1}, {2, 2});
  EXPECT_EQ(predicate_counters().orient_exact, 0u) << "disabled counters must not move";
}

TEST(Counters, ArePerThread) {
  enable_predicate_counters(true);
  reset_predicate_counters();
  PredicateCounters other{};
  std::thread worker([&] {
    // Counting is off on a new thread even though this thread counts.
    orient2d({0, 0}, {1, 0}, {0, 1});
    const PredicateCounters before = predicate_counters();
    enable_predicate_counters(true);
    for (int i = 0; i < 10; ++i) orient2d({0, 0}, {1, 1}, {2, 2});
    other = predicate_counters();
    other.orient_fast += before.orient_fast;  // must stay 0
  });
  worker.join();
  orient2d({0, 0}, {1, 0}, {0, 1});
  EXPECT_EQ(other.orient_exact, 10u);
  EXPECT_EQ(other.orient_fast, 0u);
  EXPECT_EQ(predicate_counters().orient_fast, 1u);
  EXPECT_EQ(predicate_counters().orient_exact, 0u);
  enable_predicate_counters(false);
}

}  // namespace
}  // namespace frontmesh
