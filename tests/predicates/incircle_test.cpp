// incircle against exact rational evaluation (GMP): random, nearly cocircular (rounded circle
// points, regular polygons, ulp perturbations), exactly cocircular (rectangles, lattice points on
// circles, integer grids), extreme magnitudes, large offsets, and 256x256 ulp grids around a point
// of the circle in the manner of Kettner et al.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "frontmesh/predicates.h"
#include "oracle.h"
#include "predicates/batch.h"

namespace frontmesh {
namespace {

using testing::SignCheck;
using testing::StageCounts;
using testing::step_ulps;
using testing::uniform;
using testing::uniform_int;
using testing::uniform_point;

Vec2 on_circle(Vec2 center, double radius, double angle) {
  return {center.x + radius * std::cos(angle), center.y + radius * std::sin(angle)};
}

// Three points of a circle in counter-clockwise order and a fourth near it, moved by a few ulps.
struct Quadruple {
  Vec2 a, b, c, d;
};

Quadruple near_circle(std::mt19937_64& rng, Vec2 center, double radius, int max_steps) {
  std::array<double, 3> angles{uniform(rng, 0, 2 * std::numbers::pi),
                               uniform(rng, 0, 2 * std::numbers::pi),
                               uniform(rng, 0, 2 * std::numbers::pi)};
  std::sort(angles.begin(), angles.end());
  const Vec2 d = on_circle(center, radius, uniform(rng, 0, 2 * std::numbers::pi));
  return {on_circle(center, radius, angles[0]), on_circle(center, radius, angles[1]),
          on_circle(center, radius, angles[2]),
          step_ulps(d, uniform_int(rng, -max_steps, max_steps),
                    uniform_int(rng, -max_steps, max_steps))};
}

TEST(InCircle, SimpleCases) {
  const Vec2 a{0, 0};
  const Vec2 b{1, 0};
  const Vec2 c{0, 1};
  EXPECT_GT(incircle(a, b, c, {0.25, 0.25}), 0.0);
  EXPECT_LT(incircle(a, b, c, {2, 2}), 0.0);
  EXPECT_EQ(incircle(a, b, c, {1, 1}), 0.0);        // the square's fourth corner
  EXPECT_LT(incircle(a, c, b, {0.25, 0.25}), 0.0);  // clockwise: sign reversed
  EXPECT_EQ(incircle(a, a, c, {0.3, 0.7}), 0.0);    // repeated point: degenerate circle
  EXPECT_EQ(in_circle(a, b, c, {0.25, 0.25}), Sign::positive);
  EXPECT_EQ(in_circle(a, b, c, {-1, -1}), Sign::negative);
  EXPECT_EQ(in_circle(a, b, c, {0, 1}), Sign::zero);
}

TEST(InCircle, UniformRandom) {
  std::mt19937_64 rng(101);
  SignCheck check("uniform");
  for (int i = 0; i < 80000; ++i) {
    check.incircle(uniform_point(rng, -1, 1), uniform_point(rng, -1, 1), uniform_point(rng, -1, 1),
                   uniform_point(rng, -1, 1));
  }
  EXPECT_EQ(check.disagreements(), 0) << check.report();
}

TEST(InCircle, NearlyCocircular) {
  std::mt19937_64 rng(103);
  SignCheck check("nearly cocircular");
  const StageCounts stages;
  for (int i = 0; i < 250000; ++i) {
    const double scale = std::ldexp(1.0, uniform_int(rng, -10, 10));
    const Vec2 center = uniform_point(rng, -scale, scale);
    const double radius = uniform(rng, 0.01, 1) * scale;
    const Quadruple q = near_circle(rng, center, radius, i % 2 == 0 ? 0 : 3);
    check.incircle_some_orders(q.a, q.b, q.c, q.d);
  }
  EXPECT_EQ(check.disagreements(), 0) << check.report();
  EXPECT_GT(stages.now().incircle_exact, check.cases())
      << "the family should mostly need the adaptive stages";
}

TEST(InCircle, RegularPolygons) {
  std::mt19937_64 rng(107);
  SignCheck check("regular polygons");
  for (int i = 0; i < 40000; ++i) {
    const int n = uniform_int(rng, 4, 64);
    const Vec2 center = uniform_point(rng, -10, 10);
    const double radius = uniform(rng, 0.1, 10);
    const double rotation = i % 4 == 0 ? 0.0 : uniform(rng, 0, 1);
    std::array<int, 4> k{};
    for (int& v : k) v = uniform_int(rng, 0, n - 1);
    const auto vertex = [&](int j) {
      return on_circle(center, radius, rotation + 2 * std::numbers::pi * j / n);
    };
    check.incircle(vertex(k[0]), vertex(k[1]), vertex(k[2]), vertex(k[3]));
  }
  EXPECT_EQ(check.disagreements(), 0) << check.report();
}

// The corners of any axis-aligned rectangle of doubles are exactly cocircular.
TEST(InCircle, RectangleCornersAreCocircular) {
  std::mt19937_64 rng(109);
  SignCheck check("rectangles");
  for (int i = 0; i < 30000; ++i) {
    // Sides of unrelated magnitudes half of the time, so the differences to d round.
    const double scale = std::ldexp(1.0, uniform_int(rng, -60, 60));
    const double other = i % 2 == 0 ? scale : std::ldexp(1.0, uniform_int(rng, -60, 60));
    const double x0 = uniform(rng, -scale, scale);
    const double x1 = uniform(rng, -other, other);
    const double y0 = uniform(rng, -other, other);
    const double y1 = uniform(rng, -scale, scale);
    check.incircle_some_orders({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1});
  }
  EXPECT_EQ(check.disagreements(), 0) << check.report();
  EXPECT_EQ(check.exact_zeros(), check.cases());
}

// Lattice points of x^2 + y^2 = 1105^2 (1105 = 5 * 13 * 17 has many), shifted by integers and
// scaled by powers of two: exactly cocircular; some of them moved by one ulp.
TEST(InCircle, LatticePointsOnCircle) {
  constexpr int kRadius = 1105;
  std::vector<Vec2> lattice;
  for (int x = -kRadius; x <= kRadius; ++x) {
    const int y =
        static_cast<int>(std::lround(std::sqrt(static_cast<double>(kRadius * kRadius - x * x))));
    if (x * x + y * y != kRadius * kRadius) continue;
    lattice.emplace_back(x, y);
    if (y != 0) lattice.emplace_back(x, -y);
  }
  ASSERT_GT(lattice.size(), 40u);
  std::mt19937_64 rng(113);
  SignCheck check("lattice circle");
  const auto pick = [&] {
    return lattice[uniform_int(rng, 0, static_cast<int>(lattice.size()) - 1)];
  };
  int expected_zeros = 0;
  for (int i = 0; i < 30000; ++i) {
    const Vec2 shift(uniform_int(rng, -1000000, 1000000), uniform_int(rng, -1000000, 1000000));
    const double scale = std::ldexp(1.0, uniform_int(rng, -100, 100));
    Vec2 d = (pick() + shift) * scale;
    if (i % 3 == 0) {
      d = step_ulps(d, uniform_int(rng, -1, 1), uniform_int(rng, -1, 1));
    } else {
      ++expected_zeros;
    }
    check.incircle((pick() + shift) * scale, (pick() + shift) * scale, (pick() + shift) * scale, d);
  }
  EXPECT_EQ(check.disagreements(), 0) << check.report();
  EXPECT_GE(check.exact_zeros(), expected_zeros);
}

// Four points of a small integer grid: cocircular quadruples (squares, isosceles trapezoids,
// repeated points, collinear triples) are frequent.
TEST(InCircle, IntegerGrid) {
  std::mt19937_64 rng(127);
  SignCheck check("integer grid");
  const auto grid_point = [&] { return Vec2(uniform_int(rng, 0, 5), uniform_int(rng, 0, 5)); };
  for (int i = 0; i < 50000; ++i) {
    const double scale = std::ldexp(1.0, uniform_int(rng, -30, 30));
    check.incircle(grid_point() * scale, grid_point() * scale, grid_point() * scale,
                   grid_point() * scale);
  }
  EXPECT_EQ(check.disagreements(), 0) << check.report();
  EXPECT_GT(check.exact_zeros(), 2000);
}

// Nearly cocircular points inside [s, 2s]^2 (away from zero, inside the documented range).
TEST(InCircle, HugeAndTinyMagnitudes) {
  std::mt19937_64 rng(131);
  SignCheck check("huge and tiny");
  for (const double s : {1e60, 1e75, 1e-60, 1e-64}) {
    for (int i = 0; i < 20000; ++i) {
      const Vec2 center(1.5 * s, 1.5 * s);
      const Quadruple q = near_circle(rng, center, uniform(rng, 0.1, 0.45) * s, 2);
      check.incircle(q.a, q.b, q.c, q.d);
    }
  }
  EXPECT_EQ(check.disagreements(), 0) << check.report();
}

// Small circles far from the origin (exact differences, coarse coordinates), and circles whose
// points spread across the offset (rounded differences).
TEST(InCircle, LargeOffsets) {
  std::mt19937_64 rng(137);
  SignCheck local("large offsets, small circles");
  SignCheck spanning("large offsets, large circles");
  const StageCounts stages;
  for (const double offset : {1e6, 1e15, -1e15}) {
    for (int i = 0; i < 15000; ++i) {
      const Vec2 center = Vec2(offset, -0.5 * offset) + uniform_point(rng, -1, 1);
      const Quadruple q = near_circle(rng, center, uniform(rng, 0.5, 4), 2);
      local.incircle(q.a, q.b, q.c, q.d);
    }
    const PredicateCounters before = stages.now();
    for (int i = 0; i < 15000; ++i) {
      const Vec2 center = Vec2(offset, -0.5 * offset) + uniform_point(rng, -1, 1);
      const Quadruple q = near_circle(rng, center, uniform(rng, 0.2, 0.9) * std::abs(offset), 2);
      spanning.incircle(q.a, q.b, q.c, q.d);
    }
    EXPECT_GT(stages.now().incircle_exact - before.incircle_exact, 1500u) << "offset " << offset;
  }
  EXPECT_EQ(local.disagreements(), 0) << local.report();
  EXPECT_EQ(spanning.disagreements(), 0) << spanning.report();
}

// d moved over a 256x256 grid of neighbouring doubles around a rounded point of the circle
// through a, b, c.
TEST(InCircle, UlpGridsAroundCircle) {
  struct Configuration {
    Vec2 a, b, c, d;
  };
  const Vec2 far(1e6, -3e6);
  const std::array<Configuration, 3> configurations{{
      {{1, 0}, {0, 1}, {-1, 0}, {0.6, -0.8}},
      {on_circle({12, 12}, 7, 0.3), on_circle({12, 12}, 7, 2.0), on_circle({12, 12}, 7, 4.1),
       on_circle({12, 12}, 7, 5.5)},
      {on_circle(far, 0.5, 1.0), on_circle(far, 0.5, 2.5), on_circle(far, 0.5, 4.0),
       on_circle(far, 0.5, 5.0)},
  }};
  const StageCounts stages;
  SignCheck check("ulp grids");
  for (const Configuration& config : configurations) {
    std::vector<double> xs(256);
    std::vector<double> ys(256);
    xs[0] = step_ulps(config.d.x, -128);
    ys[0] = step_ulps(config.d.y, -128);
    for (int i = 1; i < 256; ++i) {
      xs[i] = step_ulps(xs[i - 1], 1);
      ys[i] = step_ulps(ys[i - 1], 1);
    }
    for (const double x : xs) {
      for (const double y : ys) check.incircle(config.a, config.b, config.c, {x, y});
    }
  }
  EXPECT_EQ(check.disagreements(), 0) << check.report();
  EXPECT_EQ(check.cases(), 3 * 256 * 256);
  EXPECT_GT(stages.now().incircle_exact, 3u * 256 * 256 / 10)
      << "a band around the circle needs the adaptive stages";
}

// The ends of the documented range, 2^-216 <= |x| <= 2^253 (zero coordinates allowed): a circle
// and its neighbouring doubles scaled by powers of two, on a 64x64 ulp grid.
TEST(InCircle, RangeLimits) {
  SignCheck check("range limits");
  const StageCounts stages;
  for (const int exponent : {252, -215}) {
    const double s = std::ldexp(1.0, exponent);
    const Vec2 a = Vec2(1, 0) * s;
    const Vec2 b = Vec2(0, 1) * s;
    const Vec2 c = Vec2(-1, 0) * s;
    const Vec2 d = Vec2(0.6, -0.8) * s;
    for (int i = 0; i < 64; ++i) {
      for (int j = 0; j < 64; ++j) check.incircle(a, b, c, step_ulps(d, i - 32, j - 32));
    }
    const Vec2 e =
        Vec2(0.8, 0.6) * s;  // on the circle through a, b, c; moving a nearly keeps it so
    for (int i = 0; i < 64; ++i) {
      for (int j = 0; j < 64; ++j) check.incircle(step_ulps(e, i - 32, j - 32), b, c, d);
    }
  }
  EXPECT_EQ(check.disagreements(), 0) << check.report();
  EXPECT_GT(stages.now().incircle_exact, 1000u);
}

}  // namespace
}  // namespace frontmesh

