// NativeProgram: the per-point bytecode of a CompiledExpression as x86-64 machine code. See
// expression_native.h.
#include "sizing/expression_native.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "frontmesh/core.h"
#include "sizing/expression_ops.h"

#if defined(__x86_64__) && !defined(_WIN32)
#include <sys/mman.h>
#include <unistd.h>
#define FRONTMESH_NATIVE_X86_64 1
#endif

namespace frontmesh::expression_detail {

#if FRONTMESH_NATIVE_X86_64

namespace {

// The operations computed by a call: a function per operation, with the interpreter's
// expression for its value (System V: the operands in xmm0, xmm1, xmm2, the value in xmm0).
using Helper = double (*)(double, double, double);

Helper helper_of(Op op) {
  switch (op) {
#define FRONTMESH_HELPER(name, count, value)                                              \
  case Op::name:                                                                          \
    return [](double a, [[maybe_unused]] double b, [[maybe_unused]] double c) -> double { \
      return (value);                                                                     \
    };
    FRONTMESH_EXPRESSION_OPS(FRONTMESH_HELPER)
#undef FRONTMESH_HELPER
    default:
      return nullptr;
  }
}

// Programs alive (mappings), and the most at once.
std::atomic<int> live_programs{0};
constexpr int kMaxPrograms = 4096;

// General-purpose registers by their encoding numbers.
constexpr int kRdi = 7;   // first argument: the variables (read in the prologue only)
constexpr int kRbx = 3;   // the frame (from the second argument; callee-saved)
constexpr int kR15 = 15;  // the data: masks and constants (callee-saved)

// SSE registers: xmm0-xmm4 scratch (xmm0-xmm2 also a call's operands), xmm5-xmm15 homes of the
// most used variables and temporaries.
constexpr int kFirstHome = 5;
constexpr int kHomes = 11;

// The data in front of the code: 16-byte masks for the packed logical operations, then the
// constants.
constexpr std::int32_t kSignMask = 0;
constexpr std::int32_t kAbsMask = 16;
constexpr std::int32_t kOne = 32;
constexpr std::int32_t kMinusOne = 48;
constexpr std::int32_t kExponentMask = 64;
// SquarePow's constants (expression_ops.h), 8 bytes each.
constexpr std::int32_t kLowest = 80, kHighest = 88, kSplit = 96, kTwo = 104, kHalfGap = 112,
                       kGap = 120, kTrustedLow = 128, kTrustedHigh = 136, kTrustedLimit = 144,
                       kLimit = 152;
constexpr std::int32_t kConstants = 160;

// An operand: an SSE register, or 8 bytes at base + disp.
struct Loc {
  bool in_register = false;
  int reg = 0;  // the SSE register, or the base register
  std::int32_t disp = 0;
};
Loc xmm(int n) {
  return {true, n, 0};
}
Loc memory(int base, std::int32_t disp) {
  return {false, base, disp};
}

// SSE instruction prefixes and opcodes (after 0F).
constexpr std::uint8_t kF2 = 0xF2, k66 = 0x66;
constexpr std::uint8_t kMovLoad = 0x10, kMovStore = 0x11, kMovapd = 0x28, kSqrt = 0x51, kAnd = 0x54,
                       kAndNot = 0x55, kOr = 0x56, kXor = 0x57, kAdd = 0x58, kMul = 0x59,
                       kSub = 0x5C, kDiv = 0x5E, kCmp = 0xC2, kUcomi = 0x2E;
// cmpsd predicates.
constexpr int kEq = 0, kLt = 1, kLe = 2, kNeq = 4;
// jcc rel32 condition codes (after 0F).
constexpr std::uint8_t kBelow = 0x82, kAboveOrEqual = 0x83, kEqual = 0x84, kNotEqual = 0x85,
                       kAbove = 0x87, kParity = 0x8A;

class Emitter {
 public:
  std::vector<std::uint8_t> bytes;

  void byte(unsigned b) { bytes.push_back(static_cast<std::uint8_t>(b)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) byte((v >> (8 * i)) & 0xFF);
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) byte((v >> (8 * i)) & 0xFF);
  }

