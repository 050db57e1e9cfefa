// CompiledExpression: parser, DAG with folding, code generator, register allocator and the two
// interpreters (one point; a block of points). See expression.h for the language and the design.
#include "sizing/expression.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <system_error>
#include <tuple>

#include <fmt/format.h>

#include "frontmesh/core.h"
#include "sizing/expression_native.h"
#include "sizing/expression_ops.h"

namespace frontmesh {

// The library's pow(a, 2) (expression_ops.h says why the exponent is read from a volatile).
double expression_detail::pow_of_two_exponent(double a) {
  volatile double two = 2.0;
  return std::pow(a, two);
}

namespace {

using namespace expression_detail;

const char* op_name(Op op) {
  switch (op) {
#define FRONTMESH_NAME(name, count, value) \
  case Op::name:                           \
    return #name;
    FRONTMESH_EXPRESSION_OPS(FRONTMESH_NAME)
#undef FRONTMESH_NAME
    case Op::Jump:
      return "Jump";
    case Op::JumpIfZero:
      return "JumpIfZero";
    case Op::Return:
      return "Return";
    case Op::Const:
      return "Const";
    case Op::Var:
      return "Var";
  }
  return "?";
}

double apply(Op op, double a, double b, double c) {
  switch (op) {
#define FRONTMESH_APPLY(name, count, value) \
  case Op::name:                            \
    return (value);
    FRONTMESH_EXPRESSION_OPS(FRONTMESH_APPLY)
#undef FRONTMESH_APPLY
    default:
      break;
  }
  FRONTMESH_ASSERT(!"apply() of a control operation");
  return 0.0;
}

// Ops whose value is exactly 0 or 1, so that (v != 0) is v itself.
bool is_boolean(Op op) {
  switch (op) {
    case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::Eq: case Op::Ne:
    case Op::And: case Op::Or: case Op::Step:
      return true;
    default:
      return false;
  }
}

bool is_commutative(Op op) {
  // IEEE addition and multiplication commute exactly (signed zeros included); so do == != && ||.
  return op == Op::Add || op == Op::Mul || op == Op::Eq || op == Op::Ne || op == Op::And ||
         op == Op::Or;
}

// Rough cost of an operation in simple-arithmetic units, to decide when `?:` is worth a jump.
int op_cost(Op op) {
  switch (op) {
    case Op::Const: case Op::Var:
      return 0;
    case Op::Div: case Op::Sqrt: case Op::SqrtPow: case Op::SquarePow:
      return 3;
    case Op::Pow: case Op::Mod: case Op::Hypot: case Op::Atan2: case Op::Exp: case Op::Log:
    case Op::Log10: case Op::Log2: case Op::Sin: case Op::Cos: case Op::Tan: case Op::Asin:
    case Op::Acos: case Op::Atan: case Op::Sinh: case Op::Cosh: case Op::Tanh: case Op::Asinh:
    case Op::Acosh: case Op::Atanh:
      return 20;
    default:
      return 1;
  }
}

constexpr int kMaxNesting = 256;       // parser recursion (parentheses, signs, powers)
constexpr int kMaxDepth = 1000;        // operations on one path of the DAG (codegen recursion)
constexpr std::size_t kMaxCode = 65535;
constexpr std::size_t kSmallFrame = 64;
constexpr std::size_t kMaxRegisters = 4096;
constexpr std::size_t kBlock = 32;              // points per instruction in evaluate_many
constexpr std::size_t kMaxBlockRegisters = 512;  // else evaluate_many runs point by point
constexpr std::size_t kMaxBlockTemporaries = 96;
constexpr int kLazyBranchCost = 6;  // `?:` branches costing more than this together get jumps

[[noreturn]] void fail_at(std::size_t position, const std::string& message) {
  throw InvalidSizeField(fmt::format("bad expression at character {}: {}", position + 1, message));
}

// ---------------------------------------------------------------------------------------------
// The expression DAG: hash-consed nodes, constant folding and exact rewrites on construction.

struct Node {
  Op op = Op::Const;
  std::int32_t a = -1, b = -1, c = -1;
  double value = 0.0;           // Const
  std::int32_t variable = -1;   // Var
  int depth = 1;
};

class Graph {
 public:
  using Powers = ExpressionOptions::Powers;
  explicit Graph(Powers powers) : powers_(powers) {}

  const Node& operator[](int id) const { return nodes_[static_cast<std::size_t>(id)]; }
  std::size_t size() const { return nodes_.size(); }
  bool is_const(int id) const { return (*this)[id].op == Op::Const; }
  bool is_const(int id, double v) const {
    return is_const(id) && std::memcmp(&nodes_[static_cast<std::size_t>(id)].value, &v, sizeof v) == 0;
  }

  int constant(double v) {
    Node n;
    n.op = Op::Const;
    n.value = v;
    return intern(n);
  }
  int variable(int k) {
    Node n;
    n.op = Op::Var;
    n.variable = k;
    return intern(n);
  }

