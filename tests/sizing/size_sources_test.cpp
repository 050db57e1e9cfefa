// SizeField::from_model with the sources of issue 6: a background mesh (--size-from) combined by
// min with the model's field, the gradation (--gradation) applied to the whole size, and the
// curvature sizes (Mesh.MeshSizeFromCurvature) on arcs and splines and, through the gradation,
// inside.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <string>

#include "frontmesh/fields.h"
#include "frontmesh/geo.h"
#include "frontmesh/mesher.h"
#include "frontmesh/quality.h"
#include "frontmesh/sizing.h"
#include "support/paths.h"
#include "support/run.h"

namespace frontmesh {
namespace {

constexpr double kPi = std::numbers::pi;

SizeOverrides overrides(double gradation, std::optional<std::string> size_from = {}, double factor = 1.0) {
  SizeOverrides o;
  o.gradation = gradation;
  o.size_from = std::move(size_from);
  o.factor = factor;
  return o;
}

Options with_gradation(double gradation) {
  Options o;
  o.gradation = gradation;
  return o;
}

// A size mesh on [0, 2] x [0, 1] (two triangles) with the linear size 0.1 + 0.2 x + 0.3 y at
// its nodes: interpolation gives it back exactly.
double plane(Vec2 p) { return 0.1 + 0.2 * p.x + 0.3 * p.y; }

std::string write_size_mesh(const std::string& tag) {
  std::string path = testing::temp_dir(tag) + "/size.msh";
  testing::write_text(path, R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
4
1 0 0 0
2 2 0 0
3 2 1 0
4 0 1 0
$EndNodes
$Elements
2
1 2 2 0 1 1 2 3
2 2 2 0 1 1 3 4
$EndElements
$NodeData
1
"size"
1
0
3
0
1
4
1 0.1
2 0.5
3 0.8
4 0.4
$EndNodeData
)");
  return path;
}

constexpr const char* kSquare = R"(
Mesh.MeshSizeFromPoints = 0;
Point(1) = {0, 0, 0}; Point(2) = {2, 0, 0}; Point(3) = {2, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
)";

TEST(SizeFrom, CombinedByMinWithTheModelsField) {
  std::string path = write_size_mesh("size-from");
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> ux(0.0, 2.0), uy(0.0, 1.0);
  // Alone: the mesh's size.
  Model alone = read_geo_string(kSquare).model;
  SizeField only = SizeField::from_model(alone, overrides(0.0, path));
  // With a field: the minimum of both.
  Model with_field = read_geo_string(std::string(kSquare) + "Field[1] = MathEval; Field[1].F = \"0.45\";\n"
                                                            "Background Field = 1;\n")
                         .model;
  SizeField both = SizeField::from_model(with_field, overrides(0.0, path));
  for (int k = 0; k < 500; ++k) {
    Vec2 p{ux(random), uy(random)};
    ASSERT_NEAR(only(p), plane(p), 1e-14);
    ASSERT_NEAR(both(p), std::min(0.45, plane(p)), 1e-14);
  }
  // The size factor applies to the mesh's size like to every source.
  SizeField scaled = SizeField::from_model(alone, overrides(0.0, path, 0.5));
  EXPECT_NEAR(scaled({1.0, 0.5}), 0.5 * plane({1.0, 0.5}), 1e-14);
}

TEST(SizeFrom, MissingAndBadFilesNameTheFile) {
  Model model = read_geo_string(kSquare).model;
  std::string missing = testing::temp_dir("size-from-missing") + "/nothing.msh";
  try {
    SizeField::from_model(model, overrides(-1.0, missing));
    FAIL() << "no error for a missing file";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("nothing.msh"), std::string::npos) << e.what();
  }
  std::string bad = testing::temp_dir("size-from-bad") + "/bad.msh";
  testing::write_text(bad, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n");
  try {
    SizeField::from_model(model, overrides(-1.0, bad));
    FAIL() << "no error for a truncated file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.msh"), std::string::npos) << e.what();
  }
}

// The paper's f5 kind of size: jumps across x = 0.5 and y = 0.15.
constexpr const char* kJumps = R"geo(
Mesh.MeshSizeFromPoints = 0;
Point(1) = {-1, -1, 0}; Point(2) = {2, -1, 0}; Point(3) = {2, 2, 0}; Point(4) = {-1, 2, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Field[1] = MathEval;
Field[1].F = "step(0.5 - x) * (0.2 * sqrt(x^2 + y^2) + 0.02) + (1 - step(0.5 - x)) * (0.1 + 0.15 * step(y - 0.15))";
Background Field = 1;
)geo";