  // [prefix] [REX] 0F op ModRM [disp8 | disp32] [imm8]: reg is an SSE register, rm an operand.
  void sse(std::uint8_t prefix, std::uint8_t op, int reg, const Loc& rm, int imm8 = -1) {
    if (prefix) byte(prefix);
    const int r = rm.reg;
    const unsigned rex = 0x40 | ((reg & 8) ? 4u : 0u) | ((r & 8) ? 1u : 0u);
    if (rex != 0x40) byte(rex);
    byte(0x0F);
    byte(op);
    const unsigned fields = static_cast<unsigned>(((reg & 7) << 3) | (r & 7));
    if (rm.in_register) {
      byte(0xC0 | fields);
    } else if (rm.disp >= -128 && rm.disp <= 127) {
      byte(0x40 | fields);  // [base + disp8]; the bases used (rbx, rdi, r15) need no SIB byte
      byte(static_cast<std::uint8_t>(rm.disp));
    } else {
      byte(0x80 | fields);  // [base + disp32]
      u32(static_cast<std::uint32_t>(rm.disp));
    }
    if (imm8 >= 0) byte(static_cast<unsigned>(imm8));
  }

  void load(int x, const Loc& from) {
    if (from.in_register) {
      if (from.reg != x) sse(k66, kMovapd, x, from);
    } else {
      sse(kF2, kMovLoad, x, from);
    }
  }
  void store(const Loc& to, int x) {
    if (to.in_register) {
      if (to.reg != x) sse(k66, kMovapd, to.reg, xmm(x));
    } else {
      sse(kF2, kMovStore, x, to);
    }
  }
  void zero(int x) { sse(k66, kXor, x, xmm(x)); }

  // rel32 jumps; the displacement is filled in later (returns its position).
  std::size_t jump() {
    byte(0xE9);
    u32(0);
    return bytes.size() - 4;
  }
  // jcc rel32 (cc: one of the condition codes above).
  std::size_t jump_if(std::uint8_t cc) {
    byte(0x0F);
    byte(cc);
    u32(0);
    return bytes.size() - 4;
  }
  void land(std::size_t at) { patch(at, bytes.size()); }  // a jump emitted before lands here
  void patch(std::size_t at, std::size_t target) {
    const std::int32_t rel = static_cast<std::int32_t>(static_cast<std::int64_t>(target) -
                                                       static_cast<std::int64_t>(at + 4));
    std::memcpy(bytes.data() + at, &rel, 4);
  }
};

struct Program {
  const std::vector<Instruction>& code;
  std::size_t constants;
  std::size_t variables;
  std::size_t registers;
  std::vector<int> home;  // by register: its home's index (xmm kFirstHome + index), or -1

  bool is_value(Op op) const { return op != Op::Jump && op != Op::JumpIfZero && op != Op::Return; }

  // Calls f(register) for each register instruction `in` reads.
  template <class F>
  void for_sources(const Instruction& in, F&& f) const {
    const Op op = static_cast<Op>(in.op);
    if (op == Op::Jump) return;
    if (op == Op::JumpIfZero || op == Op::Return) {
      f(in.a);
      return;
    }
    const int count = arity(op);
    if (count >= 1) f(in.a);
    if (count >= 2) f(in.b);
    if (count >= 3) f(in.c);
  }

  Loc loc(std::uint16_t reg) const {
    if (reg < constants) return memory(kR15, kConstants + 8 * static_cast<std::int32_t>(reg));
    if (home[reg] >= 0) return xmm(kFirstHome + home[reg]);
    return memory(kRbx, 8 * static_cast<std::int32_t>(reg));
  }
};

// The homes: the variables and temporaries used most (ties: the lower register).
std::vector<int> assign_homes(const Program& p) {
  std::vector<std::size_t> count(p.registers, 0);
  for (std::size_t k = p.constants; k < p.constants + p.variables; ++k) ++count[k];
  for (const Instruction& in : p.code) {
    if (p.is_value(static_cast<Op>(in.op))) ++count[in.dst];
    p.for_sources(in, [&](std::uint16_t r) { ++count[r]; });
  }
  std::vector<std::size_t> order;
  for (std::size_t k = p.constants; k < p.registers; ++k) {
    if (count[k] > 0) order.push_back(k);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return count[x] > count[y]; });
  std::vector<int> home(p.registers, -1);
  for (std::size_t i = 0; i < order.size() && i < static_cast<std::size_t>(kHomes); ++i)
    home[order[i]] = static_cast<int>(i);
  return home;
}

