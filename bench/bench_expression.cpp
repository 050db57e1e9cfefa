// Size expressions: time per evaluation of the shared NACA0012 cases' size functions (5) and (6)
// (the MathEval strings of ../shared/cases/naca0012_f5.geo and _f6.geo, copied below) by
//   Muparser        muparser 2.3.3 set up as MathEvalField was before CompiledExpression
//                   (optimizer on, Gmsh's step(), one Eval() per point through bound variables)
//   Compiled        CompiledExpression::evaluate, one point per call, for each power mode
//   CompiledMany    CompiledExpression::evaluate_many over columns of x and y
//   MathEvalField   make_math_eval_field(...)->value(p): the virtual call the mesher makes
// Every benchmark evaluates the same 4096 points (uniform in the cases' square [-1, 2]^2, fixed
// seed) per iteration; per_eval is the time of one evaluation. The values are summed and handed to
// DoNotOptimize so that no evaluation can be dropped.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <muParser.h>

#include "frontmesh/sizing.h"
#include "sizing/expression.h"

namespace {

using frontmesh::CompiledExpression;
using frontmesh::ExpressionOptions;
using frontmesh::Vec2;

// Field[1].F of naca0012_f5.geo and naca0012_f6.geo (written by ../shared/cases/gen_geo.py).
constexpr const char* kF5 =
    "step(0.5-x)*step(0.15-y)*(0.2*sqrt((x+0.05)^2+y^2)+0.02) + "
    "step(0.5-x)*(1-step(0.15-y))*(0.2*sqrt((x+0.05)^2+y^2)+0.05) + "
    "(1-step(0.5-x))*step(0.15-y)*(0.2*sqrt((x-1.05)^2+y^2)+0.02) + "
    "(1-step(0.5-x))*(1-step(0.15-y))*(0.2*sqrt((x-1.05)^2+(y-0.3)^2)+0.1)";
constexpr const char* kF6 =
    "step(0.5-x)*step(0.15-y)*(0.2*sqrt((x+0.05)^2+y^2)+0.01) + "
    "step(0.5-x)*(1-step(0.15-y))*(0.2*sqrt((x+0.05)^2+y^2)+0.01) + "
    "(1-step(0.5-x))*step(0.15-y)*(0.2*sqrt((x-1.05)^2+y^2)+0.01) + "
    "(1-step(0.5-x))*(1-step(0.15-y))*(0.2*sqrt((x-1.05)^2+(y-0.3)^2)+0.01)";

constexpr std::size_t kPoints = 4096;

const char* expression_of(std::int64_t which) { return which == 5 ? kF5 : kF6; }

struct Points {
  std::vector<double> xs, ys;
  std::vector<Vec2> points;
};

const Points& points() {
  static const Points p = [] {
    Points out;
    std::mt19937_64 random(20240611);
    std::uniform_real_distribution<double> coordinate(-1.0, 2.0);
    for (std::size_t i = 0; i < kPoints; ++i) {
      const double x = coordinate(random), y = coordinate(random);
      out.xs.push_back(x);
      out.ys.push_back(y);
      out.points.push_back({x, y});
    }
    return out;
  }();
  return p;
}

void count(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
  state.counters["per_eval"] = benchmark::Counter(static_cast<double>(kPoints),
                                                  benchmark::Counter::kIsIterationInvariantRate |
                                                      benchmark::Counter::kInvert);
}

double gmsh_step(double v) { return v >= 0.0 ? 1.0 : 0.0; }
double std_sqrt(double v) { return std::sqrt(v); }

void BM_Muparser(benchmark::State& state) {
  const Points& p = points();
  double x = 0.0, y = 0.0, z = 0.0;
  mu::Parser parser;
  parser.DefineFun("step", gmsh_step);
  parser.DefineFun("sqrt", std_sqrt);
  parser.DefineVar("x", &x);
  parser.DefineVar("y", &y);
  parser.DefineVar("z", &z);
  parser.SetExpr(expression_of(state.range(0)));
  parser.Eval();
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t i = 0; i < kPoints; ++i) {
      x = p.xs[i];
      y = p.ys[i];
      sum += parser.Eval();
    }
    benchmark::DoNotOptimize(sum);
  }
  count(state);
}

void BM_Compiled(benchmark::State& state) {
  const Points& p = points();
  ExpressionOptions options;
  options.powers = static_cast<ExpressionOptions::Powers>(state.range(1));
  const CompiledExpression e = CompiledExpression::compile(expression_of(state.range(0)), {"x", "y", "z"}, options);
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t i = 0; i < kPoints; ++i) {
      const double v[3] = {p.xs[i], p.ys[i], 0.0};
      sum += e.evaluate(v);
    }
    benchmark::DoNotOptimize(sum);
  }
  count(state);
}

void BM_CompiledMany(benchmark::State& state) {
  const Points& p = points();
  ExpressionOptions options;
  options.powers = static_cast<ExpressionOptions::Powers>(state.range(1));
  const CompiledExpression e = CompiledExpression::compile(expression_of(state.range(0)), {"x", "y", "z"}, options);
  std::vector<double> out(kPoints);
  const double* columns[3] = {p.xs.data(), p.ys.data(), nullptr};
  for (auto _ : state) {
    e.evaluate_many(columns, kPoints, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  count(state);
}

void BM_MathEvalField(benchmark::State& state) {
  const Points& p = points();
  const std::unique_ptr<frontmesh::Field> field = frontmesh::make_math_eval_field(expression_of(state.range(0)));
  for (auto _ : state) {
    double sum = 0.0;
    for (const Vec2& q : p.points) sum += field->value(q);
    benchmark::DoNotOptimize(sum);
  }
  count(state);
}

// Second argument of the compiled benchmarks: the power mode (0 Exact, 1 Muparser, 2 Fast).
void modes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"f", "powers"});
  for (std::int64_t f : {5, 6})
    for (std::int64_t mode : {0, 1, 2}) b->Args({f, mode});
}

BENCHMARK(BM_Muparser)->ArgName("f")->Arg(5)->Arg(6);
BENCHMARK(BM_Compiled)->Apply(modes);
BENCHMARK(BM_CompiledMany)->Apply(modes);
BENCHMARK(BM_MathEvalField)->ArgName("f")->Arg(5)->Arg(6);

}  // namespace
