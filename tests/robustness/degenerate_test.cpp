// Degenerate but valid input (issue 5, item 2): each model meshes, and the mesh passes the full
// validity checker of tests/support/mesh_checker.h (every triangle counter-clockwise under the
// exact orient2d, conforming, the boundary discretization present edge for edge, areas summing
// to the domain's, Euler characteristic 1 - holes). Scaling by powers of two gives the same mesh
// scaled; other scales and large offsets give counts within 1 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "frontmesh/geo.h"
#include "frontmesh/mesher.h"
#include "support/mesh_checker.h"

namespace frontmesh {
namespace {

constexpr double kPi = std::numbers::pi;

std::string num(double v) { return fmt::format("{:.17g}", v); }

// .geo text of a closed polygon of Lines through `corners` with size lc, as loop `loop` with
// point and curve ids from `first` on (the caller keeps them apart).
std::string polygon(const std::vector<Vec2>& corners, double lc, int first, int loop) {
  std::string out;
  const int n = static_cast<int>(corners.size());
  for (int i = 0; i < n; ++i) {
    out += fmt::format("Point({}) = {{{}, {}, 0, {}}};\n", first + i, num(corners[i].x), num(corners[i].y), num(lc));
  }
  std::string ids;
  for (int i = 0; i < n; ++i) {
    out += fmt::format("Line({}) = {{{}, {}}};\n", first + i, first + i, first + (i + 1) % n);
    ids += (i ? ", " : "") + std::to_string(first + i);
  }
  out += fmt::format("Curve Loop({}) = {{{}}};\n", loop, ids);
  return out;
}

std::vector<Vec2> regular(int n, Vec2 centre, double radius, double phase = 0.0) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    double a = phase + 2 * kPi * i / n;
    p.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
  }
  return p;
}

// Meshes the .geo text and runs the checker; returns the result for further checks.
MeshResult mesh_valid(const std::string& geo, const Options& options = {}) {
  Model model = read_geo_string(geo, "degenerate.geo").model;
  Options bounded = options;
  bounded.time_limit = 120;  // a hang fails the test instead of stalling ctest
  MeshResult r = mesh(model, bounded);
  EXPECT_FALSE(r.mesh.triangles.empty()) << geo;
  EXPECT_EQ(testing::check_mesh(r.mesh, model), "") << geo;
  return r;
}

TEST(Degenerate, CollinearRunsOfBoundaryPoints) {
  // The bottom side as 12 collinear Lines of uneven lengths, the top as one Line.
  std::vector<Vec2> corners;
  for (double x : {0.0, 0.01, 0.02, 0.1, 0.11, 0.3, 0.31, 0.5, 0.7, 0.71, 0.9, 0.999}) corners.push_back({x, 0.0});
  corners.push_back({1, 0});
  corners.push_back({1, 1});
  corners.push_back({0, 1});
  mesh_valid(polygon(corners, 0.08, 1, 1) + "Plane Surface(1) = {1};\n");
  // Every side a run of 40 collinear points, the size much larger than their spacing.
  std::vector<Vec2> grid;
  const int k = 40;
  for (int i = 0; i < k; ++i) grid.push_back({double(i) / k, 0});
  for (int i = 0; i < k; ++i) grid.push_back({1, double(i) / k});
  for (int i = 0; i < k; ++i) grid.push_back({1 - double(i) / k, 1});
  for (int i = 0; i < k; ++i) grid.push_back({0, 1 - double(i) / k});
  mesh_valid(polygon(grid, 0.3, 1, 1) + "Plane Surface(1) = {1};\n");
  // The same with a size equal to the spacing: boundary and front points on one lattice.
  mesh_valid(polygon(grid, 1.0 / k, 1, 1) + "Plane Surface(1) = {1};\n");
}

TEST(Degenerate, RegularPolygonsAndCocircularPoints) {
  for (int n : {3, 4, 6, 17, 64, 360}) {
    SCOPED_TRACE(n);
    const double side = 2 * std::sin(kPi / n);
    mesh_valid(polygon(regular(n, {0, 0}, 1.0), 0.15, 1, 1) + "Plane Surface(1) = {1};\n");
    // The size equal to the side: every boundary node on one circle and nothing else.
    mesh_valid(polygon(regular(n, {0, 0}, 1.0), side, 1, 1) + "Plane Surface(1) = {1};\n");
  }
  // Concentric regular polygons (a 16-gon hole in a 48-gon, aligned vertices): many points on
  // two circles.
  mesh_valid(polygon(regular(48, {0, 0}, 1.0), 0.1, 1, 1) + polygon(regular(16, {0, 0}, 0.5), 0.1, 101, 2) +
             "Plane Surface(1) = {1, 2};\n");
  // A circle as four arcs, with the size making an octagon-like coarse polygon.
  mesh_valid(
      "Point(1) = {0, 0, 0, 0.7}; Point(2) = {1, 0, 0, 0.7}; Point(3) = {0, 1, 0, 0.7};\n"
      "Point(4) = {-1, 0, 0, 0.7}; Point(5) = {0, -1, 0, 0.7};\n"
      "Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};\n"
      "Curve Loop(1) = {1, 2, 3, 4};\nPlane Surface(1) = {1};\n");
}

