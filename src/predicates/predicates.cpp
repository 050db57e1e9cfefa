// frontmesh predicates: adaptive exact orient2d and incircle, segment tests, stage counters.
//
// Algorithm: J.R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
// Geometric Predicates", Discrete & Computational Geometry 18 (1997), section 4. Each
// predicate is a cascade:
//   A. the determinant in plain floating point, accepted when its magnitude exceeds a forward
//      error bound proportional to the *permanent* (the same polynomial with every term made
//      positive);
//   B. the determinant of the rounded coordinate differences, computed exactly as an expansion;
//      it differs from the true determinant only through the rounding errors ("tails") of the
//      differences, which are tiny relative to the permanent;
//   C. B plus the first-order tail terms in floating point, with a tighter bound;
//   D. the exact determinant of the exact differences.
// The error-bound constants are the paper's. Every bound below also gets kUnderflowGuard added:
// the paper assumes no underflow, and the only place where underflow could otherwise bite inside
// the range stated next is the rounding of the bound itself (c * permanent can be subnormal).
//
// Range (sufficient, derived from the expansion arithmetic in expansion.h): the signs are exact
// for finite inputs whose nonzero coordinates satisfy
//   orient2d: 2^-485 <= |x| <= 2^509   (about 1.6e-146 .. 1.7e153),
//   incircle: 2^-216 <= |x| <= 2^253   (about 9.5e-66 .. 1.4e76).
// The upper limits keep the permanent finite; the lower ones keep every input a multiple of a
// power of two g with g^2 (orient2d) or g^4 (incircle) >= 2^-1074, so that all products, tails
// and expansion components stay representable, possibly as exact subnormals.
//
// Needs IEEE binary64 with round-to-nearest-even, no extended precision (x86-64 SSE2), no
// -ffast-math, and -ffp-contract=off (the top-level CMake adds it to every target).
#include "frontmesh/predicates.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>

#include "batch.h"
#include "expansion.h"

