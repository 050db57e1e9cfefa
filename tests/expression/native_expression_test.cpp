// The machine code of CompiledExpression (src/sizing/expression_native.h) against the
// interpreter: every operation on special values, register pressure (values kept in memory and
// across calls), lazy branches, long displacements, copies, and random expressions.
#include "sizing/expression.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "muparser_reference.h"
#include "sizing/expression_native.h"

namespace frontmesh {
namespace {

using expression_test::kInf;
using expression_test::kNan;
using expression_test::kXyz;
using expression_test::Powers;
using expression_test::same;

ExpressionOptions with(Powers powers, bool native) {
  ExpressionOptions o;
  o.powers = powers;
  o.native = native;
  return o;
}

// The expression compiled twice, native and interpreted; both must be what they say.
struct Pair {
  CompiledExpression native, interpreted;
};
Pair compile_both(const std::string& text, const std::vector<std::string>& variables = kXyz,
                  Powers powers = Powers::Exact) {
  Pair p{CompiledExpression::compile(text, variables, with(powers, true)),
         CompiledExpression::compile(text, variables, with(powers, false))};
  EXPECT_FALSE(p.interpreted.is_native());
  if (!p.native.is_constant()) {
    EXPECT_EQ(p.native.is_native(), expression_detail::NativeProgram::supported()) << text;
  }
  return p;
}

void expect_same_at(const Pair& p, const std::string& text, const double* v) {
  const double got = p.native.evaluate(v), want = p.interpreted.evaluate(v);
  ASSERT_TRUE(same(got, want)) << "\"" << text << "\" at (" << v[0] << ", " << v[1] << ", " << v[2]
                               << "): native " << got << ", interpreter " << want << "\n"
                               << p.interpreted.disassemble();
}

const double kSpecial[] = {0.0,     -0.0,  1.0,   -1.0,   0.5,     -2.25,   3.75,    1e-310, -1e-310,
                           1e300,   -1e300, kInf, -kInf,  kNan,    -kNan,   0x1p-400, 7.0,   1e-8};

TEST(NativeExpression, IsUsedWhereTheTargetSupportsIt) {
  if (!expression_detail::NativeProgram::supported()) GTEST_SKIP() << "no native code on this platform";
  const CompiledExpression e = CompiledExpression::compile("0.2*sqrt((x+0.05)^2+y^2)+0.02", kXyz);
  EXPECT_TRUE(e.is_native());
  EXPECT_FALSE(CompiledExpression::compile("x", kXyz, with(Powers::Fast, false)).is_native());
  EXPECT_FALSE(CompiledExpression::compile("1+2", kXyz).is_native());  // constant: no code
}

TEST(NativeExpression, EveryOperationOnSpecialValues) {
  // Each line exercises one bytecode operation (the disassembly of each is in the failure text).
  const char* texts[] = {
      "x+y", "x-y", "x*y", "x/y", "x*y+z", "x*y-z", "z-x*y", "-x", "abs(x)", "sqrt(x)", "step(x-y)",
      "step(x)", "x<y", "x<=y", "x>y", "x>=y", "x==y", "x!=y", "x&&y", "x||y", "x?y:z", "sign(x)",
      "x^2", "x^0.5", "x^3", "x^y", "x%y", "fmod(x,y)", "min(x,y)", "max(x,y)", "min(x,y,z)", "hypot(x,y)",
      "atan2(x,y)", "floor(x)", "ceil(x)", "round(x)", "rint(x)", "exp(x)", "log(x)", "log10(x)", "log2(x)",
      "sin(x)", "cos(x)", "tan(x)", "asin(x)", "acos(x)", "atan(x)", "sinh(x)", "cosh(x)", "tanh(x)",
      "asinh(x)", "acosh(x)", "atanh(x)", "sum(x,y,z)", "avg(x,y,z)", "x", "-x*y", "(x<y)*(y<z)",
      "x>0 ? sin(x)*exp(y)+cos(z) : log(y)*atan(z)-tanh(x)",  // costly branches: jumps
      "x ? y : -y", "(x&&y)||z", "0.5-x", "x-0.5", "2*x", "x/2", "1/x", "x*x*x*x",
  };
  for (Powers powers : {Powers::Exact, Powers::Muparser, Powers::Fast}) {
    for (const char* text : texts) {
      const Pair p = compile_both(text, kXyz, powers);
      for (double x : kSpecial) {
        for (double y : kSpecial) {
          for (double z : {0.0, -1.5, kNan, 2.0}) {
            const double v[3] = {x, y, z};
            expect_same_at(p, text, v);
            if (testing::Test::HasFatalFailure()) return;
          }
        }
      }
    }
  }
}

TEST(NativeExpression, SquaresNearRoundingTiesAreSquarePows) {
  // SquarePow's own tests run on its function; here the native code must call it for every
  // square, including those where it falls back to pow.
  const Pair p = compile_both("(x+0)^2", kXyz, Powers::Exact);
  std::mt19937_64 random(7);
  for (int i = 0; i < 200000; ++i) {
    const double x = std::ldexp(static_cast<double>(random() >> 11), -53 + static_cast<int>(random() % 40) - 20);
    const double v[3] = {x, 0.0, 0.0};
    expect_same_at(p, "(x+0)^2", v);
    if (HasFatalFailure()) return;
  }
}

// Many values alive at once: more than the machine's registers, and alive across calls.
std::string crowded(int n, bool calls) {
  std::string first, second;
  for (int k = 1; k <= n; ++k) {
    const std::string term = "(x+" + std::to_string(k) + "*y)";
    first += (k > 1 ? "*" : "") + term;
    second += (k > 1 ? "+" : "") + (calls ? "sin" + term : term + "/z");
  }
  return first + "-(" + second + ")";
}

TEST(NativeExpression, MoreValuesThanRegistersAndValuesAcrossCalls) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  for (int n : {2, 8, 12, 13, 20, 40}) {
    for (bool calls : {false, true}) {
      const std::string text = crowded(n, calls);
      const Pair p = compile_both(text);
      EXPECT_GT(p.interpreted.register_count(), static_cast<std::size_t>(n)) << text;
      for (int i = 0; i < 200; ++i) {
        const double v[3] = {coordinate(random), coordinate(random), coordinate(random)};
        expect_same_at(p, text, v);
        if (HasFatalFailure()) return;
      }
    }
  }
}

TEST(NativeExpression, LargeFramesAndManyVariables) {
  // 150 distinct constants (long displacements from the data), 40 variables (long displacements
  // into the caller's values) and more than 64 registers (the large frame).
  std::vector<std::string> names;
  std::string text;
  for (int k = 0; k < 40; ++k) names.push_back("v" + std::to_string(k));
  for (int k = 0; k < 150; ++k) {
    const std::string& a = names[static_cast<std::size_t>(k % 40)];
    const std::string& b = names[static_cast<std::size_t>((k * 7) % 40)];
    text += (k ? "+" : "") + a + "*" + std::to_string(1.0 + k / 64.0) + "^(" + b + ">0)";
  }
  const Pair p = compile_both(text, names);
  EXPECT_GT(p.interpreted.register_count(), 64u);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  std::vector<double> v(40);
  for (int i = 0; i < 100; ++i) {
    for (double& x : v) x = value(random);
    const double got = p.native.evaluate(v.data()), want = p.interpreted.evaluate(v.data());
    ASSERT_TRUE(same(got, want)) << got << " vs " << want;
  }
}

TEST(NativeExpression, CopiesOutliveTheOriginal) {
  auto original = std::make_unique<CompiledExpression>(
      CompiledExpression::compile("sqrt(x*x+y*y)+sin(z)", kXyz));
  const CompiledExpression copy = *original;
  original.reset();
  const double v[3] = {3.0, 4.0, 0.0};
  EXPECT_EQ(copy.evaluate(v), 5.0);
}

TEST(NativeExpression, PastTheLimitOfMappingsTheInterpreterRuns) {
  if (!expression_detail::NativeProgram::supported())
    GTEST_SKIP() << "no native code on this platform";
  std::vector<CompiledExpression> many;
  std::size_t native = 0;
  for (int k = 0; k < 4200; ++k) {
    many.push_back(CompiledExpression::compile("x*" + std::to_string(k) + "+sqrt(y)", kXyz));
    native += many.back().is_native();
  }
  EXPECT_LE(native, 4096u);
  EXPECT_GE(native, 4000u);
  const double v[3] = {1.5, 2.0, 0.0};
  for (int k = 0; k < 4200; k += 97) {
    EXPECT_EQ(many[static_cast<std::size_t>(k)].evaluate(v), 1.5 * k + std::sqrt(2.0)) << k;
  }
  EXPECT_FALSE(CompiledExpression::compile("x+y", kXyz).is_native());
  many.clear();  // the mappings are given back
  EXPECT_TRUE(CompiledExpression::compile("x+y", kXyz).is_native());
}

// Random expressions built from the operations that have native code, mixed with calls, as
// text; each compiled both ways and compared at random and special points.
class Random {
 public:
  explicit Random(std::uint64_t seed) : random_(seed) {}
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(random_() % n); }
  std::string make(int depth) {
    static const char* leaves[] = {"x", "y", "z", "0", "1", "0.5", "-0.25", "3", "x", "y"};
    static const char* binary[] = {"+", "-", "*", "/", "<", "<=", ">", ">=",
                                   "==", "!=", "&&", "||", "+", "*", "-"};
    static const char* unary[] = {"sqrt", "abs", "step", "sign", "sin", "exp", "floor", "-"};
    if (depth <= 0 || below(5) == 0) return leaves[below(std::size(leaves))];
    switch (below(6)) {
      case 0: {
        const std::string u = unary[below(std::size(unary))];
        return u == "-" ? "-(" + make(depth - 1) + ")" : u + "(" + make(depth - 1) + ")";
      }
      case 1:
        return "(" + make(depth - 1) + "?" + make(depth - 1) + ":" + make(depth - 1) + ")";
      case 2:
        return "min(" + make(depth - 1) + "," + make(depth - 1) + ")";
      default:
        return "(" + make(depth - 1) + binary[below(std::size(binary))] + make(depth - 1) + ")";
    }
  }
  double coordinate() {
    if (below(5) == 0) return kSpecial[below(std::size(kSpecial))];
    return std::ldexp(static_cast<double>(random_() >> 11), -53) * 6.0 - 3.0;
  }

 private:
  std::mt19937_64 random_;
};

TEST(NativeExpression, RandomExpressionsAsTheInterpreter) {
  Random random(20261219);
  int compared = 0;
  for (int n = 0; n < 4000; ++n) {
    const std::string text = random.make(1 + static_cast<int>(random.below(7)));
    const Pair p = compile_both(text, kXyz, n % 2 ? Powers::Fast : Powers::Exact);
    for (int i = 0; i < 16; ++i) {
      const double v[3] = {random.coordinate(), random.coordinate(), random.coordinate()};
      expect_same_at(p, text, v);
      if (HasFatalFailure()) return;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 4000 * 16);
}

}  // namespace
}  // namespace frontmesh
