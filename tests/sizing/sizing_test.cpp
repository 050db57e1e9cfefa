// The size field: MathEval syntax (Gmsh's and our extensions), Gmsh's size order, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "frontmesh/geo.h"
#include "frontmesh/sizing.h"

namespace frontmesh {
namespace {

double eval(const std::string& expression, double x, double y) {
  return make_math_eval_field(expression)->value({x, y});
}

TEST(MathEval, GmshSyntax) {
  EXPECT_DOUBLE_EQ(eval("x^2 + y^2", 3, 4), 25);
  EXPECT_DOUBLE_EQ(eval("step(0.5-x)", 0.5, 0), 1);  // step(0) = 1
  EXPECT_DOUBLE_EQ(eval("step(0.5-x)", 0.6, 0), 0);
  EXPECT_DOUBLE_EQ(eval("sign(x)", 0, 0), 1);  // Gmsh: sign(0) = 1
  EXPECT_DOUBLE_EQ(eval("sign(x)", -2, 0), -1);
  EXPECT_DOUBLE_EQ(eval("min(x, y, 0.5)", 1, 2), 0.5);
  EXPECT_DOUBLE_EQ(eval("max(x, y, 0.5, 7)", 1, 2), 7);
  EXPECT_DOUBLE_EQ(eval("Sqrt(x) + sqrt(y)", 4, 9), 5);
  EXPECT_DOUBLE_EQ(eval("Abs(x) + abs(y) + fabs(x)", -1, -2), 4);
  EXPECT_DOUBLE_EQ(eval("floor(x) + ceil(y) + round(2.5)", 1.5, 1.5), 6);
  EXPECT_DOUBLE_EQ(eval("7 % 4", 0, 0), 3);
  EXPECT_NEAR(eval("Sin(pi/2) + cos(0) + Exp(0) + log(exp(2)) + Log10(100)", 0, 0), 1 + 1 + 1 + 2 + 2, 1e-15);
  EXPECT_NEAR(eval("Atan2(y, x)", 1, 1), std::atan(1.0), 1e-15);
  EXPECT_NEAR(eval("tanh(0) + sinh(0) + cosh(0) + asin(1) - acos(0)", 0, 0), 1.0, 1e-15);
}

TEST(MathEval, FrontmeshExtensions) {
  EXPECT_DOUBLE_EQ(eval("x < 0.5 ? 0.1 : 0.2", 0.3, 0), 0.1);
  EXPECT_DOUBLE_EQ(eval("x < 0.5 ? 0.1 : 0.2", 0.7, 0), 0.2);
  EXPECT_DOUBLE_EQ(eval("(x > 0 && y > 0) ? 1 : 2", 1, 1), 1);
  EXPECT_DOUBLE_EQ(eval("(x > 0 || y > 0) ? 1 : 2", -1, 1), 1);
  EXPECT_DOUBLE_EQ(eval("x >= 1 ? 3 : 4", 1, 0), 3);
  EXPECT_DOUBLE_EQ(eval("x == 1 ? 3 : 4", 1, 0), 3);
  EXPECT_DOUBLE_EQ(eval("x != 1 ? 3 : 4", 1, 0), 4);
}

TEST(MathEval, SyntaxErrorsNameTheFieldAndThePosition) {
  try {
    make_math_eval_field("0.1 + * x", 3, SourceLocation{"case.geo", 7, 12});
    FAIL() << "expected InvalidSizeField";
  } catch (const InvalidSizeField& e) {
    std::string what = e.what();
    EXPECT_EQ(what.rfind("case.geo:7:12: error: field 3 (MathEval): bad expression at character", 0), 0u) << what;
  }
  EXPECT_THROW(make_math_eval_field("foo(x)"), InvalidSizeField);
  EXPECT_THROW(make_math_eval_field("(x"), InvalidSizeField);
}

TEST(SizeField, ClampThenFactorAsGmsh) {
  GeoDocument doc = read_geo_string(R"(
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0};
Line(1) = {1, 2};
Field[1] = MathEval; Field[1].F = "x";
Background Field = 1;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeMin = 0.2;
Mesh.MeshSizeMax = 0.6;
Mesh.MeshSizeFactor = 0.5;
)");
  // Without the gradation, whatever the default (this size grows at 0.5, more than any G would allow).
  SizeOverrides ungraded;
  ungraded.gradation = 0.0;
  SizeField size = SizeField::from_model(doc.model, ungraded);
  EXPECT_DOUBLE_EQ(size({0.1, 0}), 0.2 * 0.5);  // clamped up to min, then scaled
  EXPECT_DOUBLE_EQ(size({0.4, 0}), 0.4 * 0.5);
  EXPECT_DOUBLE_EQ(size({0.9, 0}), 0.6 * 0.5);  // clamped down to max, then scaled
  SizeOverrides more;
  more.gradation = 0.0;
  more.factor = 2.0;  // --size-factor multiplies Mesh.MeshSizeFactor
  EXPECT_DOUBLE_EQ(SizeField::from_model(doc.model, more)({0.4, 0}), 0.4);
}

// The batch operator() gives operator()'s values bit for bit (the MathEval background evaluated a
// block per instruction), and throws the same error at the first point without a valid size.
TEST(SizeField, BatchValuesAreThePointValues) {
  auto model_with = [](const std::string& field) {
    return read_geo_string(R"(
Point(1) = {-1, -1, 0, 0.3}; Point(2) = {2, -1, 0, 0.3}; Point(3) = {2, 2, 0, 0.3}; Point(4) = {-1, 2, 0, 0.3};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
)" + field, "batch.geo").model;
  };
  const std::string f5 =
      "Field[1] = MathEval; Field[1].F = \"0.03*(step(0.5-x)*(0.2*sqrt((x+0.05)^2+y^2)+0.02) + "
      "(1-step(0.5-x))*(0.2*sqrt((x-1.05)^2+(y-0.3)^2)+0.1))\"; Background Field = 1;\n"
      "Mesh.MeshSizeMin = 0.004; Mesh.MeshSizeFactor = 0.9;";
  // A MathEval that reads another field (evaluated point by point) and a Min of two fields.
  const std::string nested =
      "Field[1] = MathEval; Field[1].F = \"0.05 + 0.1*x*x\";\n"
      "Field[2] = MathEval; Field[2].F = \"F1 * (1 + y*y)\";\n"
      "Field[3] = Min; Field[3].FieldsList = {1, 2}; Background Field = 3;";
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> coordinate(-1.0, 2.0);
  std::vector<Vec2> points(1000);
  for (Vec2& p : points) p = {coordinate(random), coordinate(random)};
  points[7] = {0.5, 0.15};  // on the step
  for (const std::string& field : {f5, nested, std::string()}) {
    for (double gradation : {0.0, 0.3}) {
      SizeOverrides o;
      o.gradation = gradation;
      SizeField size = SizeField::from_model(model_with(field), o);
      for (std::size_t n : {0u, 1u, 31u, 257u, 1000u}) {
        std::vector<double> out(n, -1.0);
        size(points.data(), n, out.data());
        for (std::size_t i = 0; i < n; ++i) {
          ASSERT_EQ(out[i], size(points[i])) << field << ", gradation " << gradation << ", point " << i << " of " << n;
        }
      }
    }
  }
  // A size that is negative for x > 1: the batch throws at the first such point, as one by one.
  SizeOverrides o;
  o.gradation = 0.0;
  SizeField bad = SizeField::from_model(model_with("Field[1] = MathEval; Field[1].F = \"1 - x\"; Background Field = 1;"), o);
  std::vector<Vec2> row = {{0.0, 0.0}, {0.5, 0.0}, {1.5, 0.25}, {1.7, 0.0}};
  std::string one_by_one;
  try {
    for (Vec2 p : row) (void)bad(p);
  } catch (const InvalidSizeField& e) {
    one_by_one = e.what();
  }
  ASSERT_NE(one_by_one, "");
  EXPECT_NE(one_by_one.find("1.5"), std::string::npos) << one_by_one;
  std::vector<double> out(row.size());
  try {
    bad(row.data(), row.size(), out.data());
    ADD_FAILURE() << "no error";
  } catch (const InvalidSizeField& e) {
    EXPECT_EQ(std::string(e.what()), one_by_one);
  }
  // A field that throws at a later point than the first bad size: still the first point's error.
  SizeOverrides throwing;
  throwing.gradation = 0.0;
  throwing.field = make_function_field([](Vec2 p) {
    if (p.x > 1.6) throw InvalidSizeField("the field cannot be evaluated there");
    return 1.0 - p.x;
  });
  SizeField late = SizeField::from_model(model_with(""), throwing);
  std::string late_one_by_one;
  try {
    for (Vec2 p : row) (void)late(p);
  } catch (const InvalidSizeField& e) {
    late_one_by_one = e.what();
  }
  EXPECT_NE(late_one_by_one.find("-0.5"), std::string::npos) << late_one_by_one;  // the size at x = 1.5
  try {
    late(row.data(), row.size(), out.data());
    ADD_FAILURE() << "no error";
  } catch (const InvalidSizeField& e) {
    EXPECT_EQ(std::string(e.what()), late_one_by_one);
  }
  // at_or_nan gives NaN at both points, the values elsewhere.
  late.at_or_nan(row.data(), nullptr, row.size(), out.data());
  for (std::size_t i = 0; i < row.size(); ++i) {
    double single = late.at_or_nan(row[i]);
    EXPECT_TRUE(out[i] == single || (std::isnan(out[i]) && std::isnan(single))) << i;
  }
  EXPECT_TRUE(std::isnan(out[2]) && std::isnan(out[3]));
  EXPECT_EQ(out[1], 0.5);
}

TEST(SizeField, PointSizesAlongCurvesAndFieldMinimum) {
  GeoDocument doc = read_geo_string(R"(
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.3};
Line(1) = {1, 2};
)");
  SizeField size = SizeField::from_model(doc.model);
  const Curve& line = doc.model.curve(1);
  EXPECT_DOUBLE_EQ(size.on_curve(line, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(size.on_curve(line, 0.5), 0.2);  // linear in the parameter
  EXPECT_DOUBLE_EQ(size.on_curve(line, 1.0), 0.3);
  // With a background field too, the smaller of the two (Gmsh takes the minimum of the sources).
  SizeOverrides field;
  field.field = std::shared_ptr<const Field>(make_math_eval_field("0.15"));
  // An explicit size replaces the whole specification (point sizes included).
  EXPECT_DOUBLE_EQ(SizeField::from_model(doc.model, field).on_curve(line, 0.0), 0.15);
  Model with_field = doc.model;
  FieldSpec spec;
  spec.id = 1;
  spec.type = "MathEval";
  spec.options["F"] = FieldOption{std::string("0.15"), {}};
  with_field.set_field(spec);
  with_field.background_field = 1;
  SizeField both = SizeField::from_model(with_field);
  EXPECT_DOUBLE_EQ(both.on_curve(line, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(both.on_curve(line, 1.0), 0.15);
}

TEST(SizeField, BadValuesNameThePoint) {
  for (const char* expression : {"x - 0.5", "0", "sqrt(x - 0.5)", "1 / (x - 0.25)"}) {
    SizeOverrides o;
    o.expression = expression;
    SizeField size = SizeField::from_model(Model{}, o);
    double x = std::string(expression) == "1 / (x - 0.25)" ? 0.25 : 0.25;
    try {
      (void)size({x, 0.125});
      FAIL() << expression;
    } catch (const InvalidSizeField& e) {
      std::string what = e.what();
      EXPECT_NE(what.find("at (0.25, 0.125)"), std::string::npos) << what;
      EXPECT_NE(what.find("must be positive and finite"), std::string::npos) << what;
    }
    EXPECT_TRUE(std::isnan(size.at_or_nan({x, 0.125}))) << expression;
  }
}

TEST(SizeField, UnknownFieldTypeAndMissingOptions) {
  Model model;
  FieldSpec spec;
  spec.id = 4;
  spec.type = "NoSuchField";
  spec.where = SourceLocation{"f.geo", 3, 1};
  model.set_field(spec);
  model.background_field = 4;
  EXPECT_THROW(SizeField::from_model(model), InvalidSizeField);
  model.fields.clear();
  spec.type = "MathEval";
  model.set_field(spec);
  try {
    SizeField::from_model(model);
    FAIL();
  } catch (const InvalidSizeField& e) {
    EXPECT_NE(std::string(e.what()).find("has no F option"), std::string::npos) << e.what();
  }
  model.background_field = 9;
  EXPECT_THROW(SizeField::from_model(model), InvalidSizeField);
}

TEST(SizeField, FallbackIsTheModelSize) {
  GeoDocument doc = read_geo_string(R"(
Point(1) = {0, 0, 0}; Point(2) = {3, 0, 0}; Point(3) = {3, 4, 0};
Line(1) = {1, 2}; Line(2) = {2, 3};
)");
  SizeField size = SizeField::from_model(doc.model);
  EXPECT_DOUBLE_EQ(size({1, 1}), 5.0);  // no source: the bounding-box diagonal, as Gmsh
}

TEST(MeshField, InterpolatesLinearlyAndClampsOutside) {
  std::vector<Vec2> points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<std::array<std::uint32_t, 3>> triangles = {{0, 1, 2}, {0, 2, 3}};
  auto field = make_mesh_field(points, triangles, {1, 2, 3, 2}, "test");
  EXPECT_DOUBLE_EQ(field->value({0, 0}), 1);
  EXPECT_DOUBLE_EQ(field->value({0.5, 0.5}), 2);
  EXPECT_NEAR(field->value({0.75, 0.25}), 2.0, 1e-15);  // 1 + x + y
  EXPECT_NEAR(field->value({0.2, 0.7}), 1.9, 1e-15);
  EXPECT_NEAR(field->value({2, 0.5}), field->value({1, 0.5}), 1e-15);  // nearest triangle outside
}

}  // namespace
}  // namespace frontmesh