namespace frontmesh {

namespace {

using exact::Expansion;
using exact::kEpsilon;

// Error-bound coefficients from the paper: each is the bound's leading term plus
// enough slack to absorb the rounding of the bound's own computation.
constexpr double kResultBound = (3.0 + 8.0 * kEpsilon) * kEpsilon;
constexpr double kOrientBoundA = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kOrientBoundB = (2.0 + 12.0 * kEpsilon) * kEpsilon;
constexpr double kOrientBoundC = (9.0 + 64.0 * kEpsilon) * kEpsilon * kEpsilon;
constexpr double kInCircleBoundA = (10.0 + 96.0 * kEpsilon) * kEpsilon;
constexpr double kInCircleBoundB = (4.0 + 48.0 * kEpsilon) * kEpsilon;
constexpr double kInCircleBoundC = (44.0 + 576.0 * kEpsilon) * kEpsilon * kEpsilon;
// Far above the largest absolute error gradual underflow can add to any bound (a few times
// 2^-1075) and far below any determinant of inputs that are not themselves near underflow, so it
// only ever sends tiny determinants to the next, exact-er stage.
constexpr double kUnderflowGuard = 0x1p-1000;

// A determinant estimate is trusted when it is farther from zero than its error bound. (One
// comparison of the magnitude: testing each sign separately costs a branch that random input
// mispredicts half of the time.)
inline bool decided(double det, double bound) {
  return std::abs(det) > bound;
}

// --- counters ----------------------------------------------------------------------------------
// Per-thread counts, enabled per thread. A process-wide count of threads that have counting on
// lets the predicates skip thread-local storage entirely in the usual case: when no thread counts,
// the whole cost is one load and one never-taken branch.

std::atomic<int> g_counting_threads{0};

struct ThreadCounters {
  bool enabled = false;
  PredicateCounters counts;
  ~ThreadCounters() {
    if (enabled) g_counting_threads.fetch_sub(1, std::memory_order_relaxed);
  }
};

thread_local ThreadCounters t_counters;

[[gnu::noinline, gnu::cold]] void count_slow(std::uint64_t PredicateCounters::*field) {
  if (t_counters.enabled) ++(t_counters.counts.*field);
}

inline void count(std::uint64_t PredicateCounters::*field) {
  if (g_counting_threads.load(std::memory_order_relaxed) != 0) [[unlikely]]
    count_slow(field);
}

// --- orient2d ----------------------------------------------------------------------------------
//
//   det = | ax-cx  ay-cy |  = (ax-cx)(by-cy) - (ay-cy)(bx-cx)
//         | bx-cx  by-cy |

// Stages B-D; detsum = |detleft| + |detright| from stage A.
[[gnu::noinline]] double orient2d_adaptive(Vec2 a, Vec2 b, Vec2 c, double detsum) {
  const double acx = a.x - c.x;
  const double bcx = b.x - c.x;
  const double acy = a.y - c.y;
  const double bcy = b.y - c.y;

  // B: exact determinant of the rounded differences.
  const Expansion<4> rounded = exact::difference_of_products(acx, bcy, acy, bcx);
  double det = exact::estimate(rounded);
  if (decided(det, kOrientBoundB * detsum + kUnderflowGuard)) return det;

  // The differences were exact: B is the determinant.
  const double acx_tail = exact::two_diff_tail(a.x, c.x, acx);
  const double bcx_tail = exact::two_diff_tail(b.x, c.x, bcx);
  const double acy_tail = exact::two_diff_tail(a.y, c.y, acy);
  const double bcy_tail = exact::two_diff_tail(b.y, c.y, bcy);
  if (acx_tail == 0.0 && acy_tail == 0.0 && bcx_tail == 0.0 && bcy_tail == 0.0) {
    return exact::signed_value(rounded);
  }

  // C: add the terms linear in the tails; the products of two tails are below the new bound.
  const double bound_c = kOrientBoundC * detsum + kResultBound * std::abs(det) + kUnderflowGuard;
  det += (acx * bcy_tail + bcy * acx_tail) - (acy * bcx_tail + bcx * acy_tail);
  if (decided(det, bound_c)) return det;

  // D: (acx + acx_tail)(bcy + bcy_tail) - (acy + acy_tail)(bcx + bcx_tail), all four groups exact.
  const Expansion<8> with_left_tails =
      rounded + exact::difference_of_products(acx_tail, bcy, acy_tail, bcx);
  const Expansion<12> with_right_tails =
      with_left_tails + exact::difference_of_products(acx, bcy_tail, acy, bcx_tail);
  const Expansion<16> full =
      with_right_tails + exact::difference_of_products(acx_tail, bcy_tail, acy_tail, bcx_tail);
  return exact::signed_value(full);
}

// --- incircle ----------------------------------------------------------------------------------
//
//         | adx  ady  adx^2+ady^2 |
//   det = | bdx  bdy  bdx^2+bdy^2 |   with adx = ax-dx, ...
//         | cdx  cdy  cdx^2+cdy^2 |
//       = lift(a) cross(b,c) + lift(b) cross(c,a) + lift(c) cross(a,b).

// lift(p) * cross(q, r) for the rounded differences, exactly: cross is exact as four components,
// then scaling by px twice and by py twice keeps it exact.
Expansion<32> lifted_cross(double px, double py, double qx, double qy, double rx, double ry) {
  const Expansion<4> cross = exact::difference_of_products(qx, ry, rx, qy);
  return exact::scale(exact::scale(cross, px), px) + exact::scale(exact::scale(cross, py), py);
}

// D: the determinant of the exact differences (each one or two components).
double incircle_exact(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const Expansion<2> adx = exact::exact_difference(a.x, d.x);
  const Expansion<2> ady = exact::exact_difference(a.y, d.y);
  const Expansion<2> bdx = exact::exact_difference(b.x, d.x);
  const Expansion<2> bdy = exact::exact_difference(b.y, d.y);
  const Expansion<2> cdx = exact::exact_difference(c.x, d.x);
  const Expansion<2> cdy = exact::exact_difference(c.y, d.y);

  const auto term = [](const Expansion<2>& px, const Expansion<2>& py, const Expansion<2>& qx,
                       const Expansion<2>& qy, const Expansion<2>& rx, const Expansion<2>& ry) {
    const Expansion<16> lift = px * px + py * py;
    const Expansion<16> cross = qx * ry - rx * qy;
    return lift * cross;
  };
  const Expansion<512> a_term = term(adx, ady, bdx, bdy, cdx, cdy);
  const Expansion<512> b_term = term(bdx, bdy, cdx, cdy, adx, ady);
  const Expansion<512> c_term = term(cdx, cdy, adx, ady, bdx, bdy);
  return exact::signed_value(a_term + b_term + c_term);
}

// Stages B-D; permanent from stage A.
[[gnu::noinline]] double incircle_adaptive(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double permanent) {
  const double adx = a.x - d.x;
  const double bdx = b.x - d.x;
  const double cdx = c.x - d.x;
  const double ady = a.y - d.y;
  const double bdy = b.y - d.y;
  const double cdy = c.y - d.y;

  // B: exact determinant of the rounded differences.
  const Expansion<96> rounded = lifted_cross(adx, ady, bdx, bdy, cdx, cdy) +
                                lifted_cross(bdx, bdy, cdx, cdy, adx, ady) +
                                lifted_cross(cdx, cdy, adx, ady, bdx, bdy);
  double det = exact::estimate(rounded);
  if (decided(det, kInCircleBoundB * permanent + kUnderflowGuard)) return det;

  const double adx_tail = exact::two_diff_tail(a.x, d.x, adx);
  const double ady_tail = exact::two_diff_tail(a.y, d.y, ady);
  const double bdx_tail = exact::two_diff_tail(b.x, d.x, bdx);
  const double bdy_tail = exact::two_diff_tail(b.y, d.y, bdy);
  const double cdx_tail = exact::two_diff_tail(c.x, d.x, cdx);
  const double cdy_tail = exact::two_diff_tail(c.y, d.y, cdy);
  if (adx_tail == 0.0 && ady_tail == 0.0 && bdx_tail == 0.0 && bdy_tail == 0.0 && cdx_tail == 0.0 &&
      cdy_tail == 0.0) {
    return exact::signed_value(rounded);  // the differences were exact: B is the determinant
  }

  // C: first-order terms in the tails. For each cyclic term lift(p) cross(q, r):
  //   d lift  = 2 (pdx pdx_tail + pdy pdy_tail)
  //   d cross = (qdx rdy_tail + rdy qdx_tail) - (qdy rdx_tail + rdx qdy_tail)
  // and the term grows by lift * d cross + d lift * cross.
  const double bound_c =
      kInCircleBoundC * permanent + kResultBound * std::abs(det) + kUnderflowGuard;
  det += ((adx * adx + ady * ady) *
              ((bdx * cdy_tail + cdy * bdx_tail) - (bdy * cdx_tail + cdx * bdy_tail)) +
          2.0 * (adx * adx_tail + ady * ady_tail) * (bdx * cdy - bdy * cdx)) +
         ((bdx * bdx + bdy * bdy) *
              ((cdx * ady_tail + ady * cdx_tail) - (cdy * adx_tail + adx * cdy_tail)) +
          2.0 * (bdx * bdx_tail + bdy * bdy_tail) * (cdx * ady - cdy * adx)) +
         ((cdx * cdx + cdy * cdy) *
              ((adx * bdy_tail + bdy * adx_tail) - (ady * bdx_tail + bdx * ady_tail)) +
          2.0 * (cdx * cdx_tail + cdy * cdy_tail) * (adx * bdy - ady * bdx));
  if (decided(det, bound_c)) return det;

  return incircle_exact(a, b, c, d);
}

}  // namespace

double orient2d(Vec2 a, Vec2 b, Vec2 c) {
  const double detleft = (a.x - c.x) * (b.y - c.y);
  const double detright = (a.y - c.y) * (b.x - c.x);
  const double det = detleft - detright;
  // The paper also returns at once when detleft and detright differ in sign (det cannot cancel
  // then); the bound below decides those cases as well, and one test instead of a sign split
  // avoids mispredicted branches on random input.
  const double detsum = std::abs(detleft) + std::abs(detright);
  if (decided(det, kOrientBoundA * detsum + kUnderflowGuard)) [[likely]] {
    count(&PredicateCounters::orient_fast);
    return det;
  }
  count(&PredicateCounters::orient_exact);
  return orient2d_adaptive(a, b, c, detsum);
}

namespace {

// Stage A of incircle: the determinant in floating point and its permanent. (Inlined in
// incircle and in the packed loop of detail::incircle_signs, so both compute the same values.)
struct InCircleA {
  double det, permanent;
};
[[gnu::always_inline]] inline InCircleA incircle_stage_a(double ax, double ay, double bx, double by, double cx,
                                                         double cy, double dx, double dy) {
  const double adx = ax - dx;
  const double bdx = bx - dx;
  const double cdx = cx - dx;
  const double ady = ay - dy;
  const double bdy = by - dy;
  const double cdy = cy - dy;

  const double bdxcdy = bdx * cdy;
  const double cdxbdy = cdx * bdy;
  const double alift = adx * adx + ady * ady;

  const double cdxady = cdx * ady;
  const double adxcdy = adx * cdy;
  const double blift = bdx * bdx + bdy * bdy;

  const double adxbdy = adx * bdy;
  const double bdxady = bdx * ady;
  const double clift = cdx * cdx + cdy * cdy;

  return {alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady),
          (std::abs(bdxcdy) + std::abs(cdxbdy)) * alift + (std::abs(cdxady) + std::abs(adxcdy)) * blift +
              (std::abs(adxbdy) + std::abs(bdxady)) * clift};
}

}  // namespace

double incircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const auto [det, permanent] = incircle_stage_a(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y);
  if (decided(det, kInCircleBoundA * permanent + kUnderflowGuard)) [[likely]] {
    count(&PredicateCounters::incircle_fast);
    return det;
  }
  count(&PredicateCounters::incircle_exact);
  return incircle_adaptive(a, b, c, d, permanent);
}

namespace detail {

void incircle_signs(const InCircleColumns& in, std::size_t n, Sign* out) {
  constexpr std::size_t kBlock = 256;
  alignas(16) double det[kBlock], permanent[kBlock];
  for (std::size_t first = 0; first < n; first += kBlock) {
    const std::size_t m = std::min(kBlock, n - first);
    const double* __restrict ax = in.ax + first;
    const double* __restrict ay = in.ay + first;
    const double* __restrict bx = in.bx + first;
    const double* __restrict by = in.by + first;
    const double* __restrict cx = in.cx + first;
    const double* __restrict cy = in.cy + first;
    const double* __restrict dx = in.dx + first;
    const double* __restrict dy = in.dy + first;
    // Stage A of incircle() (independent from test to test, so packed).
    for (std::size_t i = 0; i < m; ++i) {
      const InCircleA stage = incircle_stage_a(ax[i], ay[i], bx[i], by[i], cx[i], cy[i], dx[i], dy[i]);
      det[i] = stage.det;
      permanent[i] = stage.permanent;
    }
    for (std::size_t i = 0; i < m; ++i) {
      if (decided(det[i], kInCircleBoundA * permanent[i] + kUnderflowGuard)) [[likely]] {
        count(&PredicateCounters::incircle_fast);
        out[first + i] = sign_of(det[i]);
        continue;
      }
      count(&PredicateCounters::incircle_exact);
      out[first + i] = sign_of(incircle_adaptive({ax[i], ay[i]}, {bx[i], by[i]}, {cx[i], cy[i]}, {dx[i], dy[i]},
                                                 permanent[i]));
    }
  }
}

}  // namespace detail