namespace frontmesh {
namespace {

// detail::incircle_signs gives incircle()'s sign on every test, in blocks or not: a mix of random
// quadruples, near-cocircular ones (ulp perturbations, which reach the exact stages) and exactly
// cocircular grid squares, in runs longer than a block and in odd lengths.
TEST(InCircleBatch, TheSignsOfIncircle) {
  std::mt19937_64 rng(2026);
  std::vector<Quadruple> tests;
  for (int i = 0; i < 700; ++i) {
    switch (i % 3) {
      case 0:
        tests.push_back({uniform_point(rng, -1, 1), uniform_point(rng, -1, 1), uniform_point(rng, -1, 1),
                         uniform_point(rng, -1, 1)});
        break;
      case 1: tests.push_back(near_circle(rng, uniform_point(rng, -10, 10), uniform(rng, 0.1, 3), 4)); break;
      default: {
        const double x = uniform_int(rng, -50, 50), y = uniform_int(rng, -50, 50);
        tests.push_back({{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}});
      }
    }
  }
  testing::StageCounts stages;
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{255}, std::size_t{256}, tests.size()}) {
    std::vector<double> columns[8];
    for (std::size_t i = 0; i < n; ++i) {
      const Quadruple& q = tests[i];
      const double values[8] = {q.a.x, q.a.y, q.b.x, q.b.y, q.c.x, q.c.y, q.d.x, q.d.y};
      for (int k = 0; k < 8; ++k) columns[k].push_back(values[k]);
    }
    std::vector<Sign> signs(n, Sign::zero);
    const std::uint64_t exact_before = stages.now().incircle_exact;
    detail::incircle_signs({columns[0].data(), columns[1].data(), columns[2].data(), columns[3].data(),
                            columns[4].data(), columns[5].data(), columns[6].data(), columns[7].data()},
                           n, signs.data());
    if (n == tests.size()) {
      EXPECT_GT(stages.now().incircle_exact - exact_before, 100u);  // the exact stages were reached
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Quadruple& q = tests[i];
      ASSERT_EQ(signs[i], in_circle(q.a, q.b, q.c, q.d)) << "test " << i << " of " << n;
      ASSERT_EQ(signs[i], testing::exact_in_circle(q.a, q.b, q.c, q.d)) << "test " << i << " of " << n;
    }
  }
}

}  // namespace
}  // namespace frontmesh