// For each instruction, the homes whose values are still read after it (bit h: home h).
std::vector<std::uint16_t> live_after(const Program& p) {
  const std::size_t n = p.code.size();
  std::vector<std::uint16_t> in_mask(n + 1, 0), out_mask(n, 0);
  auto bit = [&](std::uint16_t r) -> std::uint16_t {
    return r < p.registers && p.home[r] >= 0 ? static_cast<std::uint16_t>(1u << p.home[r]) : 0;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = n; i-- > 0;) {
      const Instruction& in = p.code[i];
      const Op op = static_cast<Op>(in.op);
      std::uint16_t out = 0;
      if (op == Op::Jump) {
        out = in_mask[in.dst];
      } else if (op == Op::JumpIfZero) {
        out = static_cast<std::uint16_t>(in_mask[i + 1] | in_mask[in.dst]);
      } else if (op != Op::Return) {
        out = in_mask[i + 1];
      }
      std::uint16_t live = out;
      if (p.is_value(op)) live = static_cast<std::uint16_t>(live & ~bit(in.dst));
      p.for_sources(in, [&](std::uint16_t r) { live = static_cast<std::uint16_t>(live | bit(r)); });
      if (out != out_mask[i] || live != in_mask[i]) {
        out_mask[i] = out;
        in_mask[i] = live;
        changed = true;
      }
    }
  }
  return out_mask;
}

// A call of function(a[, b[, c]]), its value in x0. The homes read later (live) are kept in
// their frame slots across it (every SSE register is the callee's to change).
void emit_call(Emitter& e, const Program& p, const Instruction& in, std::uint16_t live,
               std::uintptr_t function, int count) {
  const std::uint16_t keep =
      static_cast<std::uint16_t>(live & ~(p.home[in.dst] >= 0 ? (1u << p.home[in.dst]) : 0u));
  std::vector<std::uint16_t> kept;
  for (std::size_t r = p.constants; r < p.registers; ++r) {
    if (p.home[r] >= 0 && (keep >> p.home[r]) & 1u) kept.push_back(static_cast<std::uint16_t>(r));
  }
  for (std::uint16_t r : kept) e.store(memory(kRbx, 8 * r), kFirstHome + p.home[r]);
  e.load(0, p.loc(in.a));
  if (count >= 2) e.load(1, p.loc(in.b));
  if (count >= 3) e.load(2, p.loc(in.c));
  e.byte(0x48), e.byte(0xB8);  // mov rax, imm64
  e.u64(function);
  e.byte(0xFF), e.byte(0xD0);  // call rax
  for (std::uint16_t r : kept) e.load(kFirstHome + p.home[r], memory(kRbx, 8 * r));
}

void emit_epilogue(Emitter& e) {
  e.byte(0x48), e.byte(0x83), e.byte(0xC4), e.byte(0x08);  // add rsp, 8
  e.byte(0x41), e.byte(0x5F);                              // pop r15
  e.byte(0x5B);                                            // pop rbx
  e.byte(0xC3);                                            // ret
}

