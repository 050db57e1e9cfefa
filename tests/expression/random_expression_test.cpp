// CompiledExpression against muparser on many inputs: the NACA benchmark size fields on 100k
// random points, and 100k random expression trees printed with as few parentheses as the
// precedence table allows (so that both parsers must agree on precedence and associativity too).
#include "sizing/expression.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "frontmesh/sizing.h"
#include "muparser_reference.h"
#include "support/paths.h"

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

// The MathEval string of Field[1] in a shared NACA case.
std::string field_expression(const std::string& case_name) {
  std::ifstream in(testing::shared_case(case_name));
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t at = line.find("Field[1].F = \"");
    if (at == std::string::npos) continue;
    const std::size_t start = at + 14;
    return line.substr(start, line.find('"', start) - start);
  }
  return "";
}

TEST(ExpressionRandom, NacaFieldsMatchMuparser) {
  for (const char* name : {"naca0012_f5.geo", "naca0012_f6.geo"}) {
    SCOPED_TRACE(name);
    const std::string text = field_expression(name);
    ASSERT_NE(text.find("step(0.5-x)"), std::string::npos) << text;
    MuparserReference as_math_eval(text, /*optimizer=*/true);
    MuparserReference as_written(text, /*optimizer=*/false);
    const CompiledExpression fast = CompiledExpression::compile(text, kXyz);
    const CompiledExpression exact = CompiledExpression::compile(text, kXyz, kExact);
    const CompiledExpression as_muparser = CompiledExpression::compile(text, kXyz, kMuparser);
    const std::unique_ptr<Field> field = make_math_eval_field(text, 1);
    std::mt19937_64 random(12345);
    std::uniform_real_distribution<double> coordinate(-2.0, 3.0);
    int equal = 0;
    double worst = 0.0;
    constexpr int kPoints = 100000;
    for (int i = 0; i < kPoints; ++i) {
      const double x = coordinate(random), y = coordinate(random);
      const double v[3] = {x, y, 0.0};
      const double ours = fast.evaluate(v);
      const double reference = as_math_eval.eval(x, y);
      ASSERT_TRUE(same(exact.evaluate(v), as_written.eval(x, y))) << "at " << x << ", " << y;
      ASSERT_TRUE(same(as_muparser.evaluate(v), reference)) << "at " << x << ", " << y;
      if (i % 10 == 0) {
        ASSERT_TRUE(same(field->value({x, y}), reference)) << "MathEvalField at " << x << ", " << y;
      }
      const double relative = std::fabs(ours - reference) / std::fabs(reference);
      ASSERT_LE(relative, 4e-16) << "at " << x << ", " << y << ": " << ours << " vs " << reference;
      worst = std::max(worst, relative);
      equal += same(ours, reference);
    }
    std::printf("[ naca     ] %s: Powers::Muparser bit-equal to MathEval's muparser at all %d points; "
                "Powers::Fast at %d, largest relative difference %.3g\n",
                name, kPoints, equal, worst);
  }
}

// --- random expression trees ------------------------------------------------------------------

// Levels as in expression.h: 0 ?:, 1 ||, 2 &&, 3 comparisons, 4 + -, 5 * / %, 6 prefix sign,
// 7 ^, 8 operands.
struct Tree {
  enum Kind { Literal, Name, Sign, Binary, Ternary, Call } kind = Literal;
  std::string text;  // literal, name, operator or function
  int level = 8;
  std::vector<std::unique_ptr<Tree>> children;
};

struct FunctionSpec {
  const char* name;
  int arguments;  // -1: one to four
};

const FunctionSpec kFunctions[] = {
    {"sqrt", 1},  {"Sqrt", 1},  {"abs", 1},   {"fabs", 1},   {"exp", 1},     {"log", 1},
    {"ln", 1},    {"log10", 1}, {"log2", 1},  {"sin", 1},    {"Cos", 1},     {"tan", 1},
    {"asin", 1},  {"ArcCos", 1}, {"atan", 1}, {"sinh", 1},   {"cosh", 1},    {"Tanh", 1},
    {"asinh", 1}, {"acosh", 1}, {"atanh", 1}, {"floor", 1},  {"ceil", 1},    {"round", 1},
    {"rint", 1},  {"sign", 1},  {"step", 1},  {"Step", 1},   {"fmod", 2},    {"hypot", 2},
    {"atan2", 2}, {"pow", 2},   {"min", -1},  {"max", -1},   {"Min", -1},    {"sum", -1},
    {"avg", -1},
};