  int make(Op op, int a, int b = -1, int c = -1) {
    const int count = arity(op);
    if (is_const(a) && (count < 2 || is_const(b)) && (count < 3 || is_const(c)))
      return constant(apply(op, value(a), count >= 2 ? value(b) : 0.0, count >= 3 ? value(c) : 0.0));
    switch (op) {
      case Op::Neg:
        if ((*this)[a].op == Op::Neg) return (*this)[a].a;
        break;
      case Op::Add:  // x + (-0) == x for every x (x + 0 is not: -0 + 0 = +0)
        if (is_const(b, -0.0)) return a;
        if (is_const(a, -0.0)) return b;
        break;
      case Op::Sub:
        if (is_const(b, 0.0)) return a;
        break;
      case Op::Mul:
        if (is_const(b, 1.0)) return a;
        if (is_const(a, 1.0)) return b;
        if (is_const(b, -1.0)) return make(Op::Neg, a);
        if (is_const(a, -1.0)) return make(Op::Neg, b);
        break;
      case Op::Div:
        if (is_const(b, 1.0)) return a;
        if (is_const(b, -1.0)) return make(Op::Neg, a);
        if (is_const(b)) {
          // x / 2^k == x * 2^-k exactly (one rounding of the same real number) when 2^-k is normal.
          int exponent = 0;
          const double mantissa = std::frexp(value(b), &exponent);
          const double reciprocal = 1.0 / value(b);
          if (std::fabs(mantissa) == 0.5 && std::isnormal(value(b)) && std::isnormal(reciprocal))
            return make(Op::Mul, a, constant(reciprocal));
        }
        break;
      case Op::And:
      case Op::Or:
        if (is_const(a)) std::swap(a, b);
        if (is_const(b)) {
          const bool truth = value(b) != 0.0;
          if (op == Op::And && !truth) return constant(0.0);
          if (op == Op::Or && truth) return constant(1.0);
          return make(Op::Ne, a, constant(0.0));
        }
        break;
      case Op::Ne:
        if (is_const(b, 0.0) && is_boolean((*this)[a].op)) return a;
        if (is_const(a, 0.0) && is_boolean((*this)[b].op)) return b;
        break;
      case Op::Select:
        if (is_const(a)) return value(a) != 0.0 ? b : c;
        if (b == c) return b;
        if ((*this)[a].op == Op::Ne && is_const((*this)[a].b, 0.0)) return make(Op::Select, (*this)[a].a, b, c);
        break;
      case Op::Pow:
        return power(a, b);
      default:
        break;
    }
    if (is_commutative(op) && b < a) std::swap(a, b);
    Node n;
    n.op = op;
    n.a = a;
    n.b = count >= 2 ? b : -1;
    n.c = count >= 3 ? c : -1;
    n.depth = 1 + std::max({(*this)[a].depth, count >= 2 ? (*this)[b].depth : 0,
                            count >= 3 ? (*this)[c].depth : 0});
    return intern(n);
  }

 private:
  double value(int id) const { return (*this)[id].value; }

  int power(int base, int exponent) {
    if (is_const(base, 1.0)) return constant(1.0);  // pow(1, y) = 1, even for NaN y
    if (is_const(exponent)) {
      const double e = value(exponent);
      if (e == 0.0) return constant(1.0);  // pow(x, +-0) = 1, even for NaN x
      if (e == 1.0) return base;
      if (powers_ == Powers::Fast) {
        if (e == 2.0) return make(Op::Mul, base, base);
        if (e == 3.0) return make(Op::Mul, make(Op::Mul, base, base), base);
        if (e == 4.0) {
          const int square = make(Op::Mul, base, base);
          return make(Op::Mul, square, square);
        }
        if (e == -1.0) return make(Op::Div, constant(1.0), base);
        if (e == -2.0) return make(Op::Div, constant(1.0), make(Op::Mul, base, base));
        if (e == 0.5) return make(Op::SqrtPow, base);
      } else {
        // muparser's optimizer multiplies out a variable's powers 2 to 4, left to right.
        if (powers_ == Powers::Muparser && (*this)[base].op == Op::Var && (e == 2.0 || e == 3.0 || e == 4.0)) {
          int product = make(Op::Mul, base, base);
          for (double k = 3.0; k <= e; k += 1.0) product = make(Op::Mul, product, base);
          return product;
        }
        if (e == 2.0) return make(Op::SquarePow, base);
      }
    }
    Node n;
    n.op = Op::Pow;
    n.a = base;
    n.b = exponent;
    n.depth = 1 + std::max((*this)[base].depth, (*this)[exponent].depth);
    return intern(n);
  }

  int intern(const Node& n) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &n.value, sizeof bits);
    const Key key{static_cast<std::uint16_t>(n.op), n.a, n.b, n.c, bits, n.variable};
    const auto [it, inserted] = index_.emplace(key, static_cast<int>(nodes_.size()));
    if (inserted) nodes_.push_back(n);
    return it->second;
  }

  using Key = std::tuple<std::uint16_t, std::int32_t, std::int32_t, std::int32_t, std::uint64_t,
                         std::int32_t>;
  Powers powers_;
  std::vector<Node> nodes_;
  std::map<Key, int> index_;
};

// ---------------------------------------------------------------------------------------------
// Lexer and parser.

enum class Tok {
  End, Number, Name, Plus, Minus, Star, Slash, Percent, Caret, Lt, Le, Gt, Ge, Eq, Ne, And, Or,
  Question, Colon, LParen, RParen, Comma
};

struct Token {
  Tok kind = Tok::End;
  std::size_t position = 0;  // 0-based byte offset
  std::string_view text;
  double value = 0.0;
};

enum class Arity { Unary, Binary, Variadic };
enum class Variadic { None, Min, Max, Sum, Avg };

struct FunctionInfo {
  const char* name;
  Arity arity;
  Op op;
  Variadic variadic = Variadic::None;
};

