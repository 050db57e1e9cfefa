// The predicted triangle count (src/mesher/prediction.h): the batched size queries give the plain
// recursion's count bit for bit, also where a tree's share of the evaluation budget runs out, with
// point sizes, a gradation and several surfaces; and the count is near the integral.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "frontmesh/boundary.h"
#include "frontmesh/geo.h"
#include "frontmesh/sizing.h"
#include "mesher/prediction.h"

namespace frontmesh {
namespace {

using detail::predicted_triangles;
using detail::SizeQueries;

Model model_of(const std::string& text) { return read_geo_string(text, "prediction.geo").model; }

const char* kSquareWithHole = R"(
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Point(5) = {0.4, 0.4, 0, 0.05}; Point(6) = {0.6, 0.4, 0, 0.05}; Point(7) = {0.5, 0.6, 0, 0.05};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 5};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7};
Plane Surface(1) = {1, 2};
)";

void expect_same_counts(const Model& model, const SizeOverrides& overrides, const char* what) {
  SizeField size = SizeField::from_model(model, overrides);
  BoundaryMesh boundary = discretize_boundary(model, size);
  double batched = predicted_triangles(model, boundary, size, nullptr, SizeQueries::batched);
  double plain = predicted_triangles(model, boundary, size, nullptr, SizeQueries::one_by_one);
  EXPECT_EQ(batched, plain) << what;
  EXPECT_GT(batched, 0.0) << what;
  // With point sizes standing for the extension (any positive values per boundary node).
  std::vector<double> lc(boundary.nodes.size());
  for (std::size_t v = 0; v < lc.size(); ++v) lc[v] = 0.02 + 0.05 * boundary.nodes[v].x + 0.03 * (v % 3);
  double batched_lc = predicted_triangles(model, boundary, size, &lc, SizeQueries::batched);
  double plain_lc = predicted_triangles(model, boundary, size, &lc, SizeQueries::one_by_one);
  EXPECT_EQ(batched_lc, plain_lc) << what << ", with point sizes";
}

TEST(PredictedCount, BatchedQueriesGiveThePlainRecursionsCount) {
  SizeOverrides plain;
  plain.gradation = 0.0;
  SizeOverrides graded;
  graded.gradation = 0.3;
  for (const std::string& field :
       {std::string(), std::string("Field[1] = MathEval; Field[1].F = \"0.01 + 0.2*sqrt((x-0.5)^2 + y^2)\";"
                                   "Background Field = 1;")}) {
    Model model = model_of(kSquareWithHole + field);
    expect_same_counts(model, plain, "square with a hole");
    expect_same_counts(model, graded, "square with a hole, graded");
  }
  // Two surfaces sharing a curve.
  Model two = model_of(R"(
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {2, 0, 0, 0.05};
Point(4) = {2, 1, 0, 0.05}; Point(5) = {1, 1, 0, 0.1}; Point(6) = {0, 1, 0, 0.2};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 1};
Line(7) = {2, 5};
Curve Loop(1) = {1, 7, 5, 6}; Plane Surface(1) = {1};
Curve Loop(2) = {2, 3, 4, -7}; Plane Surface(2) = {2};
)");
  expect_same_counts(two, plain, "two surfaces");
}

TEST(PredictedCount, SameCountWhereTheBudgetRunsOut) {
  // A size that oscillates faster than the boundary's triangles resolve: the recursion never
  // settles and the trees spend their whole shares of the four million evaluations.
  Model model = model_of(kSquareWithHole);
  long calls = 0;
  SizeOverrides o;
  o.gradation = 0.0;
  o.field = make_function_field([&calls](Vec2 p) {
    ++calls;
    return 0.05 * (1.5 + std::sin(3000 * p.x) * std::sin(3000 * p.y));
  });
  SizeField size = SizeField::from_model(model, o);
  BoundaryMesh boundary = discretize_boundary(model, size);
  calls = 0;
  double plain = predicted_triangles(model, boundary, size, nullptr, SizeQueries::one_by_one);
  EXPECT_GT(calls, 3'000'000);  // the budget was spent
  calls = 0;
  double batched = predicted_triangles(model, boundary, size, nullptr, SizeQueries::batched);
  EXPECT_EQ(batched, plain);
  EXPECT_GT(calls, 3'000'000);
  // And with a MathEval field of the same size (evaluated in blocks).
  expect_same_counts(model_of(std::string(kSquareWithHole) +
                              "Field[1] = MathEval; Field[1].F = \"0.05*(1.5 + sin(3000*x)*sin(3000*y))\";"
                              "Background Field = 1;"),
                     SizeOverrides{}, "oscillating size");
}

TEST(PredictedCount, NearTheIntegralOfAConstantSize) {
  // rho = 0.01 on the unit square: 1 / (sqrt(3)/4 * 1e-4) = 23094 triangles.
  Model model = model_of(R"(
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Field[1] = MathEval; Field[1].F = "0.01"; Background Field = 1;
)");
  SizeOverrides plain;
  plain.gradation = 0.0;
  SizeField size = SizeField::from_model(model, plain);
  BoundaryMesh boundary = discretize_boundary(model, size);
  EXPECT_NEAR(predicted_triangles(model, boundary, size), 1.0 / (std::sqrt(3.0) / 4.0 * 1e-4), 1.0);
}

}  // namespace
}  // namespace frontmesh