// The machine code; data_address_at: where the data's address is to be written (8 bytes).
Emitter emit(const Program& p, const std::vector<std::uint16_t>& variable_of_register,
             std::size_t& data_address_at) {
  Emitter e;
  // Prologue: endbr64 (a no-op where indirect branch tracking is off); push rbx; push r15;
  // sub rsp, 8 (the stack 16-byte aligned for calls); mov rbx, rsi; mov r15, imm64.
  e.byte(0xF3), e.byte(0x0F), e.byte(0x1E), e.byte(0xFA);
  e.byte(0x53);
  e.byte(0x41), e.byte(0x57);
  e.byte(0x48), e.byte(0x83), e.byte(0xEC), e.byte(0x08);
  e.byte(0x48), e.byte(0x89), e.byte(0xF3);
  e.byte(0x49), e.byte(0xBF);
  data_address_at = e.bytes.size();
  e.u64(0);
  for (std::size_t k = 0; k < p.variables; ++k) {
    const std::uint16_t reg = static_cast<std::uint16_t>(p.constants + k);
    const Loc from = memory(kRdi, 8 * static_cast<std::int32_t>(variable_of_register[k]));
    const Loc to = p.loc(reg);
    if (to.in_register) {
      e.load(to.reg, from);
    } else {
      e.load(0, from);
      e.store(to, 0);
    }
  }

  const std::vector<std::uint16_t> live = live_after(p);
  std::vector<std::size_t> label(p.code.size(), 0);
  std::vector<std::pair<std::size_t, std::size_t>> fixups;  // (rel32 position, target instruction)
  for (std::size_t i = 0; i < p.code.size(); ++i) {
    label[i] = e.bytes.size();
    const Instruction& in = p.code[i];
    const Op op = static_cast<Op>(in.op);
    const Loc a = p.loc(in.a), b = p.loc(in.b), c = p.loc(in.c);
    switch (op) {
      case Op::Jump:
        fixups.emplace_back(e.jump(), in.dst);
        continue;
      case Op::JumpIfZero: {
        int x = 0;
        if (a.in_register) {
          x = a.reg;
        } else {
          e.load(0, a);
        }
        e.zero(1);
        e.sse(k66, kUcomi, x, xmm(1));
        e.byte(0x7A), e.byte(0x06);  // jp over the je: NaN does not jump
        fixups.emplace_back(e.jump_if(kEqual), in.dst);
        continue;
      }
      case Op::Return:
        e.load(0, a);
        emit_epilogue(e);
        continue;
      default:
        break;
    }
    switch (op) {
      case Op::Add:
      case Op::Sub:
      case Op::Mul:
      case Op::Div: {
        const std::uint8_t code = op == Op::Add   ? kAdd
                                  : op == Op::Sub ? kSub
                                  : op == Op::Mul ? kMul
                                                  : kDiv;
        e.load(0, a);
        e.sse(kF2, code, 0, b);
        break;
      }
      case Op::MulAdd:
      case Op::MulSub:
        e.load(0, a);
        e.sse(kF2, kMul, 0, b);
        e.sse(kF2, op == Op::MulAdd ? kAdd : kSub, 0, c);
        break;
      case Op::SubMul:
        e.load(1, a);
        e.sse(kF2, kMul, 1, b);
        e.load(0, c);
        e.sse(kF2, kSub, 0, xmm(1));
        break;
      case Op::Move:
        e.load(0, a);
        break;
      case Op::Neg:
      case Op::Abs:
        e.load(0, a);
        e.sse(k66, op == Op::Neg ? kXor : kAnd, 0,
              memory(kR15, op == Op::Neg ? kSignMask : kAbsMask));
        break;
      case Op::Sqrt:
        e.load(0, a);
        e.sse(kF2, kSqrt, 0, xmm(0));
        break;
      case Op::Step:
      case Op::StepSub:
        // (t >= 0) as 0 <= t: false for NaN.
        e.load(1, a);
        if (op == Op::StepSub) e.sse(kF2, kSub, 1, b);
        e.zero(0);
        e.sse(kF2, kCmp, 0, xmm(1), kLe);
        e.sse(k66, kAnd, 0, memory(kR15, kOne));
        break;
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
      case Op::Eq:
      case Op::Ne: {
        // a > b as b < a, a >= b as b <= a; the ordered predicates are false for NaN, != true.
        const bool swap = op == Op::Gt || op == Op::Ge;
        const int predicate = op == Op::Eq                     ? kEq
                              : op == Op::Ne                   ? kNeq
                              : (op == Op::Lt || op == Op::Gt) ? kLt
                                                               : kLe;
        e.load(0, swap ? b : a);
        e.sse(kF2, kCmp, 0, swap ? a : b, predicate);
        e.sse(k66, kAnd, 0, memory(kR15, kOne));
        break;
      }
      case Op::And:
      case Op::Or:
        e.zero(1);
        e.load(0, a);
        e.sse(kF2, kCmp, 0, xmm(1), kNeq);
        e.load(2, b);
        e.sse(kF2, kCmp, 2, xmm(1), kNeq);
        e.sse(k66, op == Op::And ? kAnd : kOr, 0, xmm(2));
        e.sse(k66, kAnd, 0, memory(kR15, kOne));
        break;
      case Op::Select:
        // mask = (a != 0); (b & mask) | (c & ~mask): b's or c's bits.
        e.zero(1);
        e.load(0, a);
        e.sse(kF2, kCmp, 0, xmm(1), kNeq);
        e.load(1, b);
        e.sse(k66, kAnd, 1, xmm(0));
        e.load(2, c);
        e.sse(k66, kAndNot, 0, xmm(2));
        e.sse(k66, kOr, 0, xmm(1));
        break;
      case Op::Sign:
        // mask = (0 <= a); (1 & mask) | (-1 & ~mask).
        e.zero(0);
        e.load(1, a);
        e.sse(kF2, kCmp, 0, xmm(1), kLe);
        e.load(1, memory(kR15, kOne));
        e.sse(k66, kAnd, 1, xmm(0));
        e.sse(k66, kAndNot, 0, memory(kR15, kMinusOne));
        e.sse(k66, kOr, 0, xmm(1));
        break;
      case Op::SquarePow: {
        // square_pow's steps (expression_ops.h), with pow called where it calls pow.
        e.load(0, a);
        e.load(1, xmm(0));
        e.sse(k66, kAnd, 1, memory(kR15, kAbsMask));  // m = |a|
        e.sse(k66, kUcomi, 1, memory(kR15, kLowest));
        const std::size_t small = e.jump_if(kBelow);  // also NaN
        e.sse(k66, kUcomi, 1, memory(kR15, kHighest));
        const std::size_t large = e.jump_if(kAbove);
        e.load(2, memory(kR15, kSplit));
        e.sse(kF2, kMul, 2, xmm(1));  // c = split * m
        e.load(3, xmm(2));
        e.sse(kF2, kSub, 3, xmm(1));  // c - m
        e.sse(kF2, kSub, 2, xmm(3));  // high = c - (c - m)
        e.load(3, xmm(1));
        e.sse(kF2, kSub, 3, xmm(2));  // low = m - high
        e.sse(kF2, kMul, 0, xmm(0));  // p = a * a
        // x1 = limit (m is not needed after it).
        e.sse(k66, kUcomi, 1, memory(kR15, kTrustedLow));
        const std::size_t untrusted_low = e.jump_if(kBelow);
        e.sse(k66, kUcomi, 1, memory(kR15, kTrustedHigh));
        const std::size_t untrusted_high = e.jump_if(kAbove);
        e.load(1, memory(kR15, kTrustedLimit));
        const std::size_t limit_known = e.jump();
        e.land(untrusted_low);
        e.land(untrusted_high);
        e.load(1, memory(kR15, kLimit));
        e.land(limit_known);
        // e = ((high * high - p) + 2 * high * low) + low * low
        e.load(4, xmm(2));
        e.sse(kF2, kMul, 4, xmm(2));
        e.sse(kF2, kSub, 4, xmm(0));
        e.sse(kF2, kMul, 2, memory(kR15, kTwo));
        e.sse(kF2, kMul, 2, xmm(3));
        e.sse(kF2, kAdd, 4, xmm(2));
        e.sse(kF2, kMul, 3, xmm(3));
        e.sse(kF2, kAdd, 4, xmm(3));
        // gap = (p == binade && e < 0 ? 2^-53 : 2^-52) * binade
        e.load(2, xmm(0));
        e.sse(k66, kAnd, 2, memory(kR15, kExponentMask));  // binade
        e.sse(k66, kUcomi, 0, xmm(2));
        const std::size_t not_binade = e.jump_if(kNotEqual);
        const std::size_t unordered = e.jump_if(kParity);
        e.zero(3);
        e.sse(k66, kUcomi, 4, xmm(3));
        const std::size_t not_negative = e.jump_if(kAboveOrEqual);
        e.load(3, memory(kR15, kHalfGap));
        const std::size_t gap_known = e.jump();
        e.land(not_binade);
        e.land(unordered);
        e.land(not_negative);
        e.load(3, memory(kR15, kGap));
        e.land(gap_known);
        e.sse(kF2, kMul, 3, xmm(2));                  // gap
        e.sse(kF2, kMul, 1, xmm(3));                  // limit * gap
        e.sse(k66, kAnd, 4, memory(kR15, kAbsMask));  // |e|
        e.sse(k66, kUcomi, 4, xmm(1));
        const std::size_t done = e.jump_if(kBelow);  // p, in x0
        e.land(small);
        e.land(large);
        emit_call(e, p, in, live[i], reinterpret_cast<std::uintptr_t>(&pow_of_two_exponent), 1);
        e.land(done);
        break;
      }
      default:
        emit_call(e, p, in, live[i], reinterpret_cast<std::uintptr_t>(helper_of(op)), arity(op));
        break;
    }
    e.store(p.loc(in.dst), 0);
  }
  for (auto [at, target] : fixups) e.patch(at, label[target]);
  return e;
}

}  // namespace