// The names math_eval.cpp defines (with their capitalised aliases) and muparser's own built-ins
// that it does not redefine (asinh acosh atanh log2 ln rint sum avg).
constexpr FunctionInfo kFunctions[] = {
    {"sqrt", Arity::Unary, Op::Sqrt},      {"Sqrt", Arity::Unary, Op::Sqrt},
    {"abs", Arity::Unary, Op::Abs},        {"Abs", Arity::Unary, Op::Abs},
    {"fabs", Arity::Unary, Op::Abs},       {"Fabs", Arity::Unary, Op::Abs},
    {"exp", Arity::Unary, Op::Exp},        {"Exp", Arity::Unary, Op::Exp},
    {"log", Arity::Unary, Op::Log},        {"Log", Arity::Unary, Op::Log},
    {"ln", Arity::Unary, Op::Log},         {"log10", Arity::Unary, Op::Log10},
    {"Log10", Arity::Unary, Op::Log10},    {"log2", Arity::Unary, Op::Log2},
    {"sin", Arity::Unary, Op::Sin},        {"Sin", Arity::Unary, Op::Sin},
    {"cos", Arity::Unary, Op::Cos},        {"Cos", Arity::Unary, Op::Cos},
    {"tan", Arity::Unary, Op::Tan},        {"Tan", Arity::Unary, Op::Tan},
    {"asin", Arity::Unary, Op::Asin},      {"Asin", Arity::Unary, Op::Asin},
    {"ArcSin", Arity::Unary, Op::Asin},    {"acos", Arity::Unary, Op::Acos},
    {"Acos", Arity::Unary, Op::Acos},      {"ArcCos", Arity::Unary, Op::Acos},
    {"atan", Arity::Unary, Op::Atan},      {"Atan", Arity::Unary, Op::Atan},
    {"ArcTan", Arity::Unary, Op::Atan},    {"sinh", Arity::Unary, Op::Sinh},
    {"Sinh", Arity::Unary, Op::Sinh},      {"cosh", Arity::Unary, Op::Cosh},
    {"Cosh", Arity::Unary, Op::Cosh},      {"tanh", Arity::Unary, Op::Tanh},
    {"Tanh", Arity::Unary, Op::Tanh},      {"asinh", Arity::Unary, Op::Asinh},
    {"acosh", Arity::Unary, Op::Acosh},    {"atanh", Arity::Unary, Op::Atanh},
    {"floor", Arity::Unary, Op::Floor},    {"Floor", Arity::Unary, Op::Floor},
    {"ceil", Arity::Unary, Op::Ceil},      {"Ceil", Arity::Unary, Op::Ceil},
    {"round", Arity::Unary, Op::Round},    {"Round", Arity::Unary, Op::Round},
    {"rint", Arity::Unary, Op::Rint},      {"sign", Arity::Unary, Op::Sign},
    {"Sign", Arity::Unary, Op::Sign},      {"step", Arity::Unary, Op::Step},
    {"Step", Arity::Unary, Op::Step},      {"fmod", Arity::Binary, Op::Mod},
    {"Fmod", Arity::Binary, Op::Mod},      {"Modulo", Arity::Binary, Op::Mod},
    {"hypot", Arity::Binary, Op::Hypot},   {"Hypot", Arity::Binary, Op::Hypot},
    {"atan2", Arity::Binary, Op::Atan2},   {"Atan2", Arity::Binary, Op::Atan2},
    {"ArcTan2", Arity::Binary, Op::Atan2}, {"pow", Arity::Binary, Op::Pow},
    {"Pow", Arity::Binary, Op::Pow},       {"min", Arity::Variadic, Op::Min, Variadic::Min},
    {"Min", Arity::Variadic, Op::Min, Variadic::Min},
    {"max", Arity::Variadic, Op::Max, Variadic::Max},
    {"Max", Arity::Variadic, Op::Max, Variadic::Max},
    {"sum", Arity::Variadic, Op::Add, Variadic::Sum},
    {"avg", Arity::Variadic, Op::Add, Variadic::Avg},
};

struct ConstantInfo {
  const char* name;
  double value;
};
constexpr ConstantInfo kConstants[] = {
    {"pi", std::numbers::pi}, {"Pi", std::numbers::pi}, {"_pi", std::numbers::pi}, {"_e", std::numbers::e}};

const FunctionInfo* find_function(std::string_view name) {
  for (const FunctionInfo& f : kFunctions)
    if (name == f.name) return &f;
  return nullptr;
}

const ConstantInfo* find_constant(std::string_view name) {
  for (const ConstantInfo& c : kConstants)
    if (name == c.name) return &c;
  return nullptr;
}

bool is_name_start(char ch) {
  return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || ch == '_';
}
bool is_name_char(char ch) { return is_name_start(ch) || (ch >= '0' && ch <= '9'); }
bool is_digit(char ch) { return ch >= '0' && ch <= '9'; }

class Parser {
 public:
  Parser(std::string_view text, const std::vector<std::string>& variables, Graph& graph)
      : text_(text), variables_(variables), graph_(graph) {}

  int parse() {
    advance();
    if (current_.kind == Tok::End) fail_at(0, "the expression is empty");
    const int root = parse_ternary();
    if (current_.kind != Tok::End) unexpected_after_operand();
    return root;
  }

 private:
  // --- lexer
  void advance() {
    previous_ = current_;
    std::size_t i = next_;
    while (i < text_.size() && text_[i] > 0 && static_cast<unsigned char>(text_[i]) <= 0x20) ++i;
    Token t;
    t.position = i;
    if (i >= text_.size()) {
      t.kind = Tok::End;
      t.text = "the end";
      current_ = t;
      next_ = i;
      return;
    }
    const char ch = text_[i];
    const char next = i + 1 < text_.size() ? text_[i + 1] : '\0';
    std::size_t length = 1;
    if (is_digit(ch) || (ch == '.' && is_digit(next))) {
      length = scan_number(i, t.value);
      t.kind = Tok::Number;
    } else if (is_name_start(ch)) {
      while (i + length < text_.size() && is_name_char(text_[i + length])) ++length;
      t.kind = Tok::Name;
    } else {
      auto two = [&](char second, Tok kind) {
        if (next != second) return false;
        t.kind = kind;
        length = 2;
        return true;
      };
      switch (ch) {
        case '+': t.kind = Tok::Plus; break;
        case '-': t.kind = Tok::Minus; break;
        case '*': t.kind = Tok::Star; break;
        case '/': t.kind = Tok::Slash; break;
        case '%': t.kind = Tok::Percent; break;
        case '^': t.kind = Tok::Caret; break;
        case '?': t.kind = Tok::Question; break;
        case ':': t.kind = Tok::Colon; break;
        case '(': t.kind = Tok::LParen; break;
        case ')': t.kind = Tok::RParen; break;
        case ',': t.kind = Tok::Comma; break;
        case '<': if (!two('=', Tok::Le)) t.kind = Tok::Lt; break;
        case '>': if (!two('=', Tok::Ge)) t.kind = Tok::Gt; break;
        case '=':
          if (!two('=', Tok::Eq))
            fail_at(i, "'=' is not an operator: assignment is not supported ('==' compares)");
          break;
        case '!':
          if (!two('=', Tok::Ne)) fail_at(i, "'!' is not an operator ('!=' compares; there is no 'not')");
          break;
        case '&':
          if (!two('&', Tok::And)) fail_at(i, "'&' is not an operator (did you mean '&&'?)");
          break;
        case '|':
          if (!two('|', Tok::Or)) fail_at(i, "'|' is not an operator (did you mean '||'?)");
          break;
        default:
          if (static_cast<unsigned char>(ch) >= 0x21 && static_cast<unsigned char>(ch) < 0x7f)
            fail_at(i, fmt::format("unexpected character '{}'", ch));
          fail_at(i, fmt::format("unexpected character (byte 0x{:02x})", static_cast<unsigned char>(ch)));
      }
    }
    t.text = text_.substr(i, length);
    current_ = t;
    next_ = i + length;
  }

