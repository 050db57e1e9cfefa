// Gmsh's MathEval field on CompiledExpression (sizing/expression.h: the syntax, the compiler and
// how its values compare with muparser's). See sizing.h for the accepted syntax.
#include <algorithm>
#include <array>
#include <vector>

#include <fmt/format.h>

#include "frontmesh/fields.h"
#include "frontmesh/sizing.h"
#include "sizing/expression.h"

namespace frontmesh {

namespace {

// The expression's variables, in the order value() passes them: x, y, z, then the other fields.
std::vector<std::string> variable_names(const std::vector<NamedField>& inputs) {
  std::vector<std::string> names = {"x", "y", "z"};
  for (const NamedField& input : inputs) names.push_back(input.name);
  return names;
}

// The field keeps no evaluation state: value() reads the compiled program and writes only to its
// own stack, so one MathEvalField may be evaluated from several threads at once, provided its
// input fields (Gmsh's F<n>) may be too.
class MathEvalField final : public Field {
 public:
  MathEvalField(std::string expression, int id, SourceLocation where, std::vector<NamedField> inputs = {})
      : expression_(std::move(expression)), id_(id), where_(std::move(where)), inputs_(std::move(inputs)),
        compiled_(compile()) {}
  MathEvalField(const MathEvalField& other)
      : Field(), expression_(other.expression_), id_(other.id_), where_(other.where_), compiled_(other.compiled_) {
    for (const NamedField& input : other.inputs_) inputs_.push_back({input.name, input.field->clone()});
  }

  double value(Vec2 p) const override {
    constexpr std::size_t kInline = 16;
    const std::size_t count = 3 + inputs_.size();
    if (count <= kInline) {
      std::array<double, kInline> values;
      return evaluate_at(p, values.data());
    }
    std::vector<double> values(count);
    return evaluate_at(p, values.data());
  }

  // Without input fields: CompiledExpression::evaluate_many on the points' coordinates, in
  // blocks (its values are evaluate()'s, bit for bit). With them: point by point, so that an
  // input field's error comes at the same point as from value().
  void values(const Vec2* p, std::size_t n, double* out) const override {
    if (!inputs_.empty()) {
      Field::values(p, n, out);
      return;
    }
    constexpr std::size_t kPoints = 256;
    std::array<double, kPoints> xs, ys, zs;
    zs.fill(0.0);
    const double* columns[3] = {xs.data(), ys.data(), zs.data()};
    for (std::size_t first = 0; first < n; first += kPoints) {
      const std::size_t count = std::min(kPoints, n - first);
      for (std::size_t i = 0; i < count; ++i) {
        xs[i] = p[first + i].x;
        ys[i] = p[first + i].y;
      }
      compiled_.evaluate_many(columns, count, out + first);
    }
  }

  std::unique_ptr<Field> clone() const override { return std::make_unique<MathEvalField>(*this); }

  std::string describe() const override {
    return id_ > 0 ? fmt::format("field {} (MathEval \"{}\")", id_, expression_)
                   : fmt::format("size expression \"{}\"", expression_);
  }

 private:
  // Compiled at construction, so that syntax errors surface before meshing starts.
  CompiledExpression compile() const {
    try {
      return CompiledExpression::compile(expression_, variable_names(inputs_), kMathEvalOptions);
    } catch (const InvalidSizeField& e) {
      throw InvalidSizeField(fmt::format("{}: {}",
                                         id_ > 0 ? fmt::format("field {} (MathEval)", id_) : std::string("size expression"),
                                         e.message()),
                             where_);
    }
  }

  double evaluate_at(Vec2 p, double* values) const {
    values[0] = p.x;
    values[1] = p.y;
    values[2] = 0.0;
    // The other fields (Gmsh's F1, F2, ...) first: they may throw with their own message.
    for (std::size_t k = 0; k < inputs_.size(); ++k) values[3 + k] = inputs_[k].field->value(p);
    return compiled_.evaluate(values);
  }

  // muparser's powers: the values MathEvalField gave when it ran on muparser (bit for bit on the
  // shared NACA cases, hence the same meshes); about 18 ns per evaluation more than Powers::Fast
  // on them (docs/benchmarks.md, "Size expressions").
  static constexpr ExpressionOptions kMathEvalOptions{.powers = ExpressionOptions::Powers::Muparser};

  std::string expression_;
  int id_;
  SourceLocation where_;
  std::vector<NamedField> inputs_;  // fields used as variables (F<n>)
  CompiledExpression compiled_;
};

}  // namespace

std::unique_ptr<Field> make_math_eval_field(const std::string& expression, int id, SourceLocation where) {
  return std::make_unique<MathEvalField>(expression, id, std::move(where));
}

std::unique_ptr<Field> make_math_eval_field(const std::string& expression, std::vector<NamedField> inputs, int id,
                                            SourceLocation where) {
  for (const NamedField& input : inputs) FRONTMESH_ASSERT(input.field != nullptr);
  return std::make_unique<MathEvalField>(expression, id, std::move(where), std::move(inputs));
}

}  // namespace frontmesh