// A square with a circular hole and a curved side, scaled by s and shifted by `offset` (in units
// of the model's size, 1).
std::string scaled_model(double s, Vec2 offset) {
  auto p = [&](int id, double x, double y, double lc) {
    return fmt::format("Point({}) = {{{}, {}, 0, {}}};\n", id, num(s * x + offset.x), num(s * y + offset.y), num(s * lc));
  };
  return p(1, 0, 0, 0.06) + p(2, 1, 0, 0.06) + p(3, 1, 1, 0.1) + p(4, 0, 1, 0.1) + p(5, 0.5, 1.2, 0.1) +
         p(6, 0.4, 0.45, 0.03) + p(7, 0.55, 0.45, 0.03) + p(8, 0.4, 0.6, 0.03) + p(9, 0.25, 0.45, 0.03) +
         p(10, 0.4, 0.3, 0.03) +
         "Line(1) = {1, 2}; Line(2) = {2, 3}; Spline(3) = {3, 5, 4}; Line(4) = {4, 1};\n"
         "Circle(5) = {7, 6, 8}; Circle(6) = {8, 6, 9}; Circle(7) = {9, 6, 10}; Circle(8) = {10, 6, 7};\n"
         "Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, 8};\nPlane Surface(1) = {1, 2};\n";
}

TEST(Degenerate, PowerOfTwoScalesGiveTheSameMeshScaled) {
  const MeshResult base = mesh_valid(scaled_model(1.0, {0, 0}));
  for (int k : {-27, -26, 26, 27}) {
    SCOPED_TRACE(k);
    const double s = std::ldexp(1.0, k);
    const MeshResult r = mesh_valid(scaled_model(s, {0, 0}));
    ASSERT_EQ(r.mesh.points.size(), base.mesh.points.size());
    ASSERT_EQ(r.mesh.triangles.size(), base.mesh.triangles.size());
    EXPECT_TRUE(r.mesh.triangles == base.mesh.triangles) << "the connectivity differs";
    double worst = 0.0;
    for (std::size_t i = 0; i < r.mesh.points.size(); ++i) {
      worst = std::max(worst, distance(r.mesh.points[i] / s, base.mesh.points[i]));
    }
    EXPECT_LE(worst, 1e-12) << "largest distance of a node from the scaled base node, in model units";
  }
}

TEST(Degenerate, DecimalScalesAndOffsetsKeepTheCounts) {
  const MeshResult base = mesh_valid(scaled_model(1.0, {0, 0}));
  const double n = static_cast<double>(base.mesh.triangles.size());
  struct Variant {
    double scale;
    Vec2 offset;
  };
  for (const Variant& v : std::vector<Variant>{{1e-8, {0, 0}}, {1e8, {0, 0}}, {1.0, {1e6, 0}}, {1.0, {-1e6, 1e6}},
                                               {1e-3, {1e3, 1e3}}}) {
    SCOPED_TRACE(fmt::format("scale {:g} offset ({:g}, {:g})", v.scale, v.offset.x, v.offset.y));
    const MeshResult r = mesh_valid(scaled_model(v.scale, v.offset));
    EXPECT_NEAR(static_cast<double>(r.mesh.triangles.size()), n, 0.01 * n);
  }
}

