// frontmesh sizing: the operations of the expression bytecode (private to the library), shared
// by the compiler and interpreters (expression.cpp) and the native code generator
// (expression_native.cpp), so that every one of them computes an operation by the same code.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace frontmesh::expression_detail {

// pow(a, 0.5) as a square root: pow gives +0 for -0 and +inf for -inf, where sqrt gives -0 and NaN.
inline double sqrt_pow(double a) { return a == -INFINITY ? INFINITY : std::sqrt(a) + 0.0; }

// pow(a, 2) bit for bit, mostly without calling pow. p = a*a is the double nearest a^2; Dekker's
// exact product gives its error e (a^2 = p + e exactly, no fused multiply-add: the library is
// built with -ffp-contract=off). The only other double pow could return is p's neighbour on e's
// side, at (gap - |e|) from a^2. glibc's pow (since 2.28, Arm's optimized routines) states its
// worst-case error as 0.54 ulp, made of exp's 0.509 ulp (0.511 without FMA) and log's relative
// error 1.3 * 2^-68 (1.5 * 2^-68) times |y log x| 2^53, which it bounds by 1024 ln 2. Here y = 2,
// and for 2^-16 <= |a| <= 2^16, |2 ln a| <= 32 ln 2, so that second part is below 0.001 ulp and
// the error below 0.512 ulp: while |e| stays below 0.48 of the gap the neighbour is out of reach
// and pow(a, 2) is p (elsewhere 0.45, from the 0.54 bound). On the NACA fields one square in 16
// falls back to pow (100,659 of 1.62 million at 1e5 triangles; one in 7 with 0.45). (Checked on
// 50 million values of that range: pow(a, 2) != a*a on 42,806 of them, all with |e| at 0.4916 of
// the gap or more; tests/expression checks SquarePow against the libm at hand, in the window
// between 0.45 and 0.48 too.) Near a tie, and for magnitudes where the split could overflow or
// the error underflow, pow itself decides.
// The library's pow(a, 2): g++ rewrites a literal std::pow(a, 2.0) as a*a, even without
// -ffast-math, so the exponent is read from a volatile.
double pow_of_two_exponent(double a);

// square_pow's constants, by name (the native code generator performs the same steps).
struct SquarePowConstants {
  static constexpr double kLowest = 0x1p-400;   // outside [kLowest, kHighest]: pow
  static constexpr double kHighest = 0x1p+400;
  static constexpr double kSplit = 134217729.0;  // 2^27 + 1
  static constexpr std::uint64_t kExponentBits = 0x7ff0000000000000ULL;
  static constexpr double kHalfGap = 0x1p-53;
  static constexpr double kGap = 0x1p-52;
  static constexpr double kTrustedLow = 0x1p-16;  // where glibc's terms bound pow's error by 0.512 ulp
  static constexpr double kTrustedHigh = 0x1p+16;
  static constexpr double kTrustedLimit = 0.48;
  static constexpr double kLimit = 0.45;
};

inline double square_pow(double a) {
  using K = SquarePowConstants;
  const double p = a * a;
  const double m = std::fabs(a);
  if (!(m >= K::kLowest && m <= K::kHighest)) return pow_of_two_exponent(a);  // also 0, NaN, infinities
  const double c = K::kSplit * m;
  const double high = c - (c - m);
  const double low = m - high;
  const double e = ((high * high - p) + 2.0 * high * low) + low * low;
  std::uint64_t bits = 0;
  std::memcpy(&bits, &p, sizeof bits);
  const std::uint64_t binade_bits = bits & K::kExponentBits;
  double binade = 0.0;  // the power of two at or below p
  std::memcpy(&binade, &binade_bits, sizeof binade);
  // The gap to the neighbour on e's side: half as wide below a power of two.
  const double gap = (p == binade && e < 0.0 ? K::kHalfGap : K::kGap) * binade;
  const double limit = m >= K::kTrustedLow && m <= K::kTrustedHigh ? K::kTrustedLimit : K::kLimit;
  if (std::fabs(e) < limit * gap) return p;
  return pow_of_two_exponent(a);
}

// min and max skip NaN arguments like fmin/fmax, and of two zeros give -0 and +0 respectively
// (IEEE 754-2019 minimumNumber/maximumNumber). std::fmin leaves the zero case open, and g++ treats
// it as commutative, so its sign there depends on how a call happens to be compiled.
inline double min_number(double a, double b) {
  if (a < b) return a;
  if (b < a) return b;
  if (a == b) return std::signbit(a) ? a : b;
  return std::isnan(a) ? b : a;
}
inline double max_number(double a, double b) {
  if (a > b) return a;
  if (b > a) return b;
  if (a == b) return std::signbit(a) ? b : a;
  return std::isnan(a) ? b : a;
}