void enable_predicate_counters(bool on) {
  if (on == t_counters.enabled) return;
  t_counters.enabled = on;
  if (on) {
    g_counting_threads.fetch_add(1, std::memory_order_relaxed);
  } else {
    g_counting_threads.fetch_sub(1, std::memory_order_relaxed);
  }
}

PredicateCounters predicate_counters() {
  return t_counters.counts;
}

void reset_predicate_counters() {
  t_counters.counts = PredicateCounters{};
}

// --- segments ----------------------------------------------------------------------------------

namespace {

// Lexicographic order (x, then y). On a line it agrees with the order along the line (or its
// reverse), which is all the collinear overlap test needs; it compares inputs, so it is exact.
inline bool lex_less(Vec2 p, Vec2 q) {
  return p.x < q.x || (p.x == q.x && p.y < q.y);
}

}  // namespace

bool segments_intersect(Vec2 p, Vec2 q, Vec2 r, Vec2 s) {
  // Boxes apart (comparisons of the inputs, so exact): the segments, which lie in their boxes,
  // are apart. Most pairs the mesher asks about end here.
  if (std::max(p.x, q.x) < std::min(r.x, s.x) || std::max(r.x, s.x) < std::min(p.x, q.x) ||
      std::max(p.y, q.y) < std::min(r.y, s.y) || std::max(r.y, s.y) < std::min(p.y, q.y)) {
    return false;
  }
  // Both ends of one segment strictly on the same side of the other's line: apart.
  const Sign r_side = orientation(p, q, r);
  const Sign s_side = orientation(p, q, s);
  if (r_side != Sign::zero && r_side == s_side) return false;
  const Sign p_side = orientation(r, s, p);
  const Sign q_side = orientation(r, s, q);
  if (p_side != Sign::zero && p_side == q_side) return false;

  if (r_side == Sign::zero && s_side == Sign::zero && p_side == Sign::zero &&
      q_side == Sign::zero) {
    // All four points on one line (or a segment is a single point on the other's line): the
    // segments meet iff their extents along the line overlap.
    const Vec2 pq_lo = lex_less(q, p) ? q : p;
    const Vec2 pq_hi = lex_less(q, p) ? p : q;
    const Vec2 rs_lo = lex_less(s, r) ? s : r;
    const Vec2 rs_hi = lex_less(s, r) ? r : s;
    return !lex_less(pq_hi, rs_lo) && !lex_less(rs_hi, pq_lo);
  }
  // Otherwise each segment reaches both closed sides of the other's line, and the lines are not
  // the same: they meet at the single point where the lines cross, which lies on both segments.
  return true;
}

bool segments_cross_properly(Vec2 p, Vec2 q, Vec2 r, Vec2 s) {
  const Sign r_side = orientation(p, q, r);
  const Sign s_side = orientation(p, q, s);
  const Sign p_side = orientation(r, s, p);
  const Sign q_side = orientation(r, s, q);
  return r_side != Sign::zero && s_side != Sign::zero && r_side != s_side && p_side != Sign::zero &&
         q_side != Sign::zero && p_side != q_side;
}

}  // namespace frontmesh