TEST(GradationOfTheSize, BoundedGradientNeverAboveTheInput) {
  Model model = read_geo_string(kJumps).model;
  SizeField raw = SizeField::from_model(model, overrides(0.0));
  EXPECT_EQ(raw.gradation(), 0.0);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  for (double g : {0.2, 0.5}) {
    SizeField graded = SizeField::from_model(model, overrides(g));
    EXPECT_EQ(graded.gradation(), g);
    SizeField copy = graded;  // copies own their graded field
    double excess = 0.0;
    for (int k = 0; k < 5000; ++k) {
      Vec2 a{u(random), u(random)};
      Vec2 b = a + 0.05 * Vec2{u(random) - 0.5, u(random) - 0.5};
      if (b.x < -1 || b.x > 2 || b.y < -1 || b.y > 2) continue;
      double ha = graded(a), hb = copy(b);
      ASSERT_LE(ha, raw(a));
      ASSERT_EQ(ha, copy(a));
      excess = std::max(excess, (std::fabs(ha - hb) - g * distance(a, b)) / (g * std::min(ha, hb)));
    }
    // Within the sampling allowance of graded_field (gradation_test.cpp: 0.18 G h with leaves
    // of rho / 2), larger here because SizeField grades on leaves of 2 rho where rho is smooth.
    EXPECT_LE(excess, 0.25) << g;
    // Across the jump at y = 0.15 on the right (0.1 below, 0.25 above) the graded size rises
    // at slope <= G from the small side.
    Vec2 low{0.52, 0.1}, high{0.52, 0.4};
    EXPECT_LE(graded(high) - graded(low), g * 0.3 * 1.18);
    EXPECT_GT(raw(high) - raw(low), 0.14);
  }
  // The default is kDefaultGradation; bad values are errors.
  EXPECT_EQ(SizeField::from_model(model).gradation(), kDefaultGradation);
  EXPECT_THROW(SizeField::from_model(model, overrides(-0.5)), InvalidSizeField);
  EXPECT_THROW(SizeField::from_model(model, overrides(NAN)), InvalidSizeField);
  EXPECT_THROW(SizeField::from_model(model, overrides(INFINITY)), InvalidSizeField);
}

TEST(GradationOfTheSize, ErrorsOfTheFieldStillSurface) {
  // A field that is negative somewhere: the graded size reports it like the raw one.
  Model model = read_geo_string(std::string(kSquare) + "Field[1] = MathEval; Field[1].F = \"0.5 * step(x - 1) - 0.1\";\n"
                                                       "Background Field = 1;\n")
                    .model;
  SizeField graded = SizeField::from_model(model, overrides(0.3));
  EXPECT_THROW(graded({0.5, 0.5}), InvalidSizeField);
  EXPECT_TRUE(std::isnan(graded.at_or_nan({0.5, 0.5})));
  EXPECT_GT(graded({1.5, 0.5}), 0.0);
}

// A disc of radius 1 made of four arcs, with a large constant size.
constexpr const char* kDisc = R"(
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 20;
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {0, 1, 0}; Point(4) = {-1, 0, 0}; Point(5) = {0, -1, 0};
Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Field[1] = MathEval; Field[1].F = "2";
Background Field = 1;
)";

TEST(CurvatureSizing, OnArcsAndInsideThroughTheGradation) {
  Model model = read_geo_string(kDisc).model;
  const double expected = 2 * kPi / 20;
  SizeField off = SizeField::from_model(model, overrides(0.0));
  EXPECT_EQ(off.from_curvature(), 20);
  for (int id = 1; id <= 4; ++id) {
    for (double u : {0.0, 0.3, 1.0}) {
      EXPECT_NEAR(off.on_curve(model.curve(id), u), expected, 1e-12);
    }
  }
  EXPECT_EQ(off({0.0, 0.0}), 2.0);  // no gradation: the interior keeps the field
  // Clamped and scaled like every source.
  SizeField scaled = SizeField::from_model(model, overrides(0.0, {}, 0.5));
  EXPECT_NEAR(scaled.on_curve(model.curve(2), 0.5), 0.5 * expected, 1e-12);
  // With the gradation the curvature sizes are cones' sources: inside, about
  // 2 pi / 20 + G * distance to the circle (the samples lie on the circle, 16 per arc; a cone
  // reaches a point through the quadtree leaf around it, so up to G times a leaf's size more).
  SizeField graded = SizeField::from_model(model, overrides(0.3));
  for (double r : {0.0, 0.5, 0.9}) {
    Vec2 p{r * std::cos(0.4), r * std::sin(0.4)};
    double bound = expected + 0.3 * (1.0 - r);
    EXPECT_LE(graded(p), bound + 0.3 * 0.3) << r;
    EXPECT_GT(graded(p), expected) << r;
  }
  // Meshed: about 20 boundary edges around the circle (a 2 pi / 20 arc is 0.3129 long, the
  // chord 0.3129 * (1 - 0.004)).
  MeshResult result = mesh(model, with_gradation(0.3));
  std::size_t on_circle = result.mesh.edges.size();
  EXPECT_GE(on_circle, 19u);
  EXPECT_LE(on_circle, 22u);
  QualitySummary q = measure_quality(result.mesh, &result.size);
  EXPECT_GT(q.conformity_in_range, 0.95);
  // Off (N = 0): the field alone, a handful of edges.
  Model coarse = read_geo_string(std::string(kDisc) + "Mesh.MeshSizeFromCurvature = 0;\n").model;
  EXPECT_LT(mesh(coarse, with_gradation(0.3)).mesh.edges.size(), 8u);
}