// Every value-producing operation: name, number of source operands (a, b, c), value. The folder
// and both interpreters expand this one list, so a folded constant is computed by the same code
// as the evaluated one.
#define FRONTMESH_EXPRESSION_OPS(X)                      \
  X(Add, 2, a + b)                                        \
  X(Sub, 2, a - b)                                        \
  X(Mul, 2, a * b)                                        \
  X(Div, 2, a / b)                                        \
  X(Pow, 2, std::pow(a, b))                               \
  X(Mod, 2, std::fmod(a, b))                              \
  X(Lt, 2, a < b ? 1.0 : 0.0)                             \
  X(Le, 2, a <= b ? 1.0 : 0.0)                            \
  X(Gt, 2, a > b ? 1.0 : 0.0)                             \
  X(Ge, 2, a >= b ? 1.0 : 0.0)                            \
  X(Eq, 2, a == b ? 1.0 : 0.0)                            \
  X(Ne, 2, a != b ? 1.0 : 0.0)                            \
  X(And, 2, (a != 0.0) && (b != 0.0) ? 1.0 : 0.0)         \
  X(Or, 2, (a != 0.0) || (b != 0.0) ? 1.0 : 0.0)          \
  X(Min, 2, min_number(a, b))                             \
  X(Max, 2, max_number(a, b))                             \
  X(Hypot, 2, std::hypot(a, b))                           \
  X(Atan2, 2, std::atan2(a, b))                           \
  X(StepSub, 2, a - b >= 0.0 ? 1.0 : 0.0)                 \
  X(MulAdd, 3, a * b + c)                                 \
  X(MulSub, 3, a * b - c)                                 \
  X(SubMul, 3, c - a * b)                                 \
  X(Select, 3, a != 0.0 ? b : c)                          \
  X(Move, 1, a)                                           \
  X(Neg, 1, -a)                                           \
  X(Sqrt, 1, std::sqrt(a))                                \
  X(SqrtPow, 1, sqrt_pow(a))                              \
  X(SquarePow, 1, square_pow(a))                          \
  X(Abs, 1, std::fabs(a))                                 \
  X(Sign, 1, a >= 0.0 ? 1.0 : -1.0)                       \
  X(Step, 1, a >= 0.0 ? 1.0 : 0.0)                        \
  X(Floor, 1, std::floor(a))                              \
  X(Ceil, 1, std::ceil(a))                                \
  X(Round, 1, std::round(a))                              \
  X(Rint, 1, std::floor(a + 0.5))                         \
  X(Exp, 1, std::exp(a))                                  \
  X(Log, 1, std::log(a))                                  \
  X(Log10, 1, std::log10(a))                              \
  X(Log2, 1, std::log2(a))                                \
  X(Sin, 1, std::sin(a))                                  \
  X(Cos, 1, std::cos(a))                                  \
  X(Tan, 1, std::tan(a))                                  \
  X(Asin, 1, std::asin(a))                                \
  X(Acos, 1, std::acos(a))                                \
  X(Atan, 1, std::atan(a))                                \
  X(Sinh, 1, std::sinh(a))                                \
  X(Cosh, 1, std::cosh(a))                                \
  X(Tanh, 1, std::tanh(a))                                \
  X(Asinh, 1, std::asinh(a))                              \
  X(Acosh, 1, std::acosh(a))                              \
  X(Atanh, 1, std::atanh(a))

enum class Op : std::uint16_t {
#define FRONTMESH_ENUM(name, arity, value) name,
  FRONTMESH_EXPRESSION_OPS(FRONTMESH_ENUM)
#undef FRONTMESH_ENUM
  Jump,        // to instruction dst
  JumpIfZero,  // to instruction dst when register a == 0 (NaN does not jump)
  Return,      // register a
  Const,       // graph only
  Var,         // graph only
};

inline int arity(Op op) {
  switch (op) {
#define FRONTMESH_ARITY(name, count, value) \
  case Op::name:                            \
    return count;
    FRONTMESH_EXPRESSION_OPS(FRONTMESH_ARITY)
#undef FRONTMESH_ARITY
    default:
      return 0;
  }
}

}  // namespace frontmesh::expression_detail
