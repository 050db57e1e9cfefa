// Curvature sizes: 2 pi R / N on circles (R known), on a quadratic Bezier (curvature in closed
// form) and on cubic B-splines and Catmull-Rom splines (curvature from finite differences of
// Curve::eval, independent of Curve::derivative and second_derivative).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "frontmesh/fields.h"
#include "frontmesh/geo.h"

namespace frontmesh {
namespace {

constexpr double kPi = std::numbers::pi;

const Curve& curve_of(const Model& m, int id) { return m.curve(id); }

TEST(CurvatureSize, CircleAndLine) {
  for (double radius : {0.01, 1.0, 250.0}) {
    Model m = read_geo_string("r = " + std::to_string(radius) + R"(;
Point(1) = {0, 0, 0}; Point(2) = {r, 0, 0}; Point(3) = {r * Cos(2), r * Sin(2), 0};
Point(4) = {5, 5, 0};
Circle(1) = {2, 1, 3}; Line(2) = {3, 4};
)").model;
    for (int n : {1, 8, 40}) {
      for (double u : {0.0, 0.37, 1.0}) {
        EXPECT_NEAR(curvature_size(curve_of(m, 1), u, n), 2 * kPi * radius / n, 1e-12 * radius) << radius;
      }
    }
    EXPECT_EQ(curvature_size(curve_of(m, 2), 0.5, 20), INFINITY);
    EXPECT_EQ(curvature_size(curve_of(m, 1), 0.5, 0), INFINITY);
    EXPECT_EQ(curvature_size(curve_of(m, 1), 0.5, -3), INFINITY);
  }
}

TEST(CurvatureSize, QuadraticBezier) {
  Model m = read_geo_string(R"(
Point(1) = {0, 0, 0}; Point(2) = {1, 2, 0}; Point(3) = {3, 0.5, 0};
BSpline(1) = {1, 2, 3};
Point(4) = {0, 3, 0}; Point(5) = {1, 3, 0}; Point(6) = {2, 3, 0};
BSpline(2) = {4, 5, 6};
)").model;
  Vec2 p0{0, 0}, p1{1, 2}, p2{3, 0.5};
  for (double u : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    // P' = 2 ((1 - u)(P1 - P0) + u (P2 - P1)), P'' = 2 (P2 - 2 P1 + P0).
    Vec2 d1 = 2.0 * ((1 - u) * (p1 - p0) + u * (p2 - p1));
    Vec2 d2 = 2.0 * (p2 - 2.0 * p1 + p0);
    double radius = std::pow(norm(d1), 3) / std::fabs(cross(d1, d2));
    EXPECT_NEAR(curvature_size(curve_of(m, 1), u, 16), 2 * kPi * radius / 16, 1e-12 * radius) << u;
  }
  EXPECT_EQ(curvature_size(curve_of(m, 2), 0.4, 16), INFINITY);  // collinear control points
}

// Curvature from eval() alone: fourth-order central differences, inside one polynomial piece.
double radius_by_differences(const Curve& c, double u, double h) {
  auto p = [&](double t) { return c.eval(t); };
  Vec2 d1 = (p(u - 2 * h) - 8.0 * p(u - h) + 8.0 * p(u + h) - p(u + 2 * h)) / (12 * h);
  Vec2 d2 = (-1.0 * p(u - 2 * h) + 16.0 * p(u - h) - 30.0 * p(u) + 16.0 * p(u + h) - p(u + 2 * h)) / (12 * h * h);
  return std::pow(norm(d1), 3) / std::fabs(cross(d1, d2));
}

TEST(CurvatureSize, CubicSplinesAgainstFiniteDifferences) {
  Model m = read_geo_string(R"(
Point(1) = {0, 0, 0}; Point(2) = {1, 1.5, 0}; Point(3) = {2.5, 1.8, 0}; Point(4) = {3.5, 0.2, 0};
Point(5) = {4.2, -1, 0}; Point(6) = {6, -0.4, 0};
BSpline(1) = {1, 2, 3, 4, 5, 6};
Spline(2) = {1, 2, 3, 4, 5, 6};
)").model;
  // BSpline: 3 spans (knots 1/3, 2/3); Spline: 5 pieces (joints at k/5). Points mid-piece.
  for (auto [id, us] : {std::pair<int, std::vector<double>>{1, {0.05, 0.2, 0.5, 0.8, 0.95}},
                        std::pair<int, std::vector<double>>{2, {0.1, 0.3, 0.5, 0.7, 0.9}}}) {
    for (double u : us) {
      double radius = radius_by_differences(curve_of(m, id), u, 1e-3);
      EXPECT_NEAR(curvature_size(curve_of(m, id), u, 24) / (2 * kPi * radius / 24), 1.0, 1e-7) << id << " " << u;
    }
  }
}

}  // namespace
}  // namespace frontmesh