TEST(Degenerate, OneDegreeAngles) {
  const double a = kPi / 180;
  // A triangle with a 1-degree tip.
  mesh_valid(polygon({{0, 0}, {1, 0}, {std::cos(a), std::sin(a)}}, 0.05, 1, 1) + "Plane Surface(1) = {1};\n");
  // A square with a 1-degree notch cut in from the top (a reflex corner of 359 degrees at the
  // top and a 1-degree gap between the notch's sides).
  const double half = 0.8 * std::tan(a / 2);
  mesh_valid(polygon({{0, 0}, {1, 0}, {1, 1}, {0.5 + half, 1}, {0.5, 0.2}, {0.5 - half, 1}, {0, 1}}, 0.05, 1, 1) +
             "Plane Surface(1) = {1};\n");
  // A 1-degree spike pointing into the square.
  mesh_valid(polygon({{0, 0}, {1, 0}, {1, 0.5 - half}, {0.2, 0.5}, {1, 0.5 + half}, {1, 1}, {0, 1}}, 0.05, 1, 1) +
             "Plane Surface(1) = {1};\n");
}

TEST(Degenerate, CurvesMuchShorterThanRho) {
  // Corners 1e-4 and 1e-5 apart on the bottom side and a 1e-4 step in the right side, size 0.1.
  mesh_valid(polygon({{0, 0}, {1e-5, 0}, {1e-4, 0}, {1, 0}, {1, 0.5}, {1 + 1e-4, 0.5 + 1e-4}, {1 + 1e-4, 1}, {0, 1}},
                     0.1, 1, 1) +
             "Plane Surface(1) = {1};\n");
  // A tiny hole (radius 1e-4) in a coarse square.
  mesh_valid(polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.2, 1, 1) + polygon(regular(6, {0.5, 0.5}, 1e-4), 0.2, 11, 2) +
             "Plane Surface(1) = {1, 2};\n");
}

TEST(Degenerate, RhoMuchLargerThanTheDomain) {
  mesh_valid(polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1e3, 1, 1) + "Plane Surface(1) = {1};\n");
  mesh_valid(polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1e3, 1, 1) + polygon(regular(5, {0.5, 0.5}, 0.2), 1e3, 11, 2) +
             "Plane Surface(1) = {1, 2};\n");
  mesh_valid(
      "Point(1) = {0, 0, 0, 1e6}; Point(2) = {1, 0, 0, 1e6}; Point(3) = {0, 1, 0, 1e6};\n"
      "Point(4) = {-1, 0, 0, 1e6}; Point(5) = {0, -1, 0, 1e6};\n"
      "Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};\n"
      "Curve Loop(1) = {1, 2, 3, 4};\nPlane Surface(1) = {1};\n");
  // A periodic BSpline alone (one closed curve) with a huge size.
  mesh_valid(
      "Point(1) = {1, 0, 0, 1e3}; Point(2) = {0, 1, 0, 1e3}; Point(3) = {-1, 0, 0, 1e3}; Point(4) = {0, -1, 0, 1e3};\n"
      "BSpline(1) = {1, 2, 3, 4, 1};\nCurve Loop(1) = {1};\nPlane Surface(1) = {1};\n");
}

const std::string kUnitSquareNoSizes = polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.0, 1, 1) + "Plane Surface(1) = {1};\n";

std::string with_field(const std::string& expression) {
  return kUnitSquareNoSizes + "Field[1] = MathEval; Field[1].F = \"" + expression +
         "\";\nBackground Field = 1;\nMesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0;\n";
}

TEST(Degenerate, RhoVaryingThousandToOneWithinAFewElements) {
  // From 0.001 at the centre to 1 at distance 0.05, exponentially (a factor 1000 within a few
  // elements of the smallest size).
  mesh_valid(with_field("0.001 * exp(6.907755278982137 * min(1, sqrt((x - 0.5)^2 + (y - 0.5)^2) / 0.05))"));
  // On the boundary: a corner at 0.001, the others at 1, extended from the boundary.
  mesh_valid("Point(1) = {0, 0, 0, 0.001}; Point(2) = {1, 0, 0, 1}; Point(3) = {1, 1, 0, 1}; Point(4) = {0, 1, 0, 1};\n"
             "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
             "Curve Loop(1) = {1, 2, 3, 4};\nPlane Surface(1) = {1};\n");
}

TEST(Degenerate, DiscontinuousRho) {
  // A 10:1 step across x = 0.5 (as the paper's size functions, written with step()).
  mesh_valid(with_field("0.02 + 0.18 * step(x - 0.5)"));
  // A 1000:1 jump: a disk of radius 0.02 at 0.001 in a square at 1.
  mesh_valid(with_field("1 - 0.999 * step(0.02 - sqrt((x - 0.5)^2 + (y - 0.5)^2))"));
  // A checkerboard of 0.03 and 0.15.
  mesh_valid(with_field("0.03 + 0.12 * step(sin(12 * x) * sin(12 * y))"));
}

}  // namespace
}  // namespace frontmesh
