// frontmesh sizing: a compiled evaluator for MathEval size expressions (private to the library).
//
// The mesh size rho(x, y) is evaluated millions of times per mesh, so the expression is compiled
// once into a compact register bytecode and then interpreted by a tight switch loop: no virtual
// calls, no allocation and no mutable state per evaluation (the registers live on the caller's
// stack), so one CompiledExpression may be evaluated from many threads at once. On x86-64 with
// the System V calling convention, evaluate() runs the per-point bytecode translated once into
// machine code instead (expression_native.h: the same operations, the same values, 3.4 to 6
// times faster on the paper's size function (5) by bench_expression); evaluate_many keeps its
// block interpreter.
//
// Compilation: a recursive-descent parser builds a hash-consed expression DAG (identical
// sub-expressions become one node, so `step(0.5-x)` written four times is computed once), folding
// constants as it goes with the very functions the interpreter calls. Exact rewrites follow
// (x*1, x/2^k -> x*2^-k, x-0, --x, literal conditions and operands of && || ?:), then the powers
// with a literal exponent as ExpressionOptions::Powers says. Code generation fuses a*b+c,
// a*b-c, c-a*b and step(a-b) into single instructions (same roundings as the separate
// operations), evaluates `?:` lazily behind jumps when a branch is costly (branch-free select
// otherwise), and a linear-scan allocator maps values onto few registers.
// Register file of one evaluation: [constants | the variables used | temporaries].
//
// Syntax and semantics are those of the muparser 2.3.3 set-up MathEvalField had before it moved
// to this compiler (checked against muparser by tests/expression). Precedence, loosest first:
//   ?:               right-associative; `c ? a : b` is a when c != 0 (NaN counts as true)
//   ||               left; 1 or 0 (NaN is true)
//   &&               left; 1 or 0
//   < > <= >= == !=  left, all one level; 1 or 0
//   + -              left
//   * / %            left; % is fmod
//   unary - +        prefix; looser than ^: -2^2 = -4, 2^-3^2 = 2^(-(3^2)), 0.1*-1 = -0.1
//   ^                right-associative: 2^3^2 = 512
//   numbers, names, f(args), ( )
// Functions: Gmsh's sign (sign(0) = 1) and step (1 for t >= 0, else 0), sqrt abs fabs exp log ln
// log10 log2 sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh floor ceil round rint
// (muparser's: floor(t + 0.5)), fmod Modulo hypot atan2 ArcTan2 pow, variadic min max (NaN
// arguments are skipped, as by fmin/fmax; min(0, -0) = -0 and max(0, -0) = +0, where std::fmin
// leaves the sign open), sum (from +0, left to right) avg; capitalised aliases (Sqrt, Step, ArcSin, ...; the table
// in expression.cpp). Constants pi, Pi, _pi, _e. Whitespace (any character <= 0x20) is ignored.
// Deliberate differences from muparser 2.3.3: asinh acosh atanh log2 are the std:: functions
// (muparser's log formulas lose accuracy: its asinh(-1e9) is -inf) and _pi is pi to the last bit
// (muparser's is 3.141592653589); repeated prefix signs (--x) and a space before an argument list
// (`sin (x)`) are accepted; assignment `x = 1` and top-level comma lists `1, 2` are rejected.
// muparser's optimizer (on in MathEvalField before) also turns x*c, x+c, c-x, x+x and chains of
// them with constants into one x*m + b; that is not reproduced: we compute as written, which
// differs from it in the sign of a zero result (2*x at x = -0: -0 here, +0 there) and in the last
// bits of re-associated chains (2*(3*x+1) there is 6*x+2). Plain forms such as 0.5-x or x+0.05
// give the same values.
// Every error is an InvalidSizeField whose message starts "bad expression at character N: "
// (N counts from 1; one past the end for a premature end).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace frontmesh {

