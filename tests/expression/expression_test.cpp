// CompiledExpression: semantics against muparser set up as math_eval.cpp (every function and
// operator, precedence, NaN and infinities), the three power modes against std::pow and muparser's
// optimizer, the shape of
// the compiled code, the error messages, evaluate_many and threads.
#include "sizing/expression.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "frontmesh/core.h"
#include "frontmesh/sizing.h"
#include "muparser_reference.h"

namespace frontmesh {
namespace {

using expression_test::kExact;
using expression_test::kInf;
using expression_test::kMuparser;
using expression_test::kNan;
using expression_test::kXyz;
using expression_test::MuparserReference;
using expression_test::Powers;
using expression_test::same;

// Distance in units in the last place between two finite doubles of the same sign.
std::uint64_t ulps(double a, double b) {
  if (same(a, b)) return 0;
  if (!std::isfinite(a) || !std::isfinite(b) || std::signbit(a) != std::signbit(b))
    return std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t p = std::bit_cast<std::uint64_t>(std::fabs(a));
  const std::uint64_t q = std::bit_cast<std::uint64_t>(std::fabs(b));
  return p > q ? p - q : q - p;
}

std::string fmt_double(double v) { return fmt::format("{}", v); }

// libm at run time (g++ folds calls on constants with correctly rounded arithmetic, which may
// differ from glibc by an ulp).
double runtime(double (*f)(double), double v) {
  double (*volatile call)(double) = f;
  return call(v);
}
double runtime_pow(double a, double b) {
  double (*volatile call)(double, double) = static_cast<double (*)(double, double)>(std::pow);
  return call(a, b);
}

double eval(const std::string& text, double x = 0.0, double y = 0.0, double z = 0.0,
            ExpressionOptions options = {}) {
  const CompiledExpression e = CompiledExpression::compile(text, kXyz, options);
  const double v[3] = {x, y, z};
  return e.evaluate(v);
}

std::string message_of(const std::string& text, const std::vector<std::string>& variables = kXyz) {
  try {
    CompiledExpression::compile(text, variables);
  } catch (const InvalidSizeField& e) {
    return e.what();
  }
  return "(no error)";
}

int count_op(const CompiledExpression& e, const std::string& op) {
  const std::string listing = e.disassemble();
  int n = 0;
  for (std::size_t at = listing.find(" " + op + " "); at != std::string::npos;
       at = listing.find(" " + op + " ", at + 1))
    ++n;
  return n;
}

const std::vector<double>& special_values() {
  static const std::vector<double> values = {0.0,  -0.0,  1.0,   -1.0,   0.5,     -0.5,    2.0,
                                             -2.5, 3.75,  0.7,   -0.3,   1e-3,    123.456, -1e5,
                                             1e300, -1e300, 1e-310, -4e-320, kInf, -kInf, kNan};
  return values;
}

// --- precedence and associativity -------------------------------------------------------------

struct Case {
  const char* text;
  double expected;  // by hand, at x = 0.7, y = -0.3
};

TEST(Expression, PrecedenceAndAssociativityAsMuparser) {
  // The table in expression.h, case by case; muparser must agree with the hand value too.
  const double x = 0.7, y = -0.3;
  const Case cases[] = {
      {"-2^2", -4.0},
      {"2^3^2", 512.0},
      {"0.1*-1", -0.1},
      {"2^-3^2", std::pow(2.0, -9.0)},
      {"2^-2", 0.25},
      {"-2*3^2", -18.0},
      {"-x^2", -(x * x)},
      {"2^-x*3", std::pow(2.0, -x) * 3.0},
      {"2^-x^2", std::pow(2.0, -(x * x))},
      {"(-2)^2", 4.0},
      {"1-2-3", -4.0},
      {"8/4/2", 1.0},
      {"2*7%4", 2.0},
      {"7%4*2", 6.0},
      {"-7%4", -3.0},
      {"7%-4", 3.0},
      {"1+2*3", 7.0},
      {"(1+2)*3", 9.0},
      {"2*3^2", 18.0},
      {"1 < 2 < 3", 1.0},
      {"3 > 2 > 1", 0.0},
      {"1 == 1 < 2", 1.0},
      {"2 < 3 == 1", 1.0},
      {"1 + 1 == 2", 1.0},
      {"1 && 0 || 1", 1.0},
      {"0 || 1 && 0", 0.0},
      {"1 || 0 && 0", 1.0},
      {"x > 0 && y < 0", 1.0},
      {"1 ? 2 : 3 + 4", 2.0},
      {"0 ? 2 : 3 + 4", 7.0},
      {"0 ? 1 : 0 ? 2 : 3", 3.0},
      {"1 ? 0 ? 4 : 5 : 6", 5.0},
      {"1 + 0 ? 2 : 3", 2.0},
      {"1 - 1 ? 2 : 3", 3.0},
      {"0 || 1 ? 5 : 6", 5.0},
      {"1 ? 5 : 0 || 1", 5.0},
      {"-1 ? 2 : 3", 2.0},
      {"-(1 ? 2 : 3)", -2.0},
      {"min(1 ? 2 : 3, 4)", 2.0},
      {"x < 0.5 ? 1 : 2", 2.0},
      {"1 - -2", 3.0},
      {"2--2", 4.0},
      {"x<-y", 0.0},
      {"x*+y", x * y},
      {"2^+3", 8.0},
      {"-x*-y", -x * -y},
      {"sin(x)^2 + cos(x)^2", std::sin(x) * std::sin(x) + std::cos(x) * std::cos(x)},
      {"-sin(x)^2", -(std::sin(x) * std::sin(x))},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    MuparserReference reference(c.text);
    EXPECT_DOUBLE_EQ(reference.eval(x, y), c.expected);
    EXPECT_DOUBLE_EQ(eval(c.text, x, y), c.expected);
    EXPECT_TRUE(same(eval(c.text, x, y, 0.0, kExact),
                     MuparserReference(c.text, false).eval(x, y)));
  }
}

TEST(Expression, RepeatedSignsAreAnExtension) {
  // muparser rejects "--2"; we read it as -(-2).
  EXPECT_EQ(eval("--2"), 2.0);
  EXPECT_EQ(eval("-+-x", 3.0), 3.0);
  EXPECT_EQ(eval("2 - - - 2"), 0.0);
}

// --- functions and operators ------------------------------------------------------------------

struct Function {
  const char* name;
  int arguments;  // -1: one to four
};

// Every name math_eval.cpp defines, and muparser's own built-ins it keeps.
const Function kFunctions[] = {
    {"sqrt", 1},  {"Sqrt", 1},   {"abs", 1},    {"Abs", 1},     {"fabs", 1},    {"Fabs", 1},
    {"exp", 1},   {"Exp", 1},    {"log", 1},    {"Log", 1},     {"ln", 1},      {"log10", 1},
    {"Log10", 1}, {"sin", 1},    {"Sin", 1},    {"cos", 1},     {"Cos", 1},     {"tan", 1},
    {"Tan", 1},   {"asin", 1},   {"Asin", 1},   {"ArcSin", 1},  {"acos", 1},    {"Acos", 1},
    {"ArcCos", 1}, {"atan", 1},  {"Atan", 1},   {"ArcTan", 1},  {"sinh", 1},    {"Sinh", 1},
    {"cosh", 1},  {"Cosh", 1},   {"tanh", 1},   {"Tanh", 1},    {"floor", 1},   {"Floor", 1},
    {"ceil", 1},  {"Ceil", 1},   {"round", 1},  {"Round", 1},   {"sign", 1},    {"Sign", 1},
    {"step", 1},  {"Step", 1},   {"rint", 1},   {"asinh", 1},   {"acosh", 1},   {"atanh", 1},
    {"log2", 1},  {"fmod", 2},   {"Fmod", 2},   {"Modulo", 2},  {"hypot", 2},   {"Hypot", 2},
    {"atan2", 2}, {"Atan2", 2},  {"ArcTan2", 2}, {"pow", 2},    {"Pow", 2},     {"min", -1},
    {"Min", -1},  {"max", -1},   {"Max", -1},   {"sum", -1},    {"avg", -1},
};

TEST(Expression, EveryFunctionMatchesMuparser) {
  const std::vector<double>& values = special_values();
  int checked = 0;
  for (const Function& f : kFunctions) {
    SCOPED_TRACE(f.name);
    std::vector<std::string> calls;
    const std::string name = f.name;
    if (f.arguments == 1) calls = {name + "(x)"};
    if (f.arguments == 2) calls = {name + "(x, y)"};
    if (f.arguments == -1) calls = {name + "(x)", name + "(x, y)", name + "(x, y, z)", name + "(z, y, x, y)"};
    for (const std::string& call : calls) {
      SCOPED_TRACE(call);
      MuparserReference exact(call, false);
      MuparserReference optimized(call, true);
      const CompiledExpression ours = CompiledExpression::compile(call, kXyz);
      for (double x : values)
        for (double y : values) {
          const double z = x - y;
          const double v[3] = {x, y, z};
          const double got = ours.evaluate(v);
          const double want = exact.eval(x, y, z);
          ASSERT_TRUE(same(got, want)) << call << " at " << x << ", " << y << ": " << got << " vs " << want;
          ASSERT_TRUE(same(got, optimized.eval(x, y, z))) << call << " at " << x << ", " << y;
          ++checked;
        }
    }
  }
  EXPECT_GT(checked, 30000);
}

TEST(Expression, FoldedFunctionsMatchEvaluatedOnes) {
  // Constant arguments are folded at compile time. The folded value must be the evaluated one
  // (which EveryFunctionMatchesMuparser checks against muparser): a fold that took another
  // function, or the arguments in another order or number, fails here.
  for (const Function& f : kFunctions) {
    for (double x : {0.3, -0.7, 2.5, 100.0})
      for (double y : {0.4, -1.5}) {
        std::vector<std::pair<std::string, std::string>> forms;  // (folded arguments, variable ones)
        if (f.arguments == 1) forms = {{fmt_double(x), "x"}};
        if (f.arguments == 2) forms = {{fmt_double(x) + "," + fmt_double(y), "x,y"}};
        if (f.arguments == -1) {
          forms = {{fmt_double(x), "x"},
                   {fmt_double(x) + "," + fmt_double(y), "x,y"},
                   {fmt_double(y) + ",2.5," + fmt_double(x), "y,2.5,x"},
                   {fmt_double(x) + "," + fmt_double(y) + ",-3," + fmt_double(x), "x,y,-3,x"}};
        }
        for (const auto& [constant, variable] : forms) {
          const std::string folded = std::string(f.name) + "(" + constant + ")";
          const CompiledExpression e = CompiledExpression::compile(folded, kXyz);
          ASSERT_TRUE(e.is_constant()) << folded;
          EXPECT_TRUE(same(e.constant_value(), eval(std::string(f.name) + "(" + variable + ")", x, y))) << folded;
        }
      }
  }
}

TEST(Expression, EveryOperatorMatchesMuparser) {
  const char* operators[] = {"+", "-", "*", "/", "^", "%", "<", ">", "<=", ">=", "==", "!=", "&&", "||"};
  const std::vector<double>& values = special_values();
  for (const char* op : operators) {
    const std::string text = std::string("x ") + op + " y";
    SCOPED_TRACE(text);
    MuparserReference exact(text, false);
    const CompiledExpression ours = CompiledExpression::compile(text, kXyz, kExact);
    for (double x : values)
      for (double y : values) {
        const double v[3] = {x, y, 0.0};
        ASSERT_TRUE(same(ours.evaluate(v), exact.eval(x, y))) << text << " at " << x << ", " << y;
      }
  }
  // Prefix minus and the ternary on the same values.
  MuparserReference negate("-x", false), choose("x ? y : -y", false);
  const CompiledExpression ours_negate = CompiledExpression::compile("-x", kXyz);
  const CompiledExpression ours_choose = CompiledExpression::compile("x ? y : -y", kXyz);
  for (double x : values)
    for (double y : values) {
      const double v[3] = {x, y, 0.0};
      EXPECT_TRUE(same(ours_negate.evaluate(v), negate.eval(x, y)));
      EXPECT_TRUE(same(ours_choose.evaluate(v), choose.eval(x, y))) << x << " ? " << y;
    }
}

TEST(Expression, GmshFunctionDefinitions) {
  EXPECT_EQ(eval("sign(0)"), 1.0);
  EXPECT_EQ(eval("sign(-0)"), 1.0);
  EXPECT_EQ(eval("sign(-1e-300)"), -1.0);
  EXPECT_EQ(eval("sign(x)", kNan), -1.0);
  EXPECT_EQ(eval("step(0)"), 1.0);
  EXPECT_EQ(eval("step(-0)"), 1.0);
  EXPECT_EQ(eval("step(-1e-300)"), 0.0);
  EXPECT_EQ(eval("step(x)", kNan), 0.0);
  EXPECT_EQ(eval("min(3, 1, 2)"), 1.0);
  EXPECT_EQ(eval("max(3, 1, 2, 5, 4)"), 5.0);
  EXPECT_EQ(eval("min(x, 2)", kNan), 2.0);  // NaN arguments are skipped
  EXPECT_EQ(eval("max(2, x, 1)", kNan), 2.0);
  EXPECT_TRUE(std::isnan(eval("min(x, x)", kNan)));
  for (const char* zeros : {"min(0, -0)", "min(-0, 0)", "min(x, 0)", "min(0, x)", "min(0, x, 0)"}) {
    EXPECT_TRUE(std::signbit(eval(zeros, -0.0))) << zeros;
    EXPECT_TRUE(std::signbit(eval(zeros, -0.0, 0.0, 0.0, kExact))) << zeros;
  }
  for (const char* zeros : {"max(0, -0)", "max(-0, 0)", "max(x, 0)", "max(0, x)", "max(-0, x, 0)"})
    EXPECT_FALSE(std::signbit(eval(zeros, -0.0))) << zeros;
  EXPECT_TRUE(std::signbit(eval("max(x, -0)", -0.0)));
  EXPECT_EQ(eval("7 % 3"), 1.0);
  EXPECT_EQ(eval("-7 % 3"), -1.0);  // fmod keeps the dividend's sign
  EXPECT_EQ(eval("rint(2.5)"), 3.0);  // muparser's rint is floor(t + 0.5)
  EXPECT_EQ(eval("rint(-2.5)"), -2.0);
  EXPECT_EQ(eval("round(-2.5)"), -3.0);
  EXPECT_EQ(eval("sum(1, 2, 3)"), 6.0);
  EXPECT_EQ(eval("avg(1, 2, 6)"), 3.0);
  EXPECT_FALSE(std::signbit(eval("sum(-0)")));  // the sum starts from +0, as muparser's
  EXPECT_EQ(eval("pi"), std::numbers::pi);
  EXPECT_EQ(eval("Pi"), std::numbers::pi);
  EXPECT_EQ(eval("_pi"), std::numbers::pi);
  EXPECT_EQ(eval("_e"), std::numbers::e);
  EXPECT_EQ(eval("ln(_e)"), 1.0);
}

TEST(Expression, DeliberateDifferencesFromMuparserBuiltins) {
  // muparser 2.3.3 computes asinh as log(v + sqrt(v*v + 1)): -inf at -1e9. We use std::asinh.
  MuparserReference muparser_asinh("asinh(x)", true, /*std_builtins=*/false);
  EXPECT_EQ(muparser_asinh.eval(-1e9), -kInf);
  using F = double (*)(double);
  EXPECT_EQ(eval("asinh(x)", -1e9), runtime(static_cast<F>(std::asinh), -1e9));
  EXPECT_EQ(eval("acosh(x)", 3.0), runtime(static_cast<F>(std::acosh), 3.0));
  EXPECT_EQ(eval("atanh(x)", 0.3), runtime(static_cast<F>(std::atanh), 0.3));
  EXPECT_EQ(eval("log2(x)", 3.0), runtime(static_cast<F>(std::log2), 3.0));
  MuparserReference muparser_log2("log2(x)", true, false);
  EXPECT_NE(muparser_log2.eval(3.0), eval("log2(x)", 3.0));  // log(3)/log(2) is one ulp off
  // muparser's _pi is 3.141592653589.
  EXPECT_EQ(MuparserReference("_pi", true, false).eval(0.0), 3.141592653589);
}

// --- NaN and infinities -----------------------------------------------------------------------

TEST(Expression, NanAndInfinityPropagateAsInMuparser) {
  const char* texts[] = {
      "0/0",          "1/0",           "-1/0",          "x/0",            "sqrt(-1)",
      "log(0)",       "log(-1)",       "x - x",         "(1/0) - (1/0)",  "(1/0) * 0",
      "(0/0) && 1",   "(0/0) || 0",    "(0/0) ? 1 : 2", "(0/0) < 1",      "(0/0) != (0/0)",
      "(0/0) == (0/0)", "x ? 1 : 2",   "x && y",        "x || y",         "min(0/0, x)",
      "max(x, 0/0)",  "step(x)",       "sign(x)",       "x^0",            "1^x",
      "x^0.5",        "x^2",           "x^-1",          "(1/0)^0.5",      "(-1/0)^0.5",
      "(-0)^0.5",     "1/(-0)",        "1/(-0)^0.5",    "1/(x*-0)",       "exp(1000)",
      "exp(-1000)",   "hypot(x, 0/0)", "atan2(x, y)",   "fmod(x, 0)",     "fmod(1/0, 2)",
      "x*y*(0/0)",    "step(x-y)",     "x < y ? x : y", "x^y",            "floor(x)",
  };
  const double points[][2] = {{0.0, 0.0}, {-0.0, 1.0}, {kNan, 1.0}, {1.0, kNan}, {kInf, -kInf},
                              {-kInf, 0.0}, {2.0, 3.0}, {-2.0, 0.5}};
  for (const char* text : texts) {
    SCOPED_TRACE(text);
    MuparserReference exact(text, false);
    MuparserReference optimized(text, true);
    for (const Powers powers : {Powers::Exact, Powers::Muparser, Powers::Fast}) {
      const CompiledExpression ours = CompiledExpression::compile(text, kXyz, {.powers = powers});
      for (const auto& p : points) {
        const double v[3] = {p[0], p[1], 0.0};
        const double got = ours.evaluate(v);
        EXPECT_TRUE(same(got, exact.eval(p[0], p[1]))) << "at " << p[0] << ", " << p[1] << ": " << got;
        // muparser's optimizer may lose the sign of a zero (x*-0 becomes x*-0 + 0), hence the
        // sign of an infinity made from it: compare the kinds of value only.
        const double reference = optimized.eval(p[0], p[1]);
        EXPECT_EQ(std::isnan(got), std::isnan(reference)) << "at " << p[0] << ", " << p[1];
        EXPECT_EQ(std::isinf(got), std::isinf(reference)) << "at " << p[0] << ", " << p[1];
      }
    }
  }
}

// --- power fast paths -------------------------------------------------------------------------

TEST(Expression, PowerFastPathsAgreeWithPow) {
  // a^n rewritten as products differs from std::pow by a few ulps at most; a^0.5 as sqrt must
  // keep pow's -0 and -inf cases. Checked on 200k values of a spread over many binades.
  struct Power {
    const char* text;
    double exponent;
    std::uint64_t max_ulps;
  };
  const Power powers[] = {{"x^2", 2, 1}, {"x^3", 3, 2}, {"x^4", 4, 3}, {"x^-1", -1, 1},
                          {"x^-2", -2, 2}, {"x^0.5", 0.5, 1}, {"x^0", 0, 0}, {"x^1", 1, 0}};
  std::mt19937_64 random(20240611);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> binade(-60, 60);
  std::vector<double> values = special_values();
  for (int i = 0; i < 200000; ++i)
    values.push_back((i % 2 ? -1.0 : 1.0) * std::ldexp(mantissa(random), binade(random)));
  for (const Power& p : powers) {
    SCOPED_TRACE(p.text);
    const CompiledExpression e = CompiledExpression::compile(p.text, kXyz);
    EXPECT_EQ(count_op(e, "Pow"), 0) << e.disassemble();
    std::uint64_t worst = 0;
    int differing = 0;
    for (double a : values) {
      const double v[3] = {a, 0.0, 0.0};
      const double got = e.evaluate(v);
      const double want = runtime_pow(a, p.exponent);
      const std::uint64_t d = ulps(got, want);
      worst = std::max(worst, d);
      differing += d != 0;
      if (!std::isfinite(a) || a == 0.0) {
        EXPECT_TRUE(same(got, want)) << "at " << a;
      }
    }
    EXPECT_LE(worst, p.max_ulps);
    std::printf("[ powers   ] %-6s differs from std::pow at %d of %zu values, by at most %llu ulp\n",
                p.text, differing, values.size(), static_cast<unsigned long long>(worst));
  }
}

TEST(Expression, ExactPowersGivePowsValues) {
  const CompiledExpression e = CompiledExpression::compile("x^2 + (x+1)^0.5 + y^3", kXyz, kExact);
  EXPECT_EQ(count_op(e, "Pow"), 2) << e.disassemble();
  EXPECT_EQ(count_op(e, "SquarePow"), 1);
  EXPECT_EQ(count_op(e, "SqrtPow"), 0);
  // Exact rewrites stay: pow(x, 0) = 1 and pow(x, 1) = x for every x.
  EXPECT_TRUE(CompiledExpression::compile("x^0 * 3", kXyz, kExact).is_constant());
  EXPECT_EQ(count_op(CompiledExpression::compile("x^1", kXyz, kExact), "Pow"), 0);
}

TEST(Expression, SquarePowIsPowBitForBit) {
  // a^2 without pow where a*a is provably pow's value. glibc's pow(a, 2) differs from a*a on about
  // one value in a thousand: the sample must contain such values, and SquarePow must give pow's.
  const CompiledExpression e = CompiledExpression::compile("x^2", kXyz, kExact);
  ASSERT_EQ(count_op(e, "SquarePow"), 1) << e.disassemble();
  std::mt19937_64 random(99);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> binade(-520, 520);
  std::vector<double> values = special_values();
  for (double edge : {0x1p-400, 0x1p+400, 0x1p-537, 0x1p+511, 0x1p+512, 0x1p-1074, 0x1p-1022})
    for (double v : {edge, std::nextafter(edge, 0.0), std::nextafter(edge, kInf)}) values.push_back(v);
  for (int i = 0; i < 1000000; ++i) {
    const double a = std::ldexp(mantissa(random), i % 4 == 0 ? binade(random) : binade(random) / 40);
    values.push_back(i % 2 ? -a : a);
  }
  int misrounded_by_pow = 0;
  for (double a : values) {
    const double v[3] = {a, 0.0, 0.0};
    const double want = runtime_pow(a, 2.0);
    ASSERT_TRUE(same(e.evaluate(v), want)) << "at " << fmt::format("{:a}", a);
    misrounded_by_pow += std::isfinite(want) && want != a * a;
  }
  std::printf("[ powers   ] pow(a, 2) != a*a at %d of %zu values; SquarePow gave pow's value at all\n",
              misrounded_by_pow, values.size());
  EXPECT_GT(misrounded_by_pow, 0);
}

// SquarePow trusts a*a up to 0.48 of the gap from a tie for 2^-16 <= |a| <= 2^16 (0.45 outside):
// values whose exact square lies between 0.45 of the gap from p = a*a and the tie, found with
// integer arithmetic (a = M 2^k, a^2 = M^2 2^2k exactly in 128 bits), must give pow's value, also
// where pow(a, 2) is not a*a (those must be met: a window trusted too far would miss them).
TEST(Expression, SquarePowIsPowNearTies) {
  __extension__ typedef unsigned __int128 u128;  // g++ and clang; -Wpedantic needs the __extension__
  const CompiledExpression e = CompiledExpression::compile("x^2", kXyz, kExact);
  std::mt19937_64 random(2026);
  std::uniform_int_distribution<std::uint64_t> mantissa(std::uint64_t{1} << 52, (std::uint64_t{1} << 53) - 1);
  std::uniform_int_distribution<int> binade(-16, 15);
  int in_window = 0, beyond = 0, misrounded_by_pow = 0;
  for (int i = 0; i < 2000000 && in_window < 20000; ++i) {
    const std::uint64_t m = mantissa(random);
    const double a = std::ldexp(static_cast<double>(m), binade(random) - 52);
    // m^2 has 105 or 106 bits; p keeps the top 53. The remainder below them, against half the
    // unit of the last kept bit, says how far a^2 is from p in units of the gap (for the ties
    // that matter here, a^2 is not near a power of two: the gap is the same on both sides).
    const u128 square = static_cast<u128>(m) * m;
    const int shift = (square >> 105) != 0 ? 53 : 52;
    const u128 unit = static_cast<u128>(1) << shift;
    const u128 rest = square & (unit - 1);
    const double fraction = static_cast<double>(rest) / static_cast<double>(unit);  // in [0, 1)
    const double from_p = std::min(fraction, 1.0 - fraction);                      // |e| / gap
    if (from_p < 0.45) continue;
    (from_p < 0.48 ? in_window : beyond) += 1;
    const double v[3] = {a, 0.0, 0.0};
    const double want = runtime_pow(a, 2.0);
    misrounded_by_pow += want != a * a;
    ASSERT_TRUE(same(e.evaluate(v), want)) << "at " << fmt::format("{:a}", a);
  }
  EXPECT_GE(in_window, 20000);  // the window SquarePow now answers itself
  EXPECT_GT(beyond, 0);
  EXPECT_GT(misrounded_by_pow, 0);
}

TEST(Expression, MuparserPowersMatchMuparsersOptimizer) {
  // muparser's optimizer multiplies out x^2, x^3, x^4 of a variable and calls pow for any other
  // base: Powers::Muparser gives its values bit for bit.
  const char* texts[] = {"x^2", "x^3", "x^4", "y^2 + x^3 - z^4", "(x+0.05)^2 + y^2", "x^2^2",
                         "sqrt((x-1.05)^2 + (y-0.3)^2)", "(x*y)^2 - (x-y)^3 + (x+y)^4", "x^-1 + y^0.5",
                         "x^0 + y^1"};
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::vector<double> values = special_values();
  for (int i = 0; i < 2000; ++i) values.push_back(coordinate(random));
  for (const char* text : texts) {
    SCOPED_TRACE(text);
    MuparserReference optimized(text, true);
    const CompiledExpression ours = CompiledExpression::compile(text, kXyz, kMuparser);
    EXPECT_EQ(count_op(ours, "Pow") + count_op(ours, "SquarePow") > 0,
              std::string(text).find(")^") != std::string::npos || std::string(text).find("^-") != std::string::npos ||
                  std::string(text).find("^0.5") != std::string::npos)
        << ours.disassemble();
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double x = values[i], y = values[(i * 7 + 3) % values.size()], z = values[(i * 13 + 5) % values.size()];
      const double v[3] = {x, y, z};
      ASSERT_TRUE(same(ours.evaluate(v), optimized.eval(x, y, z))) << "at " << x << ", " << y << ", " << z;
    }
  }
}

// --- compiled code ----------------------------------------------------------------------------

const char* kF5 =
    "step(0.5-x)*step(0.15-y)*(0.2*sqrt((x+0.05)^2+y^2)+0.02) + "
    "step(0.5-x)*(1-step(0.15-y))*(0.2*sqrt((x+0.05)^2+y^2)+0.05) + "
    "(1-step(0.5-x))*step(0.15-y)*(0.2*sqrt((x-1.05)^2+y^2)+0.02) + "
    "(1-step(0.5-x))*(1-step(0.15-y))*(0.2*sqrt((x-1.05)^2+(y-0.3)^2)+0.1)";

TEST(Expression, RepeatedSubexpressionsAreComputedOnce) {
  const CompiledExpression e = CompiledExpression::compile(kF5, kXyz);
  // step(0.5-x) and step(0.15-y) once each; sqrt((x+0.05)^2+y^2) once, so three square roots.
  EXPECT_EQ(count_op(e, "StepSub"), 2) << e.disassemble();
  EXPECT_EQ(count_op(e, "Step"), 0);
  EXPECT_EQ(count_op(e, "Sqrt"), 3);
  EXPECT_EQ(count_op(e, "Pow"), 0);
  EXPECT_LE(e.instruction_count(), 32u) << e.disassemble();
  EXPECT_LE(e.register_count(), 24u);
  EXPECT_TRUE(e.uses_variable(0));
  EXPECT_TRUE(e.uses_variable(1));
  EXPECT_FALSE(e.uses_variable(2));
}

TEST(Expression, ConstantsFold) {
  const CompiledExpression e = CompiledExpression::compile("2*3 + sin(0) - max(1, 4)^2/8", kXyz);
  ASSERT_TRUE(e.is_constant());
  EXPECT_EQ(e.constant_value(), 4.0);
  EXPECT_EQ(e.instruction_count(), 1u);  // Return
  EXPECT_TRUE(CompiledExpression::compile("0 && x", kXyz).is_constant());
  EXPECT_TRUE(CompiledExpression::compile("1 || sqrt(x)", kXyz).is_constant());
  EXPECT_TRUE(CompiledExpression::compile("1 ? 3 : x", kXyz).is_constant());
  EXPECT_TRUE(CompiledExpression::compile("x < 0 ? 2 : 2", kXyz).is_constant());
  // x*0 is not 0 (NaN, infinities, signed zero): it must not fold.
  EXPECT_FALSE(CompiledExpression::compile("x*0", kXyz).is_constant());
  EXPECT_TRUE(std::isnan(eval("x*0", kInf)));
  // x + 0 is not x for x = -0; x - 0 is.
  EXPECT_FALSE(std::signbit(eval("x + 0", -0.0)));
  EXPECT_TRUE(std::signbit(eval("x - 0", -0.0)));
  // Division by a power of two becomes an exact multiplication; by 3 it stays a division.
  EXPECT_EQ(count_op(CompiledExpression::compile("x/8", kXyz), "Div"), 0);
  EXPECT_EQ(count_op(CompiledExpression::compile("x/3", kXyz), "Div"), 1);
  EXPECT_EQ(eval("x/8", 5e-324), 0.0);
}

TEST(Expression, CostlyBranchesAreLazyCheapOnesSelect) {
  const CompiledExpression lazy =
      CompiledExpression::compile("x > 0 ? sqrt(x)*exp(y) : log(-x)*sin(y)", kXyz);
  EXPECT_NE(lazy.disassemble().find("JumpIfZero"), std::string::npos) << lazy.disassemble();
  const double positive[3] = {4.0, 1.0, 0.0}, negative[3] = {-4.0, 1.0, 0.0}, nan[3] = {kNan, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(lazy.evaluate(positive), 2.0 * std::exp(1.0));
  EXPECT_DOUBLE_EQ(lazy.evaluate(negative), std::log(4.0) * std::sin(1.0));
  EXPECT_TRUE(std::isnan(lazy.evaluate(nan)));  // NaN > 0 is 0: log(-NaN)
  const CompiledExpression cheap = CompiledExpression::compile("x < 0.5 ? 0.01 : 0.1", kXyz);
  EXPECT_EQ(cheap.disassemble().find("Jump"), std::string::npos) << cheap.disassemble();
  EXPECT_EQ(count_op(cheap, "Select"), 1);
  // A value computed before the branch and used inside it; one computed inside both branches.
  const char* shared = "(x+y)^2 > 1 ? exp(x+y) + (x+y)^2 : log((x+y)^2 + 3) * exp(x+y)";
  MuparserReference reference(shared, false);
  const CompiledExpression e = CompiledExpression::compile(shared, kXyz, kExact);
  for (double x : {-2.0, -0.5, 0.1, 0.9, 3.0}) {
    const double v[3] = {x, 0.25, 0.0};
    EXPECT_TRUE(same(e.evaluate(v), reference.eval(x, 0.25))) << x;
  }
}

TEST(Expression, NestedTernariesInFunctionArguments) {
  const char* texts[] = {"min(x > 0 ? exp(x) : log(-x), y < 0 ? sqrt(-y) : sin(y), 2)",
                         "x > 0 ? (y > 0 ? exp(x+y) : exp(x-y)) : (y > 0 ? log(y-x) : log(-x-y))",
                         "sum(x ? 1 : 2, y ? exp(x) : exp(y), x && y ? x : y) * (x > y ? hypot(x, y) : atan2(y, x))"};
  for (const char* text : texts) {
    SCOPED_TRACE(text);
    MuparserReference reference(text, false);
    const CompiledExpression e = CompiledExpression::compile(text, kXyz, kExact);
    for (double x : {-1.5, -0.0, 0.0, 0.7, 2.0, kNan})
      for (double y : {-2.0, 0.0, 0.3, 1.0}) {
        const double v[3] = {x, y, 0.0};
        EXPECT_TRUE(same(e.evaluate(v), reference.eval(x, y))) << x << ", " << y;
      }
  }
}

// --- errors -----------------------------------------------------------------------------------

TEST(Expression, SyntaxErrorsNameThePosition) {
  struct Error {
    const char* text;
    const char* message;
  };
  const Error errors[] = {
      {"x*y+2*", "bad expression at character 7: expected an operand after '*'"},
      {"1 + * 2", "bad expression at character 5: expected an operand after '+'"},
      {"", "bad expression at character 1: the expression is empty"},
      {"   ", "bad expression at character 1: the expression is empty"},
      {"*2", "bad expression at character 1: expected an operand, found '*'"},
      {")", "bad expression at character 1: expected an operand, found ')'"},
      {"()", "bad expression at character 2: expected an operand after '('"},
      {"(1", "bad expression at character 3: missing ')' for the '(' at character 1"},
      {"1)", "bad expression at character 2: unmatched ')'"},
      {"2x", "bad expression at character 2: expected an operator after '2', found 'x'"},
      {"x y", "bad expression at character 3: expected an operator after 'x', found 'y'"},
      {"2 (3)", "bad expression at character 3: expected an operator after '2', found '('"},
      {"sin(x)y", "bad expression at character 7: expected an operator after ')', found 'y'"},
      {"x ? 1", "bad expression at character 6: the '?' at character 3 has no matching ':'"},
      {"x : 1", "bad expression at character 3: ':' without a matching '?'"},
      {"(x ? 1)", "bad expression at character 7: expected ':' for the '?' at character 4, found ')'"},
      {"min(x ? 1, 2)", "bad expression at character 10: expected ':' for the '?' at character 7, found ','"},
      {"1, 2", "bad expression at character 2: ',' outside a function's argument list"},
      {"(1, 2)", "bad expression at character 3: ',' outside a function's argument list"},
      {"min(1,,2)", "bad expression at character 7: expected an operand after ','"},
      {"min(1,2,)", "bad expression at character 9: expected an operand after ','"},
      {"min(1,2", "bad expression at character 8: missing ')' for the arguments of 'min' opened at character 4"},
      {"x = 1", "bad expression at character 3: '=' is not an operator: assignment is not supported ('==' compares)"},
      {"!x", "bad expression at character 1: '!' is not an operator ('!=' compares; there is no 'not')"},
      {"x & y", "bad expression at character 3: '&' is not an operator (did you mean '&&'?)"},
      {"x | y", "bad expression at character 3: '|' is not an operator (did you mean '||'?)"},
      {"1 # 2", "bad expression at character 3: unexpected character '#'"},
      {"x\x7f", "bad expression at character 2: unexpected character (byte 0x7f)"},
      {"1e", "bad expression at character 1: malformed number '1e': the exponent has no digits"},
      {"2*1e+", "bad expression at character 3: malformed number '1e+': the exponent has no digits"},
      {"1ex", "bad expression at character 1: malformed number '1ex': the exponent has no digits"},
      {"1e400", "bad expression at character 1: number '1e400' is too large for a double"},
      {"1.2.3", "bad expression at character 4: expected an operator after '1.2', found '.3'"},
      {".", "bad expression at character 1: unexpected character '.'"},
      {"x^", "bad expression at character 3: expected an operand after '^'"},
      {"-", "bad expression at character 2: expected an operand after '-'"},
      {"x < ", "bad expression at character 5: expected an operand after '<'"},
      {"x ? : 1", "bad expression at character 5: expected an operand after '?'"},
  };
  for (const Error& e : errors) EXPECT_EQ(message_of(e.text), e.message) << "for \"" << e.text << "\"";
}

TEST(Expression, NamesAndArgumentCounts) {
  EXPECT_EQ(message_of("foo(1)"), "bad expression at character 1: unknown function 'foo'");
  EXPECT_EQ(message_of("2*w"),
            "bad expression at character 3: unknown variable 'w' (the variables are x, y, z; the "
            "constants pi, Pi, _pi, _e)");
  EXPECT_EQ(message_of("F3", {"F1", "F2"}),
            "bad expression at character 1: unknown variable 'F3' (the variables are F1, F2; the "
            "constants pi, Pi, _pi, _e)");
  EXPECT_EQ(message_of("x(2)"), "bad expression at character 1: 'x' is a variable, not a function");
  EXPECT_EQ(message_of("pi(2)"), "bad expression at character 1: 'pi' is a constant, not a function");
  EXPECT_EQ(message_of("1 + sin"), "bad expression at character 5: function 'sin' needs its arguments in parentheses");
  EXPECT_EQ(message_of("sin()"), "bad expression at character 1: 'sin' takes 1 argument, not 0");
  EXPECT_EQ(message_of("x+sqrt(1, 2)"), "bad expression at character 3: 'sqrt' takes 1 argument, not 2");
  EXPECT_EQ(message_of("atan2(1)"), "bad expression at character 1: 'atan2' takes 2 arguments, not 1");
  EXPECT_EQ(message_of("min()"), "bad expression at character 1: 'min' needs at least one argument");
  EXPECT_EQ(message_of("SQRT(x)"), "bad expression at character 1: unknown function 'SQRT'");
  // A space before the argument list is accepted (muparser refuses it).
  EXPECT_EQ(eval("sqrt (x)", 4.0), 2.0);
  // The whole message is an InvalidSizeField, an InputError.
  EXPECT_THROW(CompiledExpression::compile("x +", kXyz), InputError);
}

TEST(Expression, VariableLists) {
  const std::vector<std::string> fields = {"F1", "F2", "x"};
  const CompiledExpression e = CompiledExpression::compile("F2 - 10*F1 + x", fields);
  const double v[3] = {1.0, 30.0, 0.5};
  EXPECT_EQ(e.evaluate(v), 20.5);
  EXPECT_EQ(e.variable_count(), 3u);
  const CompiledExpression none = CompiledExpression::compile("pi/2", {});
  EXPECT_EQ(none.evaluate(nullptr), std::numbers::pi / 2);
  // A variable shadows a constant of the same name.
  EXPECT_EQ(CompiledExpression::compile("pi", {"pi"}).evaluate(v), 1.0);
  EXPECT_THROW(CompiledExpression::compile("x", {"x", "x"}), InvalidSizeField);
  EXPECT_THROW(CompiledExpression::compile("x", {"2x"}), InvalidSizeField);
  EXPECT_THROW(CompiledExpression::compile("x", {""}), InvalidSizeField);
}

TEST(Expression, DeepExpressionsAreErrorsNotCrashes) {
  std::string deep(400, '(');
  deep += "x" + std::string(400, ')');
  EXPECT_NE(message_of(deep).find("nested too deeply"), std::string::npos) << message_of(deep);
  std::string fine(100, '(');
  fine += "x" + std::string(100, ')');
  EXPECT_EQ(eval(fine, 3.0), 3.0);
  std::string chain = "x";
  for (int i = 0; i < 2000; ++i) chain += "+x";
  EXPECT_NE(message_of(chain).find("too deep"), std::string::npos) << message_of(chain);
  std::string folded = "1";
  for (int i = 0; i < 5000; ++i) folded += "+1";
  EXPECT_EQ(eval(folded), 5001.0);
  std::string powers = "x";
  for (int i = 0; i < 400; ++i) powers += "^x";
  EXPECT_NE(message_of(powers).find("nested too deeply"), std::string::npos);
}

TEST(Expression, WhitespaceAndNumberForms) {
  EXPECT_EQ(eval(" \t1\n+\r2 "), 3.0);
  EXPECT_EQ(eval("1."), 1.0);
  EXPECT_EQ(eval(".5"), 0.5);
  EXPECT_EQ(eval("1.e3"), 1000.0);
  EXPECT_EQ(eval("1E+3"), 1000.0);
  EXPECT_EQ(eval("25e-1"), 2.5);
  EXPECT_EQ(eval("0.1"), 0.1);
  EXPECT_EQ(eval("4.9e-324"), 4.9e-324);
  EXPECT_EQ(eval("1e-400"), 0.0);  // muparser also reads 0
  EXPECT_EQ(eval("1.7976931348623157e308"), std::numeric_limits<double>::max());
  EXPECT_EQ(eval("000123"), 123.0);
}

// --- evaluate_many and threads ----------------------------------------------------------------

TEST(Expression, EvaluateManyMatchesEvaluate) {
  const char* texts[] = {kF5, "x", "3", "x > y ? exp(x) : log(y)", "z*x - y", "min(x, y, 0.3)^2 + hypot(x, y)"};
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(-1.0, 2.0);
  for (const std::size_t n : {0u, 1u, 31u, 32u, 33u, 1000u}) {
    std::vector<double> xs(n), ys(n), zs(n), out(n), single(n);
    for (std::size_t i = 0; i < n; ++i) xs[i] = coordinate(random), ys[i] = coordinate(random), zs[i] = coordinate(random);
    if (n > 10) xs[3] = kNan, ys[5] = kInf;
    for (const char* text : texts) {
      SCOPED_TRACE(text);
      const CompiledExpression e = CompiledExpression::compile(text, kXyz);
      const double* columns[3] = {xs.data(), ys.data(), e.uses_variable(2) ? zs.data() : nullptr};
      e.evaluate_many(columns, n, out.data());
      for (std::size_t i = 0; i < n; ++i) {
        const double v[3] = {xs[i], ys[i], zs[i]};
        ASSERT_TRUE(same(out[i], e.evaluate(v))) << "point " << i << " of " << n;
      }
    }
  }
}

TEST(Expression, OneExpressionFromManyThreads) {
  const CompiledExpression e = CompiledExpression::compile(kF5, kXyz);
  auto run = [&e](int seed, std::vector<double>& out) {
    std::mt19937_64 random(static_cast<std::uint64_t>(seed));
    std::uniform_real_distribution<double> coordinate(-1.0, 2.0);
    for (double& o : out) {
      const double v[3] = {coordinate(random), coordinate(random), 0.0};
      o = e.evaluate(v);
    }
  };
  std::vector<double> a(20000), b(20000), a_again(20000);
  std::thread first(run, 1, std::ref(a));
  std::thread second(run, 1, std::ref(b));
  first.join();
  second.join();
  run(1, a_again);
  EXPECT_EQ(a, a_again);
  EXPECT_EQ(b, a_again);
}

TEST(Expression, OneMathEvalFieldFromManyThreads) {
  // MathEvalField keeps no evaluation state: one object shared by threads gives the serial values.
  const std::unique_ptr<Field> field = make_math_eval_field(kF5, 1);
  auto run = [&field](std::vector<double>& out) {
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = field->value({-1.0 + 3.0 * static_cast<double>(i % 173) / 173.0, -1.0 + 3.0 * static_cast<double>(i % 211) / 211.0});
  };
  std::vector<double> a(20000), b(20000), serial(20000);
  std::thread first(run, std::ref(a));
  std::thread second(run, std::ref(b));
  first.join();
  second.join();
  run(serial);
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
  EXPECT_EQ(serial[5], field->value({-1.0 + 15.0 / 173.0, -1.0 + 15.0 / 211.0}));
}

}  // namespace
}  // namespace frontmesh