TEST(CurvatureSizing, SplinesByMin) {
  Model model = read_geo_string(R"(
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 12;
Point(1) = {0, 0, 0}; Point(2) = {1, 2, 0}; Point(3) = {3, 0.5, 0}; Point(4) = {4, 0, 0};
BSpline(1) = {1, 2, 3, 4}; Line(2) = {4, 1};
Curve Loop(1) = {1, 2}; Plane Surface(1) = {1};
Field[1] = MathEval; Field[1].F = "0.3";
Background Field = 1;
)")
                    .model;
  SizeField size = SizeField::from_model(model, overrides(0.0));
  const Curve& spline = model.curve(1);
  for (double u : {0.05, 0.3, 0.5, 0.7, 0.95}) {
    EXPECT_EQ(size.on_curve(spline, u), std::min(0.3, curvature_size(spline, u, 12))) << u;
  }
  EXPECT_EQ(size.on_curve(model.curve(2), 0.5), 0.3);
}

// The whole run (the library's mesh(), as the command line calls it) on the f5 kind of size:
// the gradation keeps conformity against the corrected field and raises alpha_mean; alpha_min
// stays within the paper-mesher target (both are near the smoothing's 0.85, where any change of
// the mesh moves the minimum either way by a few hundredths).
TEST(GradationOfTheSize, SharedCaseF5) {
  Model model = read_geo_file(testing::shared_case("naca0012_f5.geo")).model;
  MeshResult raw = mesh(model, with_gradation(0.0));
  MeshResult graded = mesh(model, with_gradation(0.3));
  QualitySummary q0 = measure_quality(raw.mesh, &raw.size);
  QualitySummary q1 = measure_quality(graded.mesh, &graded.size);
  EXPECT_GE(q1.conformity_in_range, 0.95);
  EXPECT_GE(q1.alpha_min, 0.8);
  EXPECT_GT(q1.alpha_mean, q0.alpha_mean);
}

// The command line: --size-from and --gradation reach the mesher; a missing size file is an
// input error (exit 2) that names the file; a negative gradation too.
TEST(SizeOptionsCli, SizeFromAndGradation) {
  std::string dir = testing::temp_dir("size-cli");
  std::string geo = dir + "/square.geo";
  testing::write_text(geo, kSquare);
  std::string size = write_size_mesh("size-cli-mesh");
  auto fine = testing::run_cli({geo, "--size-from", size, "-o", dir + "/a.msh", "--report", dir + "/a.json"});
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  auto coarse = testing::run_cli({geo, "-o", dir + "/b.msh", "--report", dir + "/b.json"});
  ASSERT_EQ(coarse.exit_code, 0) << coarse.err;
  auto triangles = [](const std::string& report) {
    std::string text = testing::read_text(report);
    auto at = text.find("\"triangles\"");
    return std::stol(text.substr(text.find(':', at) + 1));
  };
  // Sizes 0.1 .. 0.8 instead of the bounding-box diagonal: many more triangles.
  EXPECT_GT(triangles(dir + "/a.json"), 10 * triangles(dir + "/b.json"));
  auto missing = testing::run_cli({geo, "--size-from", dir + "/absent.msh", "-o", dir + "/c.msh"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("absent.msh"), std::string::npos) << missing.err;
  auto negative = testing::run_cli({geo, "--gradation", "-1.5", "-o", dir + "/d.msh"});
  EXPECT_EQ(negative.exit_code, 2) << negative.err;
  EXPECT_NE(negative.err.find("gradation"), std::string::npos) << negative.err;
  auto minus_one = testing::run_cli({geo, "--gradation", "-1", "-o", dir + "/d.msh"});  // no sentinel value
  EXPECT_EQ(minus_one.exit_code, 2) << minus_one.err;
  auto off = testing::run_cli({geo, "--size-from", size, "--gradation", "0", "-o", dir + "/e.msh"});
  EXPECT_EQ(off.exit_code, 0) << off.err;
}

// Issue 6's acceptance: examples/threshold.geo (Distance + Threshold) meshes with conformity
// >= 97% against its field (docs/sizing.md compares the counts with Gmsh's).
TEST(ThresholdExample, Conformity) {
  Model model = read_geo_file(testing::source_path("examples/threshold.geo")).model;
  MeshResult result = mesh(model);
  QualitySummary q = measure_quality(result.mesh, &result.size);
  EXPECT_GE(q.conformity_in_range, 0.97);
  // As many triangles as the field asks for: within 10% of the prediction, the integral of
  // dA / (sqrt(3)/4 rho^2). (tests/python/test_gmsh_reads.py compares the count with Gmsh's.)
  EXPECT_GT(q.triangles, 0.9 * result.stats.predicted_triangles);
  EXPECT_LT(q.triangles, 1.1 * result.stats.predicted_triangles);
}

}  // namespace
}  // namespace frontmesh