struct ExpressionOptions {
  // How a^n with a literal exponent n is computed. In every mode a^0 = 1 and a^1 = a (exact for
  // every a, NaN included). Exact and Muparser compute a^2 by SquarePow (Muparser: when the base
  // is not a plain variable; Fast multiplies out instead): a*a
  // when Dekker's exact product shows a*a is farther than 0.05 ulp from a rounding tie (0.02 ulp
  // for 2^-16 <= |a| <= 2^16), so that glibc's pow (worst-case error 0.54 ulp as its source
  // states, below 0.512 ulp in that range by the same source's terms) must round to it too;
  // std::pow otherwise. It gives std::pow's values bit for bit at a fraction of the cost (checked by
  // tests/expression against the libm at hand).
  enum class Powers : std::uint8_t {
    // std::pow's values everywhere (SquarePow for a^2): muparser with its optimizer off, bit for bit.
    Exact,
    // As muparser 2.3.3's optimizer, which MathEvalField used: a variable to the power 2, 3, 4 as
    // x*x, (x*x)*x, ((x*x)*x)*x; every other power as std::pow (SquarePow for a^2). Bit for bit
    // what MathEvalField's muparser gave on the shared NACA cases; see the header comment for the
    // optimizer rewrites that are not reproduced.
    Muparser,
    // The fast paths: a^2 -> a*a, a^3 -> a*a*a, a^4 -> (a*a)^2, a^-1 -> 1/a, a^-2 -> 1/(a*a),
    // a^0.5 -> sqrt(a) (with pow's -0 and -inf cases). Each differs from std::pow by at most a few
    // units in the last place (a*a: <= 1 ulp; a*a*a, 1/(a*a): <= 2; (a*a)^2: <= 3).
    Fast,
  };
  Powers powers = Powers::Fast;
  // evaluate() runs machine code translated from the bytecode where the platform allows it
  // (x86-64, System V; expression_native.h), with the interpreter's values; false: always the
  // interpreter (the tests compare the two).
  bool native = true;
};

namespace expression_detail {
// One bytecode instruction: an operation and up to three source registers.
struct Instruction {
  std::uint16_t op = 0;
  std::uint16_t dst = 0;  // destination register, or the jump target of a jump
  std::uint16_t a = 0;
  std::uint16_t b = 0;
  std::uint16_t c = 0;
};
class NativeProgram;
}  // namespace expression_detail

class CompiledExpression {
 public:
  // Parses and compiles `text` over the named variables (e.g. {"x", "y", "z"}); evaluate() then
  // takes their values in this order. Throws InvalidSizeField for a syntax error (with the
  // position), an unknown function or variable, a wrong argument count or an expression too large
  // to compile, and for variable names that are not identifiers or are repeated.
  static CompiledExpression compile(std::string_view text, const std::vector<std::string>& variables,
                                    const ExpressionOptions& options = {});

  // The value at variable_values[0 .. variable_count()). Thread-safe.
  double evaluate(const double* variable_values) const;

  // out[i] = value at (columns[0][i], columns[1][i], ...) for i < n: the same values as evaluate(),
  // computed a block of points per instruction. columns[k] may be null when the expression does
  // not use variable k. Thread-safe.
  void evaluate_many(const double* const* columns, std::size_t n, double* out) const;

  std::size_t variable_count() const { return variable_count_; }
  bool uses_variable(std::size_t k) const;
  // True when the expression does not depend on the variables; constant_value() is then its value.
  bool is_constant() const { return is_constant_; }
  double constant_value() const { return constant_value_; }

  // For tests and benchmarks: the per-point program's length and register count, and a listing.
  std::size_t instruction_count() const { return code_.size(); }
  std::size_t register_count() const { return register_count_; }
  // True when evaluate() runs machine code (see ExpressionOptions::native).
  bool is_native() const { return native_ != nullptr; }
  std::string disassemble() const;

 private:
  using Instruction = expression_detail::Instruction;

  CompiledExpression() = default;

  std::size_t variable_count_ = 0;
  // Registers [0, constants_.size()) hold constants_, the next variable_of_register_.size() ones
  // the variables variable_of_register_[k]; temporaries follow.
  std::vector<double> constants_;
  std::vector<std::uint16_t> variable_of_register_;
  std::vector<Instruction> code_;        // per point; `?:` may jump
  std::size_t register_count_ = 0;
  std::shared_ptr<const expression_detail::NativeProgram> native_;  // code_ as machine code, or null
  std::vector<Instruction> block_code_;  // straight-line (selects only), for evaluate_many
  std::size_t block_register_count_ = 0;
  std::vector<double> block_constants_;  // each constant repeated kBlock times
  bool is_constant_ = false;
  double constant_value_ = 0.0;
};

}  // namespace frontmesh