  // digits [. digits] [(e|E) [+|-] digits], or . digits [exponent]; returns the length.
  std::size_t scan_number(std::size_t start, double& value) const {
    std::size_t i = start;
    while (i < text_.size() && is_digit(text_[i])) ++i;
    if (i < text_.size() && text_[i] == '.') {
      ++i;
      while (i < text_.size() && is_digit(text_[i])) ++i;
    }
    if (i < text_.size() && (text_[i] == 'e' || text_[i] == 'E')) {
      std::size_t j = i + 1;
      if (j < text_.size() && (text_[j] == '+' || text_[j] == '-')) ++j;
      if (j >= text_.size() || !is_digit(text_[j])) {
        std::size_t end = j;
        while (end < text_.size() && is_name_char(text_[end])) ++end;
        fail_at(start, fmt::format("malformed number '{}': the exponent has no digits",
                                   text_.substr(start, end - start)));
      }
      while (j < text_.size() && is_digit(text_[j])) ++j;
      i = j;
    }
    const char* first = text_.data() + start;
    const char* last = text_.data() + i;
    const auto [end, error] = std::from_chars(first, last, value, std::chars_format::general);
    if (error == std::errc::result_out_of_range) {
      // Beyond the largest double (an error) or below half the smallest subnormal (0, as muparser
      // reads it). long double has the range to tell which; past even that, the exponent's sign.
      long double wide = 0.0L;
      const std::string_view lexeme = text_.substr(start, i - start);
      const bool tiny = std::from_chars(first, last, wide, std::chars_format::general).ec == std::errc()
                            ? std::fabs(wide) < 1.0L
                            : lexeme.find_first_of("eE") != std::string_view::npos &&
                                  lexeme[lexeme.find_first_of("eE") + 1] == '-';
      if (!tiny) fail_at(start, fmt::format("number '{}' is too large for a double", lexeme));
      value = 0.0;
    } else if (error != std::errc() || end != last) {
      fail_at(start, fmt::format("malformed number '{}'", text_.substr(start, i - start)));
    }
    return i - start;
  }

  // --- grammar
  struct NestingGuard {
    explicit NestingGuard(Parser& parser) : parser_(parser) {
      if (++parser_.nesting_ > kMaxNesting)
        fail_at(parser_.current_.position,
                fmt::format("the expression is nested too deeply (more than {} levels)", kMaxNesting));
    }
    ~NestingGuard() { --parser_.nesting_; }
    NestingGuard(const NestingGuard&) = delete;
    NestingGuard& operator=(const NestingGuard&) = delete;
    Parser& parser_;
  };

  int checked(int node, const Token& where) const {
    if (graph_[node].depth > kMaxDepth)
      fail_at(where.position,
              fmt::format("the expression is too deep (more than {} nested operations)", kMaxDepth));
    return node;
  }

  int parse_ternary() {
    NestingGuard guard(*this);
    const int condition = parse_binary(1);
    if (current_.kind != Tok::Question) return condition;
    const Token question = current_;
    advance();
    const int then_value = parse_ternary();
    if (current_.kind != Tok::Colon) {
      if (current_.kind == Tok::End)
        fail_at(current_.position,
                fmt::format("the '?' at character {} has no matching ':'", question.position + 1));
      if (starts_operand(current_.kind)) unexpected_after_operand();
      fail_at(current_.position, fmt::format("expected ':' for the '?' at character {}, found '{}'",
                                             question.position + 1, current_.text));
    }
    advance();
    const int else_value = parse_ternary();
    return checked(graph_.make(Op::Select, condition, then_value, else_value), question);
  }

  static int precedence(Tok kind) {
    switch (kind) {
      case Tok::Or: return 1;
      case Tok::And: return 2;
      case Tok::Lt: case Tok::Le: case Tok::Gt: case Tok::Ge: case Tok::Eq: case Tok::Ne: return 3;
      case Tok::Plus: case Tok::Minus: return 4;
      case Tok::Star: case Tok::Slash: case Tok::Percent: return 5;
      default: return 0;
    }
  }

  static Op binary_op(Tok kind) {
    switch (kind) {
      case Tok::Or: return Op::Or;
      case Tok::And: return Op::And;
      case Tok::Lt: return Op::Lt;
      case Tok::Le: return Op::Le;
      case Tok::Gt: return Op::Gt;
      case Tok::Ge: return Op::Ge;
      case Tok::Eq: return Op::Eq;
      case Tok::Ne: return Op::Ne;
      case Tok::Plus: return Op::Add;
      case Tok::Minus: return Op::Sub;
      case Tok::Star: return Op::Mul;
      case Tok::Slash: return Op::Div;
      default: return Op::Mod;
    }
  }

  int parse_binary(int min_precedence) {
    int lhs = parse_unary();
    for (;;) {
      const int p = precedence(current_.kind);
      if (p == 0 || p < min_precedence) return lhs;
      const Token op = current_;
      advance();
      const int rhs = parse_binary(p + 1);
      lhs = checked(graph_.make(binary_op(op.kind), lhs, rhs), op);
    }
  }

  int parse_unary() {
    NestingGuard guard(*this);
    if (current_.kind == Tok::Minus || current_.kind == Tok::Plus) {
      const Token sign = current_;
      advance();
      const int operand = parse_unary();
      return sign.kind == Tok::Minus ? checked(graph_.make(Op::Neg, operand), sign) : operand;
    }
    const int base = parse_primary();
    if (current_.kind != Tok::Caret) return base;
    const Token caret = current_;
    advance();
    const int exponent = parse_unary();  // right-associative, and 2^-3 is allowed
    return checked(graph_.make(Op::Pow, base, exponent), caret);
  }

  int parse_primary() {
    const Token t = current_;
    switch (t.kind) {
      case Tok::Number:
        advance();
        return graph_.constant(t.value);
      case Tok::Name:
        advance();
        if (current_.kind == Tok::LParen) return parse_call(t);
        return resolve_name(t);
      case Tok::LParen: {
        advance();
        const int inner = parse_ternary();
        if (current_.kind != Tok::RParen) {
          if (current_.kind == Tok::End)
            fail_at(current_.position,
                    fmt::format("missing ')' for the '(' at character {}", t.position + 1));
          unexpected_after_operand();
        }
        advance();
        return inner;
      }
      default:
        if (previous_.kind == Tok::End && previous_.text.empty())
          fail_at(t.position, fmt::format("expected an operand, found '{}'", t.text));
        fail_at(t.position, fmt::format("expected an operand after '{}'", previous_.text));
    }
  }