bool NativeProgram::supported() {
  static const bool switched_off = [] {
    const char* value = std::getenv("FRONTMESH_NATIVE_EXPRESSIONS");
    return value != nullptr && std::string_view(value) == "0";
  }();
  return !switched_off;
}

std::shared_ptr<const NativeProgram> NativeProgram::compile(
    const std::vector<Instruction>& code, const std::vector<double>& constants,
    const std::vector<std::uint16_t>& variable_of_register, std::size_t register_count) {
  // The code of a non-constant expression: value operations, jumps, at least one Return.
  FRONTMESH_ASSERT(!code.empty());
  if (!supported()) return nullptr;
  // Each program is a mapping of its own, and the system limits their number (vm.max_map_count,
  // 65530 by default, shared with malloc): past kMaxPrograms at once the interpreter runs (the
  // same values).
  if (live_programs.load(std::memory_order_relaxed) >= kMaxPrograms) return nullptr;
  Program p{code, constants.size(), variable_of_register.size(), register_count, {}};
  p.home = assign_homes(p);
  std::size_t data_address_at = 0;
  Emitter e = emit(p, variable_of_register, data_address_at);

  // The data (masks, constants), then the code, in one mapping.
  std::vector<std::uint8_t> data(static_cast<std::size_t>(kConstants) + 8 * constants.size(), 0);
  auto put = [&](std::int32_t at, std::uint64_t bits) {
    std::memcpy(data.data() + at, &bits, 8);
    std::memcpy(data.data() + at + 8, &bits, 8);
  };
  std::uint64_t one = 0, minus_one = 0;
  const double one_value = 1.0, minus_one_value = -1.0;
  std::memcpy(&one, &one_value, 8);
  std::memcpy(&minus_one, &minus_one_value, 8);
  put(kSignMask, 0x8000000000000000ULL);
  put(kAbsMask, 0x7FFFFFFFFFFFFFFFULL);
  put(kOne, one);
  put(kMinusOne, minus_one);
  put(kExponentMask, SquarePowConstants::kExponentBits);
  auto put_double = [&](std::int32_t at, double v) { std::memcpy(data.data() + at, &v, 8); };
  using K = SquarePowConstants;
  put_double(kLowest, K::kLowest);
  put_double(kHighest, K::kHighest);
  put_double(kSplit, K::kSplit);
  put_double(kTwo, 2.0);
  put_double(kHalfGap, K::kHalfGap);
  put_double(kGap, K::kGap);
  put_double(kTrustedLow, K::kTrustedLow);
  put_double(kTrustedHigh, K::kTrustedHigh);
  put_double(kTrustedLimit, K::kTrustedLimit);
  put_double(kLimit, K::kLimit);
  if (!constants.empty())
    std::memcpy(data.data() + kConstants, constants.data(), 8 * constants.size());
  const std::size_t code_at = (data.size() + 63) / 64 * 64;
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const std::size_t bytes = (code_at + e.bytes.size() + page - 1) / page * page;

  std::shared_ptr<NativeProgram> program(new NativeProgram);
  void* mapping = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapping == MAP_FAILED) return nullptr;
  auto* base = static_cast<std::uint8_t*>(mapping);
  const std::uint64_t data_address = reinterpret_cast<std::uintptr_t>(base);
  std::memcpy(e.bytes.data() + data_address_at, &data_address, 8);
  std::memcpy(base, data.data(), data.size());
  std::memcpy(base + code_at, e.bytes.data(), e.bytes.size());
  if (mprotect(mapping, bytes, PROT_READ | PROT_EXEC) != 0) {
    munmap(mapping, bytes);
    return nullptr;
  }
  program->mapping_ = mapping;
  live_programs.fetch_add(1, std::memory_order_relaxed);
  program->bytes_ = bytes;
  Entry entry = nullptr;
  const void* start = base + code_at;
  std::memcpy(&entry, &start, sizeof entry);
  program->entry_ = entry;
  return program;
}

NativeProgram::~NativeProgram() {
  if (!mapping_) return;
  munmap(mapping_, bytes_);
  live_programs.fetch_sub(1, std::memory_order_relaxed);
}

#else  // no native code on this platform

bool NativeProgram::supported() {
  return false;
}

std::shared_ptr<const NativeProgram> NativeProgram::compile(const std::vector<Instruction>&,
                                                            const std::vector<double>&,
                                                            const std::vector<std::uint16_t>&,
                                                            std::size_t) {
  return nullptr;
}

NativeProgram::~NativeProgram() = default;

#endif

}  // namespace frontmesh::expression_detail