struct BinarySpec {
  const char* text;
  int level;
};
const BinarySpec kBinary[] = {{"||", 1}, {"&&", 2}, {"<", 3},  {">", 3}, {"<=", 3}, {">=", 3},
                              {"==", 3}, {"!=", 3}, {"+", 4},  {"-", 4}, {"+", 4},  {"-", 4},
                              {"*", 5},  {"/", 5},  {"%", 5},  {"*", 5}, {"^", 7},  {"^", 7}};

const char* kLiterals[] = {"0",   "1",   "2",    "3",   "4",     "0.5", "0.25",  "1.05", "0.15",
                           "0.3", "1e-3", "2.5e2", ".5", "3.",   "10",  "0.1",   "7",    "1E1",
                           "pi",  "Pi",  "_e",   "0.02", "12.75", "1e-8", "2"};

class TreeMaker {
 public:
  explicit TreeMaker(std::uint64_t seed) : random_(seed) {}

  std::unique_ptr<Tree> make(int depth) {
    auto t = std::make_unique<Tree>();
    const int choice = below(depth <= 0 ? 4 : 20);
    if (choice < 2) {
      t->kind = Tree::Literal;
      t->text = below(4) == 0 ? number() : kLiterals[below(std::size(kLiterals))];
    } else if (choice < 4) {
      t->kind = Tree::Name;
      t->text = kXyz[below(3)];
    } else if (choice < 6) {
      t->kind = Tree::Sign;
      t->text = below(6) == 0 ? "+" : "-";
      t->level = 6;
      t->children.push_back(make(depth - 1));
    } else if (choice < 14) {
      const BinarySpec& b = kBinary[below(std::size(kBinary))];
      t->kind = Tree::Binary;
      t->text = b.text;
      t->level = b.level;
      t->children.push_back(make(depth - 1));
      // Small integer and half exponents are common, so that the power rewrites get exercised.
      if (t->text == "^" && below(2) == 0) {
        auto e = std::make_unique<Tree>();
        const char* exponents[] = {"2", "3", "4", "0.5", "0", "1"};
        e->text = exponents[below(6)];
        if (below(4) == 0) {
          auto sign = std::make_unique<Tree>();
          sign->kind = Tree::Sign;
          sign->text = "-";
          sign->level = 6;
          sign->children.push_back(std::move(e));
          e = std::move(sign);
        }
        t->children.push_back(std::move(e));
      } else {
        t->children.push_back(make(depth - 1));
      }
    } else if (choice < 16) {
      t->kind = Tree::Ternary;
      t->level = 0;
      for (int k = 0; k < 3; ++k) t->children.push_back(make(depth - 1));
    } else {
      const FunctionSpec& f = kFunctions[below(std::size(kFunctions))];
      t->kind = Tree::Call;
      t->text = f.name;
      const int n = f.arguments > 0 ? f.arguments : 1 + below(4);
      for (int k = 0; k < n; ++k) t->children.push_back(make(depth - 1));
    }
    return t;
  }

  // Prints with the parentheses the levels require, plus some redundant ones and random spaces
  // between tokens (never between a function name and its '(': muparser refuses that).
  std::string print(const Tree& t, int needed) {
    std::string s = body(t);
    if (t.level < needed || below(12) == 0) s = "(" + space() + s + space() + ")";
    return s;
  }

  std::size_t below(std::size_t n) { return static_cast<std::size_t>(random_() % n); }