  int resolve_name(const Token& t) const {
    for (std::size_t k = 0; k < variables_.size(); ++k)
      if (t.text == variables_[k]) return graph_.variable(static_cast<int>(k));
    if (const ConstantInfo* c = find_constant(t.text)) return graph_.constant(c->value);
    if (find_function(t.text))
      fail_at(t.position, fmt::format("function '{}' needs its arguments in parentheses", t.text));
    std::string known;
    for (const std::string& v : variables_) known += (known.empty() ? "" : ", ") + v;
    fail_at(t.position, fmt::format("unknown variable '{}' (the variables are {}; the constants pi, Pi, "
                                    "_pi, _e)",
                                    t.text, known.empty() ? std::string("none") : known));
  }

  int parse_call(const Token& name) {
    const FunctionInfo* f = find_function(name.text);
    if (!f) {
      for (const std::string& v : variables_)
        if (name.text == v) fail_at(name.position, fmt::format("'{}' is a variable, not a function", name.text));
      if (find_constant(name.text))
        fail_at(name.position, fmt::format("'{}' is a constant, not a function", name.text));
      fail_at(name.position, fmt::format("unknown function '{}'", name.text));
    }
    const Token open = current_;
    advance();
    std::vector<int> args;
    if (current_.kind != Tok::RParen) {
      for (;;) {
        args.push_back(parse_ternary());
        if (current_.kind == Tok::Comma) {
          advance();
          continue;
        }
        if (current_.kind == Tok::RParen) break;
        if (current_.kind == Tok::End)
          fail_at(current_.position, fmt::format("missing ')' for the arguments of '{}' opened at character {}",
                                                 name.text, open.position + 1));
        unexpected_after_operand();
      }
    }
    advance();
    const std::size_t n = args.size();
    const std::size_t wanted = f->arity == Arity::Unary ? 1 : 2;
    if (f->arity == Arity::Variadic) {
      if (n == 0) fail_at(name.position, fmt::format("'{}' needs at least one argument", name.text));
    } else if (n != wanted) {
      fail_at(name.position, fmt::format("'{}' takes {} argument{}, not {}", name.text, wanted,
                                         wanted == 1 ? "" : "s", n));
    }
    switch (f->arity) {
      case Arity::Unary:
        return checked(graph_.make(f->op, args[0]), name);
      case Arity::Binary:
        return checked(graph_.make(f->op, args[0], args[1]), name);
      case Arity::Variadic:
        break;
    }
    // Left to right, as muparser's loops: min/max fold with fmin/fmax from the first argument;
    // sum starts from 0 (so sum(-0) = +0), avg divides the sum by the count.
    int value = f->variadic == Variadic::Sum || f->variadic == Variadic::Avg
                    ? checked(graph_.make(Op::Add, graph_.constant(0.0), args[0]), name)
                    : args[0];
    for (std::size_t k = 1; k < n; ++k) value = checked(graph_.make(f->op, value, args[k]), name);
    if (f->variadic == Variadic::Avg)
      value = checked(graph_.make(Op::Div, value, graph_.constant(static_cast<double>(n))), name);
    return value;
  }

  static bool starts_operand(Tok kind) {
    return kind == Tok::Number || kind == Tok::Name || kind == Tok::LParen;
  }

  // A complete operand is followed by something that cannot follow it.
  [[noreturn]] void unexpected_after_operand() const {
    const Token& t = current_;
    switch (t.kind) {
      case Tok::RParen:
        fail_at(t.position, "unmatched ')'");
      case Tok::Colon:
        fail_at(t.position, "':' without a matching '?'");
      case Tok::Comma:
        fail_at(t.position, "',' outside a function's argument list");
      default:
        fail_at(t.position, fmt::format("expected an operator after '{}', found '{}'", previous_.text, t.text));
    }
  }

  std::string_view text_;
  const std::vector<std::string>& variables_;
  Graph& graph_;
  std::size_t next_ = 0;
  Token current_;
  Token previous_;  // kind End with empty text before the first token
  int nesting_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Code generation onto virtual registers, then linear-scan allocation.

struct Emitted {
  Op op;
  std::uint32_t dst = 0, a = 0, b = 0, c = 0;  // operands: < fixed_count fixed, else vreg + fixed
};

class CodeGenerator {
 public:
  CodeGenerator(const Graph& graph, const std::vector<int>& uses,
                const std::vector<std::uint32_t>& fixed_register, std::uint32_t fixed_count, bool lazy)
      : graph_(graph), uses_(uses), fixed_register_(fixed_register), fixed_count_(fixed_count),
        lazy_(lazy), memo_(graph.size(), kNone), stamp_(graph.size(), 0) {}

  void run(int root) {
    const std::uint32_t value = generate(root);
    Emitted r{Op::Return};
    r.a = value;
    code_.push_back(r);
  }

  std::vector<Emitted>& code() { return code_; }
  std::uint32_t vreg_count() const { return static_cast<std::uint32_t>(defs_.size()); }

 private:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  std::uint32_t new_vreg() {
    defs_.push_back(0);
    return fixed_count_ + static_cast<std::uint32_t>(defs_.size() - 1);
  }

  void emit(Op op, std::uint32_t dst, std::uint32_t a, std::uint32_t b = 0, std::uint32_t c = 0) {
    Emitted e{op, dst, a, b, c};
    if (dst >= fixed_count_ && op != Op::Jump && op != Op::JumpIfZero) ++defs_[dst - fixed_count_];
    code_.push_back(e);
  }

  void remember(int node, std::uint32_t value) {
    memo_[static_cast<std::size_t>(node)] = value;
    trail_.push_back(node);
  }

  // A Mul (or Sub) node used only here and not computed yet can be fused into its user.
  bool fusable(int node, Op op) const {
    return graph_[node].op == op && uses_[static_cast<std::size_t>(node)] == 1 &&
           memo_[static_cast<std::size_t>(node)] == kNone;
  }

