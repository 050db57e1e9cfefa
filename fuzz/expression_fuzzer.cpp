// libFuzzer target: the fuzz bytes as a size expression over x, y, z, compiled twice, to machine
// code (src/sizing/expression_native.h, where the platform has it) and for the interpreter. Both
// must refuse the same texts with the same message, and where they compile they must give the
// same values, bit for bit (NaNs of any sign count as equal), at fixed points that include
// zeros of both signs, infinities, NaN, subnormal and huge values. The first byte picks the
// power mode (ExpressionOptions::Powers).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "expression/muparser_reference.h"
#include "frontmesh/core.h"
#include "sizing/expression.h"

namespace {

using frontmesh::CompiledExpression;
using frontmesh::ExpressionOptions;
using expression_test::same;  // bit for bit, or both NaN


[[noreturn]] void fail(const std::string& text, const std::string& what) {
  std::fprintf(stderr, "expression: %s\n--- text ---\n%s\n", what.c_str(), text.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 4096) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  ExpressionOptions native, interpreted;
  native.powers = interpreted.powers = static_cast<ExpressionOptions::Powers>(data[0] % 3);
  interpreted.native = false;
  const std::vector<std::string> variables = {"x", "y", "z"};
  std::string native_error, interpreted_error;
  CompiledExpression a = CompiledExpression::compile("0", variables), b = a;
  try {
    a = CompiledExpression::compile(text, variables, native);
  } catch (const frontmesh::InvalidSizeField& e) {
    native_error = e.what();
  }
  try {
    b = CompiledExpression::compile(text, variables, interpreted);
  } catch (const frontmesh::InvalidSizeField& e) {
    interpreted_error = e.what();
  }
  if (native_error != interpreted_error)
    fail(text, "the two compilations disagree: '" + native_error + "' against '" +
                   interpreted_error + "'");
  if (!native_error.empty()) return 0;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  const double values[] = {0.0,   -0.0,   1.0,  -1.0,  0.5,  -2.75, 3.25, 1e-310,
                           1e300, -1e300, kInf, -kInf, kNan, 0.1,   7.0};
  for (double x : values) {
    for (double y : {0.0, -0.0, 0.3, -1.5, kNan, kInf, 1e-8}) {
      for (double z : {0.0, 2.0, -0.5}) {
        const double v[3] = {x, y, z};
        const double got = a.evaluate(v), want = b.evaluate(v);
        if (!same(got, want)) {
          char buffer[160];
          std::snprintf(buffer, sizeof buffer, "at (%a, %a, %a): native %a, interpreter %a", x, y,
                        z, got, want);
          fail(text, buffer);
        }
      }
    }
  }
  return 0;
}
