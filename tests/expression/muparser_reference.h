// The reference for CompiledExpression: muparser 2.3.3 set up as src/sizing/math_eval.cpp sets it
// up (the same functions, capitalised aliases, constants and % operator), over x, y, z.
//
// `optimizer` selects muparser's bytecode optimizer: on (what MathEvalField uses) it folds and
// reassociates (2*(3*x+1) becomes 6*x+2, -0*x becomes +0), so only agreement to a few ulps can be
// asked; off, muparser evaluates the expression as written and CompiledExpression with
// fast_powers = false must agree bit for bit (min and max: see min_of). `std_builtins` redefines muparser's own asinh,
// acosh, atanh and log2 (log formulas) as the std:: functions CompiledExpression uses on purpose.
//
// Also the constants and the bit-for-bit comparison that every expression test uses.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <muParser.h>

#include "frontmesh/sizing.h"
#include "sizing/expression.h"

namespace expression_test {

class MuparserReference {
 public:
  explicit MuparserReference(const std::string& expression, bool optimizer = true,
                             bool std_builtins = true) {
    parser_.EnableOptimizer(optimizer);
    define(parser_, std_builtins);
    parser_.DefineVar("x", &x_);
    parser_.DefineVar("y", &y_);
    parser_.DefineVar("z", &z_);
    parser_.SetExpr(expression);
    parser_.Eval();  // compiles; throws mu::ParserError on a syntax error
  }
  MuparserReference(const MuparserReference&) = delete;
  MuparserReference& operator=(const MuparserReference&) = delete;

  double eval(double x, double y = 0.0, double z = 0.0) {
    x_ = x;
    y_ = y;
    z_ = z;
    return parser_.Eval();
  }

 private:
  static double sign(double v) { return v >= 0.0 ? 1.0 : -1.0; }
  static double step(double v) { return v >= 0.0 ? 1.0 : 0.0; }
  // math_eval.cpp folds std::fmin/std::fmax over the arguments. Those leave the sign of a zero
  // result open (g++ even swaps their operands), so the reference spells out the choice
  // CompiledExpression makes: NaN skipped, min(0, -0) = -0, max(0, -0) = +0.
  static double min2(double a, double b) {
    if (a == b) return std::signbit(a) ? a : b;
    return std::isnan(a) ? b : std::isnan(b) ? a : a < b ? a : b;
  }
  static double max2(double a, double b) {
    if (a == b) return std::signbit(a) ? b : a;
    return std::isnan(a) ? b : std::isnan(b) ? a : a > b ? a : b;
  }
  static double min_of(const double* v, int n) {
    double m = v[0];
    for (int i = 1; i < n; ++i) m = min2(m, v[i]);
    return m;
  }
  static double max_of(const double* v, int n) {
    double m = v[0];
    for (int i = 1; i < n; ++i) m = max2(m, v[i]);
    return m;
  }

  static void define(mu::Parser& p, bool std_builtins) {
    struct Unary {
      const char* name;
      double (*f)(double);
    };
    const Unary unary[] = {{"sqrt", [](double v) { return std::sqrt(v); }},
                           {"abs", [](double v) { return std::fabs(v); }},
                           {"fabs", [](double v) { return std::fabs(v); }},
                           {"exp", [](double v) { return std::exp(v); }},
                           {"log", [](double v) { return std::log(v); }},
                           {"log10", [](double v) { return std::log10(v); }},
                           {"sin", [](double v) { return std::sin(v); }},
                           {"cos", [](double v) { return std::cos(v); }},
                           {"tan", [](double v) { return std::tan(v); }},
                           {"asin", [](double v) { return std::asin(v); }},
                           {"acos", [](double v) { return std::acos(v); }},
                           {"atan", [](double v) { return std::atan(v); }},
                           {"sinh", [](double v) { return std::sinh(v); }},
                           {"cosh", [](double v) { return std::cosh(v); }},
                           {"tanh", [](double v) { return std::tanh(v); }},
                           {"floor", [](double v) { return std::floor(v); }},
                           {"ceil", [](double v) { return std::ceil(v); }},
                           {"round", [](double v) { return std::round(v); }},
                           {"sign", sign},
                           {"step", step}};
    for (const Unary& u : unary) {
      p.DefineFun(u.name, u.f);
      std::string capital = u.name;
      capital[0] = static_cast<char>(capital[0] - 'a' + 'A');
      p.DefineFun(capital, u.f);
    }
    p.DefineFun("ArcSin", unary[9].f);
    p.DefineFun("ArcCos", unary[10].f);
    p.DefineFun("ArcTan", unary[11].f);
    double (*fmod2)(double, double) = [](double a, double b) { return std::fmod(a, b); };
    double (*hypot2)(double, double) = [](double a, double b) { return std::hypot(a, b); };
    double (*atan22)(double, double) = [](double a, double b) { return std::atan2(a, b); };
    double (*pow2)(double, double) = [](double a, double b) { return std::pow(a, b); };
    for (const char* n : {"fmod", "Fmod", "Modulo"}) p.DefineFun(n, fmod2);
    for (const char* n : {"hypot", "Hypot"}) p.DefineFun(n, hypot2);
    for (const char* n : {"atan2", "Atan2", "ArcTan2"}) p.DefineFun(n, atan22);
    for (const char* n : {"pow", "Pow"}) p.DefineFun(n, pow2);
    for (const char* n : {"min", "Min"}) p.DefineFun(n, min_of);
    for (const char* n : {"max", "Max"}) p.DefineFun(n, max_of);
    p.DefineOprt("%", fmod2, mu::prMUL_DIV, mu::oaLEFT);
    p.DefineConst("pi", std::numbers::pi);
    p.DefineConst("Pi", std::numbers::pi);
    if (std_builtins) {
      p.DefineFun("asinh", +[](double v) { return std::asinh(v); });
      p.DefineFun("acosh", +[](double v) { return std::acosh(v); });
      p.DefineFun("atanh", +[](double v) { return std::atanh(v); });
      p.DefineFun("log2", +[](double v) { return std::log2(v); });
    }
  }

  mu::Parser parser_;
  double x_ = 0.0, y_ = 0.0, z_ = 0.0;
};

inline const std::vector<std::string> kXyz = {"x", "y", "z"};
using Powers = frontmesh::ExpressionOptions::Powers;
inline const frontmesh::ExpressionOptions kExact{.powers = Powers::Exact};
inline const frontmesh::ExpressionOptions kMuparser{.powers = Powers::Muparser};
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Same value: bit for bit, or both NaN (muparser and we may give NaNs of different signs).
inline bool same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace expression_test