  double coordinate() {
    switch (below(16)) {
      case 0: return 0.0;
      case 1: return -0.0;
      case 2: return 1.0;
      case 3: return 0.5;
      case 4: return kNan;
      case 5: return kInf;
      default: return std::ldexp(static_cast<double>(random_() >> 11), -53) * 6.0 - 3.0;
    }
  }

 private:
  std::string number() {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*g", static_cast<int>(1 + below(17)),
                  std::ldexp(static_cast<double>(random_() >> 11), -53) * std::pow(10.0, static_cast<double>(below(7)) - 3.0));
    return buffer;
  }

  std::string space() { return below(5) == 0 ? " " : ""; }

  std::string body(const Tree& t) {
    switch (t.kind) {
      case Tree::Literal:
      case Tree::Name:
        return t.text;
      case Tree::Sign:
        // The operand of a sign must not start with another sign (muparser refuses "--x").
        return t.text + space() + print(*t.children[0], 7);
      case Tree::Binary:
        if (t.text == "^")  // right-associative; the base must be an operand
          return print(*t.children[0], 8) + space() + "^" + space() + print(*t.children[1], 6);
        return print(*t.children[0], t.level) + space() + t.text + space() + print(*t.children[1], t.level + 1);
      case Tree::Ternary:
        return print(*t.children[0], 1) + space() + "?" + space() + print(*t.children[1], 0) + space() + ":" +
               space() + print(*t.children[2], 0);
      case Tree::Call: {
        std::string s = t.text + "(";
        for (std::size_t k = 0; k < t.children.size(); ++k)
          s += (k ? "," + space() : space()) + print(*t.children[k], 0);
        return s + space() + ")";
      }
    }
    return "";
  }

  std::mt19937_64 random_;
};

TEST(ExpressionRandom, RandomTreesMatchMuparserBitForBit) {
  TreeMaker maker(20240611);
  constexpr int kTrees = 100000;
  constexpr int kPointsPerTree = 4;
  int compared = 0, finite = 0;
  std::vector<double> xs(40), ys(40), zs(40), many(40);
  for (int n = 0; n < kTrees; ++n) {
    const std::unique_ptr<Tree> tree = maker.make(static_cast<int>(1 + maker.below(6)));
    const std::string text = maker.print(*tree, 0);
    std::unique_ptr<MuparserReference> reference;
    try {
      reference = std::make_unique<MuparserReference>(text, /*optimizer=*/false);
    } catch (const mu::ParserError& e) {
      FAIL() << "muparser refuses generated \"" << text << "\": " << e.GetMsg();
    }
    const CompiledExpression exact = CompiledExpression::compile(text, kXyz, kExact);
    for (int p = 0; p < kPointsPerTree; ++p) {
      const double v[3] = {maker.coordinate(), maker.coordinate(), maker.coordinate()};
      const double want = reference->eval(v[0], v[1], v[2]);
      const double got = exact.evaluate(v);
      ASSERT_TRUE(same(got, want)) << "\"" << text << "\" at (" << v[0] << ", " << v[1] << ", " << v[2]
                                   << "): " << got << " vs muparser " << want << "\n"
                                   << exact.disassemble();
      ++compared;
      finite += std::isfinite(want);
    }
    if (n % 50 == 0) {
      // The block evaluator and the fast powers on the same tree.
      const CompiledExpression fast = CompiledExpression::compile(text, kXyz);
      for (std::size_t i = 0; i < xs.size(); ++i) xs[i] = maker.coordinate(), ys[i] = maker.coordinate(), zs[i] = maker.coordinate();
      const double* columns[3] = {xs.data(), ys.data(), zs.data()};
      fast.evaluate_many(columns, xs.size(), many.data());
      for (std::size_t i = 0; i < xs.size(); ++i) {
        const double v[3] = {xs[i], ys[i], zs[i]};
        ASSERT_TRUE(same(many[i], fast.evaluate(v))) << "\"" << text << "\" point " << i;
      }
    }
  }
  std::printf("[ random   ] %d trees, %d values compared (%d finite)\n", kTrees, compared, finite);
  EXPECT_GT(finite, compared / 4);  // the trees are not all NaN
}

}  // namespace
}  // namespace frontmesh