  std::uint32_t generate(int node) {
    const Node& n = graph_[node];
    const std::size_t id = static_cast<std::size_t>(node);
    if (fixed_register_[id] != kNone) return fixed_register_[id];
    if (memo_[id] != kNone) return memo_[id];
    if (n.op == Op::Select) return generate_select(node);

    Op op = n.op;
    int x = n.a, y = n.b, z = n.c;
    if (op == Op::Add && fusable(n.b, Op::Mul)) {
      op = Op::MulAdd, x = graph_[n.b].a, y = graph_[n.b].b, z = n.a;
    } else if (op == Op::Add && fusable(n.a, Op::Mul)) {
      op = Op::MulAdd, x = graph_[n.a].a, y = graph_[n.a].b, z = n.b;
    } else if (op == Op::Sub && fusable(n.a, Op::Mul)) {
      op = Op::MulSub, x = graph_[n.a].a, y = graph_[n.a].b, z = n.b;
    } else if (op == Op::Sub && fusable(n.b, Op::Mul)) {
      op = Op::SubMul, x = graph_[n.b].a, y = graph_[n.b].b, z = n.a;
    } else if (op == Op::Step && fusable(n.a, Op::Sub)) {
      op = Op::StepSub, x = graph_[n.a].a, y = graph_[n.a].b, z = -1;
    }
    const int count = arity(op);
    const std::uint32_t a = generate(x);
    const std::uint32_t b = count >= 2 ? generate(y) : 0;
    const std::uint32_t c = count >= 3 ? generate(z) : 0;
    const std::uint32_t dst = new_vreg();
    emit(op, dst, a, b, c);
    remember(node, dst);
    return dst;
  }

  // Cost of what computing `node` would add now (nodes already available cost nothing); stops
  // counting once past `budget`.
  int cost(int node, int budget) {
    const std::size_t id = static_cast<std::size_t>(node);
    if (fixed_register_[id] != kNone || memo_[id] != kNone || stamp_[id] == stamp_now_) return 0;
    stamp_[id] = stamp_now_;
    const Node& n = graph_[node];
    int total = op_cost(n.op);
    const int count = arity(n.op);
    const int children[3] = {n.a, n.b, n.c};
    for (int k = 0; k < count && total <= budget; ++k) total += cost(children[k], budget - total);
    return total;
  }

  std::uint32_t generate_select(int node) {
    const Node& n = graph_[node];
    const std::uint32_t condition = generate(n.a);
    ++stamp_now_;
    const bool eager = !lazy_ || cost(n.b, kLazyBranchCost) + cost(n.c, kLazyBranchCost) <= kLazyBranchCost;
    if (eager) {
      const std::uint32_t then_value = generate(n.b);
      const std::uint32_t else_value = generate(n.c);
      const std::uint32_t dst = new_vreg();
      emit(Op::Select, dst, condition, then_value, else_value);
      remember(node, dst);
      return dst;
    }
    //      JumpIfZero condition -> else
    //      <then>   dst = then value
    //      Jump -> end
    // else:<else>   dst = else value
    // end:
    const std::uint32_t dst = new_vreg();
    const std::size_t jump_to_else = code_.size();
    emit(Op::JumpIfZero, 0, condition);
    branch(n.b, dst);
    const std::size_t jump_to_end = code_.size();
    emit(Op::Jump, 0, 0);
    code_[jump_to_else].dst = static_cast<std::uint32_t>(code_.size());
    branch(n.c, dst);
    code_[jump_to_end].dst = static_cast<std::uint32_t>(code_.size());
    remember(node, dst);
    return dst;
  }

  // Generates one branch of a lazy `?:` into dst; what it computes is forgotten afterwards (it is
  // not available on the other path).
  void branch(int node, std::uint32_t dst) {
    const std::size_t mark = trail_.size();
    const std::size_t start = code_.size();
    const std::uint32_t value = generate(node);
    const bool single_def = value >= fixed_count_ && defs_[value - fixed_count_] == 1;
    if (code_.size() > start && code_.back().dst == value && single_def && code_.back().op != Op::Jump &&
        code_.back().op != Op::JumpIfZero) {
      // The branch's last instruction computed its value: let it write dst directly.
      --defs_[value - fixed_count_];
      code_.back().dst = dst;
      ++defs_[dst - fixed_count_];
    } else {
      emit(Op::Move, dst, value);
    }
    while (trail_.size() > mark) {
      memo_[static_cast<std::size_t>(trail_.back())] = kNone;
      trail_.pop_back();
    }
  }

