// frontmesh sizing: machine code for the per-point program of a CompiledExpression (private to
// the library).
//
// The interpreter spends most of an evaluation decoding and dispatching instructions (about 20
// machine instructions per bytecode instruction). On x86-64 with the System V calling convention
// (Linux and the BSDs), the per-point program is also translated, once, into straight machine code:
// the bytecode's temporaries and variables live in SSE registers where there are enough (in a
// frame in memory otherwise), constants are memory operands, and each arithmetic, comparison,
// select and jump instruction becomes a few SSE2 instructions performing the very IEEE
// operations of the interpreter. Every other operation (pow, sin, min, the square by SquarePow,
// ...) calls a function that computes it with the interpreter's expression, from the same list
// (expression_ops.h). So the values are the interpreter's, bit for bit (tests/expression checks
// both on every operation, on special values and on random expressions); only the bits of a NaN
// result may differ.
//
// The code is written into an anonymous mapping that is then made read-and-execute (never
// writable and executable at once). Where that is refused, on other platforms, or with the
// environment variable FRONTMESH_NATIVE_EXPRESSIONS=0 (a switch for diagnosis: the values and
// the meshes are the same either way), compile() returns null and the interpreter runs; so it
// does for the programs past 4096 alive at once (each is a mapping, and the system limits
// their number). The code is made of fixed instruction templates whose only variable parts are
// register numbers, displacements and the addresses of the library's own functions: nothing of
// the expression's text is ever executed (its constants sit in the data part of the mapping).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "sizing/expression.h"

namespace frontmesh::expression_detail {

class NativeProgram {
 public:
  // variables: the caller's variable values; frame: scratch of register_count doubles.
  using Entry = double (*)(const double* variables, double* frame);

  // Machine code for `code` (the per-point program: registers [0, constants.size()) hold the
  // constants, the next variable_of_register.size() ones the variables, temporaries follow, up
  // to register_count). Null where native code is not available.
  static std::shared_ptr<const NativeProgram> compile(
      const std::vector<Instruction>& code, const std::vector<double>& constants,
      const std::vector<std::uint16_t>& variable_of_register, std::size_t register_count);
  // True where compile() can give code: the platform, and FRONTMESH_NATIVE_EXPRESSIONS is not 0
  // (not whether the system will allow the mapping).
  static bool supported();

  NativeProgram(const NativeProgram&) = delete;
  NativeProgram& operator=(const NativeProgram&) = delete;
  ~NativeProgram();

  double run(const double* variables, double* frame) const { return entry_(variables, frame); }

 private:
  NativeProgram() = default;

  void* mapping_ = nullptr;
  std::size_t bytes_ = 0;
  Entry entry_ = nullptr;
};

}  // namespace frontmesh::expression_detail
