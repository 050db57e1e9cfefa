// Gradation control: the corrected size against the exact cone envelope of a ball, the bound
// |h(a) - h(b)| <= G |a - b| on random pairs, h <= rho everywhere, h == rho where rho already
// satisfies the bound, and the options' limits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "frontmesh/fields.h"

namespace frontmesh {
namespace {

BBox unit_box() {
  BBox b;
  b.add({0, 0});
  b.add({1, 1});
  return b;
}

TEST(Gradation, BallGivesTheConeEnvelope) {
  BallOptions ball;
  ball.v_in = 0.01;
  ball.v_out = 0.2;
  ball.radius = 0.1;
  ball.centre = {0.5, 0.5};
  auto rho = make_ball_field(ball, "ball");
  for (double g : {0.1, 0.3, 1.0}) {
    GradationStats stats;
    auto h = graded_field(*rho, unit_box(), g, {}, &stats);
    EXPECT_GT(stats.corrected, 0u);
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double worst = 0.0;
    for (int k = 0; k < 20000; ++k) {
      Vec2 p{u(random), u(random)};
      double exact = std::min(0.2, 0.01 + g * std::max(0.0, distance(p, ball.centre) - 0.1));
      double value = h->value(p);
      // Never below the exact envelope (the cones come from samples inside the ball) ...
      ASSERT_GE(value, exact - 1e-15) << p.x << ", " << p.y;
      worst = std::max(worst, value - exact);
    }
    // ... and above it by at most G times the distance from the ball's edge to the nearest
    // samples inside it (leaves of about violation_fraction * 0.01 there).
    EXPECT_LE(worst, g * 0.125 * 0.01 * 2.0) << g;
  }
}

// A size with jumps (the paper's f5 shape) and a steep smooth one.
double jumps(Vec2 p) {
  double r = std::hypot(p.x - 0.3, p.y - 0.4);
  if (p.x < 0.5) return p.y < 0.6 ? 0.2 * r + 0.02 : 0.2 * r + 0.05;
  return p.y < 0.6 ? 0.1 : 0.2;
}
double steep(Vec2 p) { return 0.01 + 2.0 * std::hypot(p.x - 0.25, p.y - 0.25); }

TEST(Gradation, BoundHoldsOnRandomPairsAndNeverExceedsTheInput) {
  for (auto [name, function] : {std::pair<const char*, double (*)(Vec2)>{"jumps", jumps}, {"steep", steep}}) {
    auto rho = make_function_field(function, name);
    for (double g : {0.1, 0.2, 0.5}) {
      auto h = graded_field(*rho, unit_box(), g);
      std::mt19937_64 random(5);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      double excess = 0.0;  // beyond G |a - b|, relative to G times the smaller size
      for (int k = 0; k < 20000; ++k) {
        Vec2 a{u(random), u(random)};
        // Pairs at all distances, from very close to across the box.
        double scale = std::pow(10.0, -3.0 * u(random));
        Vec2 b{std::clamp(a.x + scale * (u(random) - 0.5), 0.0, 1.0),
               std::clamp(a.y + scale * (u(random) - 0.5), 0.0, 1.0)};
        double ha = h->value(a), hb = h->value(b);
        ASSERT_LE(ha, function(a)) << name;
        excess = std::max(excess, (std::fabs(ha - hb) - g * distance(a, b)) / (g * std::min(ha, hb)));
      }
      // The bound holds up to what rho does inside one leaf: a jump between two samples stays a
      // jump of at most G times the leaf's diagonal, the leaf being violation_fraction (1/8) of
      // the size there: sqrt(2) / 8 = 0.18 of G h.
      EXPECT_LE(excess, 0.18) << name << " G = " << g;
      std::printf("gradation bound, %s, G = %.1f: largest excess %.4f G h\n", name, g, excess);
    }
  }
}

TEST(Gradation, UnchangedWhereTheInputAlreadySatisfiesTheBound) {
  // |grad rho| <= hypot(0.1, 0.15) < 0.2.
  auto gentle = make_function_field([](Vec2 p) { return 0.05 + 0.1 * p.x + 0.05 * std::sin(3 * p.y); }, "gentle");
  GradationStats stats;
  auto h = graded_field(*gentle, unit_box(), 0.2, {}, &stats);
  EXPECT_EQ(stats.corrected, 0u);
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> u(-0.2, 1.2);  // outside the box too
  for (int k = 0; k < 5000; ++k) {
    Vec2 p{u(random), u(random)};
    ASSERT_EQ(h->value(p), gentle->value(p));
  }
  // A local violation changes the size only within its cone's reach: a ball of 0.01 in 0.1
  // reaches (0.1 - 0.01) / 0.3 = 0.3 beyond its radius.
  BallOptions ball;
  ball.v_in = 0.01;
  ball.v_out = 0.1;
  ball.radius = 0.05;
  ball.centre = {0.2, 0.2};
  auto rho = make_ball_field(ball, "ball");
  auto graded = graded_field(*rho, unit_box(), 0.3);
  for (int k = 0; k < 5000; ++k) {
    Vec2 p{u(random), u(random)};
    if (distance(p, ball.centre) > 0.05 + 0.3 + 0.01) {
      ASSERT_EQ(graded->value(p), 0.1);
    }
  }
}

TEST(Gradation, UndefinedInputAndBudget) {
  // No size where rho is NaN: it stays NaN there and sets nothing around.
  auto half = make_function_field([](Vec2 p) { return p.x < 0.5 ? 0.05 + 0.5 * p.y : NAN; }, "half");
  auto h = graded_field(*half, unit_box(), 0.2);
  EXPECT_TRUE(std::isnan(h->value({0.7, 0.5})));
  EXPECT_NEAR(h->value({0.3, 0.0}), 0.05, 1e-15);
  // The cone from the best sample, (0.3, 0) on the box's edge (within 1e-4: sources are chosen
  // among the neighbours' sources, not searched for).
  EXPECT_NEAR(h->value({0.3, 0.8}), 0.05 + 0.2 * 0.8, 1e-4 * 0.21);
  // A budget too small for the requested leaves: refinement stops early, the result still
  // never exceeds the input.
  GradationOptions small;
  small.max_nodes = 200;
  GradationStats stats;
  auto rho = make_function_field(steep, "steep");
  auto coarse = graded_field(*rho, unit_box(), 0.2, small, &stats);
  EXPECT_TRUE(stats.budget_reached);
  EXPECT_LE(stats.nodes, 200u);
  for (double x : {0.1, 0.25, 0.6, 0.9}) EXPECT_LE(coarse->value({x, x}), steep({x, x}));
}

TEST(Gradation, Errors) {
  auto rho = make_function_field([](Vec2) { return 0.1; }, "c");
  EXPECT_THROW(graded_field(*rho, unit_box(), 0.0), InvalidSizeField);
  EXPECT_THROW(graded_field(*rho, unit_box(), -1.0), InvalidSizeField);
  EXPECT_THROW(graded_field(*rho, unit_box(), NAN), InvalidSizeField);
  EXPECT_THROW(graded_field(*rho, BBox{}, 0.2), InvalidSizeField);
  GradationOptions bad;
  bad.max_depth = 40;
  EXPECT_THROW(graded_field(*rho, unit_box(), 0.2, bad), InvalidSizeField);
  // The result describes where it comes from and owns a copy of the input.
  auto h = graded_field(*rho, unit_box(), 0.25);
  rho.reset();
  EXPECT_EQ(h->describe(), "c graded to |grad| <= 0.25");
  EXPECT_EQ(h->clone()->value({0.5, 0.5}), 0.1);
}

}  // namespace
}  // namespace frontmesh