  const Graph& graph_;
  const std::vector<int>& uses_;
  const std::vector<std::uint32_t>& fixed_register_;
  std::uint32_t fixed_count_;
  bool lazy_;
  std::vector<std::uint32_t> memo_;  // node -> operand, while available
  std::vector<int> trail_;           // nodes remembered, in order (popped at branch ends)
  std::vector<std::uint32_t> stamp_;
  std::uint32_t stamp_now_ = 0;
  std::vector<int> defs_;  // definitions per vreg
  std::vector<Emitted> code_;
};

// Maps virtual registers onto temporaries [fixed_count, fixed_count + temporaries). A value lives
// from its first definition to its last use in program order; jumps only go forward, so every
// path between those two points stays inside that range and no other value may take the
// register in between. Operands are released before the destination is chosen: every
// instruction reads all its operands before it writes.
std::vector<Instruction> allocate(const std::vector<Emitted>& code, std::uint32_t fixed_count,
                                  std::uint32_t vreg_count, std::size_t& temporaries) {
  constexpr std::uint32_t kUnassigned = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::size_t> last_use(vreg_count, 0);
  auto sources = [](const Emitted& e, std::uint32_t out[3]) {
    int count = 0;
    switch (e.op) {
      case Op::Jump: break;
      case Op::JumpIfZero: case Op::Return: out[count++] = e.a; break;
      default: {
        const int k = arity(e.op);
        out[count++] = e.a;
        if (k >= 2) out[count++] = e.b;
        if (k >= 3) out[count++] = e.c;
      }
    }
    return count;
  };
  for (std::size_t pos = 0; pos < code.size(); ++pos) {
    std::uint32_t src[3];
    const int count = sources(code[pos], src);
    for (int k = 0; k < count; ++k)
      if (src[k] >= fixed_count) last_use[src[k] - fixed_count] = pos;
  }
  std::vector<std::uint32_t> physical(vreg_count, kUnassigned);
  std::set<std::uint32_t> free;
  std::uint32_t used = 0;
  std::vector<Instruction> out;
  out.reserve(code.size());
  auto map = [&](std::uint32_t operand) {
    return static_cast<std::uint16_t>(operand < fixed_count ? operand : physical[operand - fixed_count]);
  };
  for (std::size_t pos = 0; pos < code.size(); ++pos) {
    const Emitted& e = code[pos];
    Instruction in;
    in.op = static_cast<std::uint16_t>(e.op);
    std::uint32_t src[3];
    const int count = sources(e, src);
    if (count >= 1) in.a = map(e.a);
    if (count >= 2) in.b = map(e.b);
    if (count >= 3) in.c = map(e.c);
    for (int k = 0; k < count; ++k) {
      if (src[k] < fixed_count) continue;
      const std::uint32_t v = src[k] - fixed_count;
      if (last_use[v] == pos && physical[v] != kUnassigned) {
        free.insert(physical[v]);
        physical[v] = kUnassigned;  // released once even when read twice (x*x)
      }
    }
    if (e.op == Op::Jump || e.op == Op::JumpIfZero) {
      in.dst = static_cast<std::uint16_t>(e.dst);
    } else if (e.op != Op::Return) {
      const std::uint32_t v = e.dst - fixed_count;
      if (physical[v] == kUnassigned) {
        if (free.empty()) {
          physical[v] = fixed_count + used++;
        } else {
          physical[v] = *free.begin();
          free.erase(free.begin());
        }
      }
      in.dst = static_cast<std::uint16_t>(physical[v]);
      if (last_use[v] < pos) {  // never read (cannot happen for generated code); do not leak it
        free.insert(physical[v]);
        physical[v] = kUnassigned;
      }
    }
    out.push_back(in);
  }
  temporaries = used;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Interpreters.

double interpret(const Instruction* code, double* r) {
  const Instruction* in = code;
  for (;;) {
    switch (static_cast<Op>(in->op)) {
#define FRONTMESH_CASE(name, count, value)                       \
  case Op::name: {                                               \
    [[maybe_unused]] const double a = r[in->a];                  \
    [[maybe_unused]] const double b = count >= 2 ? r[in->b] : 0.0; \
    [[maybe_unused]] const double c = count >= 3 ? r[in->c] : 0.0; \
    r[in->dst] = (value);                                        \
    ++in;                                                        \
    break;                                                       \
  }
      FRONTMESH_EXPRESSION_OPS(FRONTMESH_CASE)
#undef FRONTMESH_CASE
      case Op::Jump:
        in = code + in->dst;
        break;
      case Op::JumpIfZero:
        in = r[in->a] == 0.0 ? code + in->dst : in + 1;
        break;
      case Op::Return:
        return r[in->a];
      default:
        __builtin_unreachable();
    }
  }
}

// One block of kBlock points: lanes[k] points at register k's kBlock values; temporaries are
// writable. The program is straight-line.
void interpret_block(const Instruction* code, const double* const* lanes, double* temporaries,
                     std::size_t first_temporary, double* out) {
  for (const Instruction* in = code;; ++in) {
    const Op op = static_cast<Op>(in->op);
    if (op == Op::Return) {
      std::memcpy(out, lanes[in->a], kBlock * sizeof(double));
      return;
    }
    double* o = temporaries + (in->dst - first_temporary) * kBlock;
    switch (op) {
#define FRONTMESH_CASE(name, count, value)                          \
  case Op::name: {                                                  \
    const double* pa = lanes[in->a];                                \
    [[maybe_unused]] const double* pb = lanes[count >= 2 ? in->b : in->a]; \
    [[maybe_unused]] const double* pc = lanes[count >= 3 ? in->c : in->a]; \
    for (std::size_t i = 0; i < kBlock; ++i) {                      \
      [[maybe_unused]] const double a = pa[i];                      \
      [[maybe_unused]] const double b = count >= 2 ? pb[i] : 0.0;   \
      [[maybe_unused]] const double c = count >= 3 ? pc[i] : 0.0;   \
      o[i] = (value);                                               \
    }                                                               \
    break;                                                          \
  }
      FRONTMESH_EXPRESSION_OPS(FRONTMESH_CASE)
#undef FRONTMESH_CASE
      default:
        __builtin_unreachable();
    }
  }
}

std::string register_name(std::uint16_t reg, std::size_t constants, std::size_t variables) {
  if (reg < constants) return fmt::format("c{}", reg);
  if (reg < constants + variables) return fmt::format("v{}", reg - constants);
  return fmt::format("t{}", reg - constants - variables);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

CompiledExpression CompiledExpression::compile(std::string_view text,
                                               const std::vector<std::string>& variables,
                                               const ExpressionOptions& options) {
  for (std::size_t k = 0; k < variables.size(); ++k) {
    const std::string& v = variables[k];
    if (v.empty() || !is_name_start(v[0]) || !std::all_of(v.begin(), v.end(), is_name_char))
      throw InvalidSizeField(fmt::format("expression variable '{}' is not a name", v));
    if (std::find(variables.begin(), variables.begin() + static_cast<std::ptrdiff_t>(k), v) !=
        variables.begin() + static_cast<std::ptrdiff_t>(k))
      throw InvalidSizeField(fmt::format("expression variable '{}' is listed twice", v));
  }
  if (variables.size() > std::numeric_limits<std::uint16_t>::max())
    throw InvalidSizeField("an expression takes at most 65535 variables");

  Graph graph(options.powers);
  Parser parser(text, variables, graph);
  const int root = parser.parse();

  CompiledExpression e;
  e.variable_count_ = variables.size();

  // Reachable nodes, their use counts, and the fixed registers: constants then variables, each in
  // order of first appearance (depth first, left to right).
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<int> uses(graph.size(), 0);
  std::vector<char> seen(graph.size(), 0);
  std::vector<int> constants, variable_nodes;
  std::vector<int> stack{root};
  seen[static_cast<std::size_t>(root)] = 1;
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    const Node& n = graph[id];
    if (n.op == Op::Const) constants.push_back(id);
    if (n.op == Op::Var) variable_nodes.push_back(id);
    const int count = arity(n.op);
    const int children[3] = {n.a, n.b, n.c};
    for (int k = count; k-- > 0;) {
      const std::size_t child = static_cast<std::size_t>(children[k]);
      ++uses[child];
      if (!seen[child]) {
        seen[child] = 1;
        stack.push_back(children[k]);
      }
    }
  }
  std::sort(variable_nodes.begin(), variable_nodes.end(),
            [&](int p, int q) { return graph[p].variable < graph[q].variable; });
  std::vector<std::uint32_t> fixed(graph.size(), kNone);
  for (int id : constants) {
    fixed[static_cast<std::size_t>(id)] = static_cast<std::uint32_t>(e.constants_.size());
    e.constants_.push_back(graph[id].value);
  }
  for (int id : variable_nodes) {
    fixed[static_cast<std::size_t>(id)] =
        static_cast<std::uint32_t>(e.constants_.size() + e.variable_of_register_.size());
    e.variable_of_register_.push_back(static_cast<std::uint16_t>(graph[id].variable));
  }
  const std::uint32_t fixed_count =
      static_cast<std::uint32_t>(e.constants_.size() + e.variable_of_register_.size());
  e.is_constant_ = graph[root].op == Op::Const;
  e.constant_value_ = e.is_constant_ ? graph[root].value : 0.0;

  auto too_large = [&](std::size_t registers, std::size_t instructions) {
    return registers > kMaxRegisters || instructions > kMaxCode;
  };
  {
    CodeGenerator generator(graph, uses, fixed, fixed_count, /*lazy=*/true);
    generator.run(root);
    std::size_t temporaries = 0;
    e.code_ = allocate(generator.code(), fixed_count, generator.vreg_count(), temporaries);
    e.register_count_ = fixed_count + temporaries;
    if (too_large(e.register_count_, e.code_.size()))
      throw InvalidSizeField(fmt::format("expression \"{}\" is too large to compile ({} registers, {} "
                                         "instructions; at most {} and {})",
                                         text, e.register_count_, e.code_.size(), kMaxRegisters, kMaxCode));
  }
  if (options.native && !e.is_constant_)
    e.native_ = expression_detail::NativeProgram::compile(e.code_, e.constants_, e.variable_of_register_,
                                                          e.register_count_);
  {
    CodeGenerator generator(graph, uses, fixed, fixed_count, /*lazy=*/false);
    generator.run(root);
    std::size_t temporaries = 0;
    std::vector<Instruction> block = allocate(generator.code(), fixed_count, generator.vreg_count(), temporaries);
    if (fixed_count + temporaries <= kMaxBlockRegisters && temporaries <= kMaxBlockTemporaries &&
        block.size() <= kMaxCode) {
      e.block_code_ = std::move(block);
      e.block_register_count_ = fixed_count + temporaries;
      e.block_constants_.resize(e.constants_.size() * kBlock);
      for (std::size_t k = 0; k < e.constants_.size(); ++k)
        std::fill_n(e.block_constants_.begin() + static_cast<std::ptrdiff_t>(k * kBlock), kBlock, e.constants_[k]);
    }
  }
  return e;
}

bool CompiledExpression::uses_variable(std::size_t k) const {
  return std::find(variable_of_register_.begin(), variable_of_register_.end(), k) !=
         variable_of_register_.end();
}

double CompiledExpression::evaluate(const double* variable_values) const {
  if (is_constant_) return constant_value_;
  // r: the register file. The machine code keeps its constants and most values elsewhere and
  // uses r as its frame for the rest (uninitialised: it writes a slot before it reads it).
  auto run = [&](double* r) {
    if (native_) return native_->run(variable_values, r);
    const std::size_t constants = constants_.size();
    std::copy_n(constants_.data(), constants, r);
    for (std::size_t k = 0; k < variable_of_register_.size(); ++k)
      r[constants + k] = variable_values[variable_of_register_[k]];
    return interpret(code_.data(), r);
  };
  if (register_count_ <= kSmallFrame) {
    double r[kSmallFrame];
    return run(r);
  }
  std::array<double, kMaxRegisters> r;
  return run(r.data());
}

void CompiledExpression::evaluate_many(const double* const* columns, std::size_t n, double* out) const {
  if (is_constant_) {
    std::fill_n(out, n, constant_value_);
    return;
  }
  const std::size_t constants = constants_.size();
  const std::size_t variables = variable_of_register_.size();
  std::size_t i = 0;
  if (!block_code_.empty()) {
    const std::size_t first_temporary = constants + variables;
    const double* lanes[kMaxBlockRegisters];
    double temporaries[kMaxBlockTemporaries * kBlock];
    for (std::size_t k = 0; k < constants; ++k) lanes[k] = block_constants_.data() + k * kBlock;
    for (std::size_t k = first_temporary; k < block_register_count_; ++k)
      lanes[k] = temporaries + (k - first_temporary) * kBlock;
    for (; i + kBlock <= n; i += kBlock) {
      for (std::size_t k = 0; k < variables; ++k) lanes[constants + k] = columns[variable_of_register_[k]] + i;
      interpret_block(block_code_.data(), lanes, temporaries, first_temporary, out + i);
    }
  }
  double point[kSmallFrame];
  if (variable_count_ <= kSmallFrame) {
    for (; i < n; ++i) {
      for (std::size_t k = 0; k < variables; ++k)
        point[variable_of_register_[k]] = columns[variable_of_register_[k]][i];
      out[i] = evaluate(point);
    }
    return;
  }
  std::vector<double> wide(variable_count_, 0.0);  // only for expressions over > 64 variables
  for (; i < n; ++i) {
    for (std::size_t k = 0; k < variables; ++k)
      wide[variable_of_register_[k]] = columns[variable_of_register_[k]][i];
    out[i] = evaluate(wide.data());
  }
}

std::string CompiledExpression::disassemble() const {
  const std::size_t constants = constants_.size();
  const std::size_t variables = variable_of_register_.size();
  std::string s;
  for (std::size_t k = 0; k < constants; ++k) s += fmt::format("c{} = {:.17g}\n", k, constants_[k]);
  for (std::size_t k = 0; k < variables; ++k)
    s += fmt::format("v{} = variable {}\n", k, variable_of_register_[k]);
  auto name = [&](std::uint16_t reg) { return register_name(reg, constants, variables); };
  for (std::size_t pos = 0; pos < code_.size(); ++pos) {
    const Instruction& in = code_[pos];
    const Op op = static_cast<Op>(in.op);
    s += fmt::format("{:4}  ", pos);
    switch (op) {
      case Op::Jump:
        s += fmt::format("Jump {}\n", in.dst);
        break;
      case Op::JumpIfZero:
        s += fmt::format("JumpIfZero {} {}\n", name(in.a), in.dst);
        break;
      case Op::Return:
        s += fmt::format("Return {}\n", name(in.a));
        break;
      default: {
        const int count = arity(op);
        s += fmt::format("{} = {} {}", name(in.dst), op_name(op), name(in.a));
        if (count >= 2) s += fmt::format(" {}", name(in.b));
        if (count >= 3) s += fmt::format(" {}", name(in.c));
        s += '\n';
      }
    }
  }
  return s;
}

}  // namespace frontmesh
