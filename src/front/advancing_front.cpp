// Stage (2): interior points by the advancing front. See front.h.
#include <algorithm>
#include <cmath>

#include "core/memory.h"
#include "core/parallel.h"
#include "front/front_state.h"
#include "frontmesh/front.h"
#include "frontmesh/predicates.h"

namespace frontmesh {

const char* strategy_name(Strategy s) {
  switch (s) {
    case Strategy::heap: return "heap";
    case Strategy::random: return "random";
    case Strategy::fifo: return "fifo";
  }
  return "?";
}

namespace {

// The fixed point for the size at a new point stops when an iteration changes the size by less
// than this fraction of it.
constexpr double kSizeTolerance = 1e-3;

// The index's leaves are at most this many times rho wide. A step's query box is about 2.5 rho
// wide, so it meets about four leaves. Leaves of 2.5 rho made the stage about 15 % slower at a
// million triangles (more leaves per query, more tree to descend); 8 rho was slower again (long
// lists per leaf). The leaves decide only the speed, never the answers.
constexpr double kLeafFactor = 4.0;

BBox box_around(Vec2 p, double r) {
  BBox b;
  b.add({p.x - r, p.y - r});
  b.add({p.x + r, p.y + r});
  return b;
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 d = b - a;
  double dd = norm2(d);
  double t = dd > 0.0 ? std::clamp(dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
  return distance(p, a + t * d);
}

bool box_inside(const BBox& inner, const BBox& outer) {
  return inner.lo.x >= outer.lo.x && inner.hi.x <= outer.hi.x && inner.lo.y >= outer.lo.y &&
         inner.hi.y <= outer.hi.y;
}

// The front near the segment being advanced, gathered from the index once per step: every test
// of the step (candidates, triangle fits, clearances) then scans these short contiguous lists
// instead of descending the tree again. A test whose box is not inside the gathered box asks the
// index itself, so the answers are those of the index in every case.
struct NearPoint {
  std::uint32_t id;
  Vec2 p;
};
struct NearSegment {
  std::uint32_t id, u, v;
  Vec2 pu, pv;
  bool meets(const BBox& box) const {
    return !(std::max(pu.x, pv.x) < box.lo.x || std::min(pu.x, pv.x) > box.hi.x ||
             std::max(pu.y, pv.y) < box.lo.y || std::min(pu.y, pv.y) > box.hi.y);
  }
};

using Segments = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// The part of the plane a front may work in: the open box lo < (x, y) < hi (unbounded sides
// are infinite). A step whose boxes leave it is left to a later front (the seams between the
// pieces, see place_interior_points).
struct Fence {
  Vec2 lo{-INFINITY, -INFINITY}, hi{INFINITY, INFINITY};
  bool holds(const BBox& box) const {
    return (lo.x == -INFINITY || box.lo.x > lo.x) && (hi.x == INFINITY || box.hi.x < hi.x) &&
           (lo.y == -INFINITY || box.lo.y > lo.y) && (hi.y == INFINITY || box.hi.y < hi.y);
  }
  // Half open, lo <= p < hi: every point of the plane is owned by one piece of a partition.
  bool owns(Vec2 p) const { return p.x >= lo.x && p.x < hi.x && p.y >= lo.y && p.y < hi.y; }
  bool meets(const BBox& box) const {
    return !(box.hi.x < lo.x || box.lo.x > hi.x || box.hi.y < lo.y || box.lo.y > hi.y);
  }
  BBox box() const {
    BBox b;
    b.lo = lo;
    b.hi = hi;
    return b;
  }
};

class Advancer {
 public:
  // `points` are the front's points (new ones are appended); `segments` the front, a -> b with
  // the unmeshed region on the left. With options.keep_triangles, `formed` holds the triangles
  // made before (empty for a first front), which this one extends, and rights[i] is the
  // half-edge of `formed` on the right of segments[i] (kNone for a boundary segment; all kNone
  // when rights is empty).
  Advancer(std::vector<Vec2> points, const Segments& segments, const SizeField& size,
           const FrontOptions& options, Fence fence, FrontTriangulation formed = {},
           const std::vector<std::uint32_t>& rights = {}, double expected_triangles = 0.0)
      : points_(std::move(points)),
        size_(size),
        options_(options),
        fence_(fence),
        // The index's leaves follow rho: its construction evaluates rho a few times per leaf
        // and may be long for fine meshes, so it watches the time limit too. Beyond the fence
        // the front does not look: cells there are not split.
        index_(bounds(points_),
               [&size, monitor = options.monitor](Vec2 p) {
                 if (monitor) monitor->poll("the advancing front (spatial index)");
                 return size.at_or_nan(p);
               },
               kLeafFactor, QuadIndex::kDefaultDepth, fence.box()),
        front_(points_, index_, options.strategy, options.seed),
        formed_(std::move(formed)) {
    // Room for what the front is expected to make (a piece's estimate, a little above it), so
    // that its arrays are not copied into ever larger ones (which leaves holes in the heap).
    if (expected_triangles > 0.0) {
      const auto triangles = static_cast<std::size_t>(1.2 * expected_triangles) + 64;
      points_.reserve(points_.size() + triangles / 2);
      if (options_.keep_triangles) {
        formed_.origin.reserve(formed_.origin.size() + 3 * triangles);
        formed_.twin.reserve(formed_.twin.size() + 3 * triangles);
      }
    }
    for (std::size_t i = 0; i < segments.size(); ++i) {
      std::uint32_t s = front_.add(segments[i].first, segments[i].second);
      if (options_.keep_triangles) set_right(s, rights.empty() ? kNone : rights[i]);
    }
  }

  InteriorPoints run() {
    std::size_t first_new = points_.size();
    for (;;) {
      std::uint32_t s = front_.next();
      if (s == kNone) break;
      if (!front_.alive(s)) continue;
      if (options_.monitor) options_.monitor->poll("the advancing front (points placed)", stats_.points_added);
      ++stats_.steps;
      Step step = advance(s);
      if (step == Step::advanced) continue;
      if (step == Step::beyond_fence) {
        // It stays on the front, out of the queue, for the front that closes the seams.
        ++stats_.left_to_seams;
        continue;
      }
      if (int attempts = front_.failed_attempt(s); attempts < options_.max_attempts) {
        ++stats_.deferred;
        front_.defer(s, 1.0 + 0.75 * attempts);
      } else {
        ++stats_.set_aside;
      }
    }
    InteriorPoints result;
    result.points.assign(points_.begin() + static_cast<std::ptrdiff_t>(first_new), points_.end());
    result.stats = stats_;
    if (options_.keep_triangles) {
      result.triangulation = std::move(formed_);
      result.triangulation.open = open_front();
    }
    return result;
  }

  // The live front segments (after run), in increasing id order, with their right half-edges
  // (kNone without keep_triangles).
  std::vector<FrontTriangulation::Open> open_front() const {
    std::vector<FrontTriangulation::Open> out;
    for (std::uint32_t s : front_.live_segments()) {
      out.push_back({front_.a(s), front_.b(s), options_.keep_triangles ? right_[s] : kNone});
    }
    return out;
  }

 private:
  static BBox bounds(const std::vector<Vec2>& points) {
    BBox b;
    for (Vec2 p : points) b.add(p);
    return b;
  }

  enum class Step { advanced, failed, beyond_fence };

  // The triangle (a, b, q), counter-clockwise, lies in the unmeshed region next to front
  // segment s = a -> b: its new edges cross no front segment, it holds no active point, and its
  // new edges a -> q, q -> b are not already on the front in the same direction.
  bool triangle_fits(std::uint32_t s, std::uint32_t a, std::uint32_t b, std::uint32_t q, Vec2 pq) const {
    Vec2 pa = points_[a], pb = points_[b];
    blind_ = false;
    if (orientation(pa, pb, pq) != Sign::positive) return false;
    if (q != kNone && (front_.find(a, q) != kNone || front_.find(q, b) != kNone)) return false;
    BBox box;
    box.add(pa);
    box.add(pb);
    box.add(pq);
    bool ok = true;
    for_segments_near(box, [&](const NearSegment& near) {
      if (!ok || near.id == s) return;
      std::uint32_t u = near.u, v = near.v;
      Vec2 pu = near.pu, pv = near.pv;
      // Edge a - q against segment u - v, then edge q - b.
      for (int edge = 0; edge < 2 && ok; ++edge) {
        std::uint32_t e0 = edge == 0 ? a : q, e1 = edge == 0 ? q : b;
        Vec2 p0 = edge == 0 ? pa : pq, p1 = edge == 0 ? pq : pb;
        bool share0 = u == e0 || v == e0, share1 = q != kNone && (u == e1 || v == e1);
        if (edge == 1) {
          share0 = q != kNone && (u == e0 || v == e0);
          share1 = u == e1 || v == e1;
        }
        if (share0 && share1) continue;  // the same edge: cancels, or was rejected above
        if (share0 || share1) {
          // They meet at the shared end; they must not overlap beyond it.
          std::uint32_t shared = share0 ? e0 : e1;
          Vec2 other_edge_end = share0 ? p1 : p0;
          Vec2 other_segment_end = (u == shared) ? pv : pu;
          Vec2 shared_point = share0 ? p0 : p1;
          if (orientation(shared_point, other_edge_end, other_segment_end) == Sign::zero &&
              dot(other_edge_end - shared_point, other_segment_end - shared_point) > 0.0) {
            ok = false;
          }
          continue;
        }
        if (segments_intersect(p0, p1, pu, pv)) ok = false;
      }
    });
    if (!ok) return note_blind(), false;
    for_points_near(box, [&](const NearPoint& near) {
      std::uint32_t x = near.id;
      if (!ok || x == a || x == b || x == q) return;
      Vec2 px = near.p;
      if (orientation(pa, pb, px) != Sign::negative && orientation(pb, pq, px) != Sign::negative &&
          orientation(pq, pa, px) != Sign::negative) {
        ok = false;
      }
    });
    return ok && !note_blind();
  }

  // A new point at p keeps its distance from the front.
  bool clear_of_front(std::uint32_t s, Vec2 p, double d) const {
    double point_gap = options_.point_clearance * d, segment_gap = options_.segment_clearance * d;
    blind_ = false;
    bool ok = true;
    for_points_near(box_around(p, point_gap), [&](const NearPoint& near) {
      if (ok && distance(near.p, p) < point_gap) ok = false;
    });
    if (!ok) return note_blind(), false;
    for_segments_near(box_around(p, segment_gap), [&](const NearSegment& near) {
      if (!ok || near.id == s) return;
      if (point_segment_distance(p, near.pu, near.pv) < segment_gap) ok = false;
    });
    return ok && !note_blind();
  }

  // Whether the test just made asked about a box beyond the fence (then it answers no: what lies
  // there may have changed in another piece), remembered for the step.
  bool note_blind() const {
    step_blind_ = step_blind_ || blind_;
    return blind_;
  }

  // The active points and live segments near the step's ideal point, from the index.
  void gather_near(const BBox& box) {
    near_box_ = box;
    near_points_.clear();
    near_segments_.clear();
    index_.for_points_and_segments(
        box,
        [&](std::uint32_t x) {
          Vec2 px = points_[x];
          if (box.contains(px)) near_points_.push_back({x, px});
        },
        [&](std::uint32_t t) {
          if (!front_.alive(t)) return;
          NearSegment near = near_segment(t);
          if (near.meets(box)) near_segments_.push_back(near);
        });
  }

  NearSegment near_segment(std::uint32_t t) const {
    std::uint32_t u = front_.a(t), v = front_.b(t);
    return {t, u, v, points_[u], points_[v]};
  }

  // f(NearPoint) for every active point in the box, and possibly some more near it.
  template <class F>
  void for_points_near(const BBox& box, F&& f) const {
    if (box_inside(box, near_box_)) {
      for (const NearPoint& near : near_points_) {
        if (box.contains(near.p)) f(near);
      }
      return;
    }
    if (!fence_.holds(box)) {
      blind_ = true;
      return;
    }
    index_.for_points(box, [&](std::uint32_t x) { f(NearPoint{x, points_[x]}); });
  }

  // f(NearSegment) for every live segment whose box meets the box, and possibly some more.
  template <class F>
  void for_segments_near(const BBox& box, F&& f) const {
    if (box_inside(box, near_box_)) {
      for (const NearSegment& near : near_segments_) {
        if (near.meets(box)) f(near);
      }
      return;
    }
    if (!fence_.holds(box)) {
      blind_ = true;
      return;
    }
    index_.for_segments(box, [&](std::uint32_t t) {
      if (front_.alive(t)) f(near_segment(t));
    });
  }

  // Takes segment s: places a point over it or closes it with a front point. Failed when neither
  // is possible now; beyond_fence when the step would look beyond the fence.
  Step advance(std::uint32_t s) {
    step_blind_ = false;
    Step step = try_advance(s);
    return step == Step::failed && step_blind_ ? Step::beyond_fence : step;
  }

  Step try_advance(std::uint32_t s) {
    std::uint32_t a = front_.a(s), b = front_.b(s);
    Vec2 pa = points_[a], pb = points_[b];
    Vec2 ab = pb - pa;
    double length = norm(ab);
    Vec2 mid = 0.5 * (pa + pb);
    Vec2 normal = perp_left(ab / length);

    // The size at the new point itself: d = rho(mid + normal * height(d)), damped fixed point.
    double lo = std::max(options_.min_ratio * length, length / options_.max_growth);
    double hi = options_.max_growth * length;
    double d = size_.at_or_nan(mid);
    if (!std::isfinite(d)) d = length;
    Vec2 p;
    for (int iteration = 0; iteration < 6; ++iteration) {
      double dc = std::clamp(d, lo, hi);
      double height = std::sqrt(dc * dc - 0.25 * length * length);
      p = mid + normal * height;
      double at = size_.at_or_nan(mid + normal * (options_.size_sample_height * height));
      if (!std::isfinite(at)) break;
      double next = iteration == 0 ? at : 0.5 * (d + at);
      // Converged: a change below kSizeTolerance d moves the point by less than that fraction
      // of an edge. (An exact fixed point, the test before, is almost never reached: every step
      // took all six iterations, eight rho evaluations in all.)
      bool converged = std::fabs(next - d) <= kSizeTolerance * next;
      d = next;
      if (converged) break;
    }
    d = std::clamp(d, lo, hi);
    p = mid + normal * std::sqrt(d * d - 0.25 * length * length);

    // Front points near the ideal point, on the left of a -> b, by distance to it.
    double radius = 1.25 * std::max(d, length);
    BBox near_box = box_around(p, radius);
    if (!fence_.holds(near_box)) return Step::beyond_fence;
    gather_near(near_box);
    candidates_.clear();
    for (const NearPoint& near : near_points_) {
      if (near.id == a || near.id == b) continue;
      double dist = distance(near.p, p);
      if (dist <= radius && orientation(pa, pb, near.p) == Sign::positive) candidates_.emplace_back(dist, near.id);
    }
    std::sort(candidates_.begin(), candidates_.end());

    // 1. A front point close to the ideal position.
    for (auto [dist, x] : candidates_) {
      if (dist > options_.snap_radius * d) break;
      if (triangle_fits(s, a, b, x, points_[x])) return close_with(s, a, b, x);
    }
    // 2. The ideal new point.
    // The clearance follows the size at the new point too: a point that lands where rho is larger
    // (across a jump of rho) keeps the larger distance, so no row of fine points is left there.
    double at_p = size_.at_or_nan(p);
    double clearance = std::isfinite(at_p) ? std::max(d, options_.size_clearance * at_p) : d;
    if (clear_of_front(s, p, clearance) && triangle_fits(s, a, b, kNone, p)) {
      return place(s, a, b, p, !std::isnan(at_p));
    }
    // 3. Any front point forming a fitting triangle, nearest first.
    for (auto [dist, x] : candidates_) {
      if (dist <= options_.snap_radius * d) continue;
      if (triangle_fits(s, a, b, x, points_[x])) return close_with(s, a, b, x);
    }
    // 4. A lower point over the segment.
    for (double f : {0.75, 0.55}) {
      double h = f * std::sqrt(d * d - 0.25 * length * length);
      Vec2 q = mid + normal * h;
      double dq = std::max(std::hypot(h, 0.5 * length), length * 0.5);
      if (clear_of_front(s, q, dq) && triangle_fits(s, a, b, kNone, q)) return place(s, a, b, q, false);
    }
    return Step::failed;
  }

  Step close_with(std::uint32_t s, std::uint32_t a, std::uint32_t b, std::uint32_t x) {
    ++stats_.closed_with_existing;
    form(s, a, b, x);
    return Step::advanced;
  }

  // Triangle (a, b, x) over segment s = a -> b: s leaves the front, a -> x and x -> b join it
  // unless their reverses are on it, which they then close (FrontState::add_or_cancel). With
  // keep_triangles its half-edges a -> b, b -> x, x -> a are recorded and paired with the
  // triangles already across its edges: a front segment's right half-edge is the one of the
  // triangle that made it.
  void form(std::uint32_t s, std::uint32_t a, std::uint32_t b, std::uint32_t x) {
    if (!options_.keep_triangles) {
      front_.remove(s);
      front_.add_or_cancel(a, x);
      front_.add_or_cancel(x, b);
      return;
    }
    const auto e = static_cast<std::uint32_t>(formed_.origin.size());
    formed_.origin.insert(formed_.origin.end(), {a, b, x});
    formed_.twin.insert(formed_.twin.end(), {kNone, kNone, kNone});
    pair(e, right_[s]);
    front_.remove(s);
    join(a, x, e + 2);
    join(x, b, e + 1);
  }

  // Segment p -> q joins the front with `right` on its right, or closes its reverse.
  void join(std::uint32_t p, std::uint32_t q, std::uint32_t right) {
    if (std::uint32_t reverse = front_.find(q, p); reverse != kNone) {
      pair(right, right_[reverse]);
      front_.remove(reverse);
      return;
    }
    set_right(front_.add(p, q), right);
  }

  void pair(std::uint32_t e, std::uint32_t f) {
    if (f == kNone) return;
    formed_.twin[e] = f;
    formed_.twin[f] = e;
  }

  void set_right(std::uint32_t s, std::uint32_t right) {
    if (s >= right_.size()) right_.resize(std::max<std::size_t>(s + 1, 2 * right_.size()), kNone);
    right_[s] = right;
  }

  // size_known: the size at p was evaluated without error already (SizeField::at_or_nan gave a
  // number there, so operator() would give the same and not throw).
  Step place(std::uint32_t s, std::uint32_t a, std::uint32_t b, Vec2 p, bool size_known) {
    if (!size_known) (void)size_(p);  // inside the domain the size must be valid: this throws otherwise
    std::uint32_t x = static_cast<std::uint32_t>(points_.size());
    points_.push_back(p);
    front_.point_added(x);
    ++stats_.points_added;
    form(s, a, b, x);
    return Step::advanced;
  }

  std::vector<Vec2> points_;
  const SizeField& size_;
  FrontOptions options_;
  Fence fence_;
  mutable bool blind_ = false, step_blind_ = false;
  QuadIndex index_;
  FrontState front_;
  FrontStats stats_;
  std::vector<std::pair<double, std::uint32_t>> candidates_;
  BBox near_box_;  // empty until the first step
  std::vector<NearPoint> near_points_;
  std::vector<NearSegment> near_segments_;
  FrontTriangulation formed_;         // with keep_triangles
  std::vector<std::uint32_t> right_;  // per segment id, with keep_triangles
};

}  // namespace

namespace {

void add_stats(FrontStats& sum, const FrontStats& part) {
  sum.steps += part.steps;
  sum.points_added += part.points_added;
  sum.closed_with_existing += part.closed_with_existing;
  sum.deferred += part.deferred;
  sum.set_aside += part.set_aside;
  sum.left_to_seams += part.left_to_seams;
}

// The pieces of stage 2: boxes that partition the plane (the outer ones unbounded), of about
// equal predicted triangle counts, or one piece. The count, the integral of
// dA / (sqrt(3)/4 rho^2), is estimated on a grid of rows: each row's inside intervals come from
// its crossings with the boundary (even-odd), and rho is sampled at the centres of the grid's
// cells inside them. The domain's box is cut in two at the grid line that halves the count,
// across its longer side, then each half again: the pieces stay compact, so their sides are
// long against the local rho. Only the balance of the work depends on this estimate, never
// whether the points are right.
std::vector<Fence> pieces_of(const std::vector<Vec2>& points, const Segments& segments, const SizeField& size,
                             double piece_triangles, std::vector<double>& estimates) {
  std::vector<Fence> one(1);
  if (!(piece_triangles > 0.0) || segments.empty()) return one;
  BBox box;
  for (Vec2 p : points) box.add(p);
  if (!(box.width() > 0.0 && box.height() > 0.0)) return one;
  // counts[r * n + c]: the predicted triangles in grid cell (row r, column c) of n x n.
  auto grid_counts = [&](int n) {
    std::vector<double> counts(static_cast<std::size_t>(n) * n, 0.0);
    double dx = box.width() / n, dy = box.height() / n;
    double per_area = 4.0 / std::sqrt(3.0);
    std::vector<double> crossings;
    for (int r = 0; r < n; ++r) {
      double y = box.lo.y + (r + 0.5) * dy;
      crossings.clear();
      for (auto [a, b] : segments) {
        Vec2 pa = points[a], pb = points[b];
        if ((pa.y > y) != (pb.y > y)) crossings.push_back(pa.x + (y - pa.y) * (pb.x - pa.x) / (pb.y - pa.y));
      }
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) {
        int first = std::max(0, static_cast<int>(std::ceil((crossings[i] - box.lo.x) / dx - 0.5)));
        int last = std::min(n - 1, static_cast<int>(std::floor((crossings[i + 1] - box.lo.x) / dx - 0.5)));
        for (int c = first; c <= last; ++c) {
          double h = size.at_or_nan({box.lo.x + (c + 0.5) * dx, y});
          if (h > 0.0 && std::isfinite(h)) counts[static_cast<std::size_t>(r) * n + c] += per_area * dx * dy / (h * h);
        }
      }
    }
    return counts;
  };
  auto sum_of = [](const std::vector<double>& counts) {
    double sum = 0.0;
    for (double c : counts) sum += c;
    return sum;
  };
  // A coarse grid first: most domains are far below two pieces, and then cost almost nothing.
  if (sum_of(grid_counts(16)) < 1.5 * piece_triangles) return one;
  const int n = 256;
  std::vector<double> counts = grid_counts(n);
  double sum = sum_of(counts);
  // A power of two, so that the pieces share 2, 4, 8 or 16 cores evenly.
  int pieces = 1;
  while (pieces * 2 <= kMaxPieces && pieces * 2 * piece_triangles <= sum) pieces *= 2;
  if (pieces == 1) return one;

  struct Cells {
    int r0, r1, c0, c1;  // grid rows [r0, r1), columns [c0, c1)
    Fence fence;
  };
  std::vector<Cells> parts{{0, n, 0, n, Fence{}}};
  const double dx = box.width() / n, dy = box.height() / n;
  while (static_cast<int>(parts.size()) < pieces) {
    std::vector<Cells> halves;
    for (const Cells& p : parts) {
      bool across_x = (p.c1 - p.c0) * dx >= (p.r1 - p.r0) * dy;  // cut the longer side
      int lo = across_x ? p.c0 : p.r0, hi = across_x ? p.c1 : p.r1;
      if (hi - lo < 2) {  // one grid line thick: left whole
        halves.push_back(p);
        continue;
      }
      std::vector<double> line(static_cast<std::size_t>(hi - lo), 0.0);
      double total = 0.0;
      for (int r = p.r0; r < p.r1; ++r) {
        for (int c = p.c0; c < p.c1; ++c) {
          double v = counts[static_cast<std::size_t>(r) * n + c];
          line[static_cast<std::size_t>((across_x ? c : r) - lo)] += v;
          total += v;
        }
      }
      int cut = lo + 1;  // the grid line where the count below first reaches half
      double below = 0.0;
      for (int k = lo; k + 1 < hi; ++k) {
        below += line[static_cast<std::size_t>(k - lo)];
        cut = k + 1;
        if (below >= 0.5 * total) break;
      }
      Cells first = p, second = p;
      if (across_x) {
        first.c1 = second.c0 = cut;
        first.fence.hi.x = second.fence.lo.x = box.lo.x + cut * dx;
      } else {
        first.r1 = second.r0 = cut;
        first.fence.hi.y = second.fence.lo.y = box.lo.y + cut * dy;
      }
      halves.push_back(first);
      halves.push_back(second);
    }
    bool cut_any = halves.size() > parts.size();
    parts = std::move(halves);
    if (!cut_any) break;
  }
  std::vector<Fence> fences;
  for (const Cells& p : parts) {
    fences.push_back(p.fence);
    double count = 0.0;
    for (int r = p.r0; r < p.r1; ++r) {
      for (int c = p.c0; c < p.c1; ++c) count += counts[static_cast<std::size_t>(r) * n + c];
    }
    estimates.push_back(count);
  }
  return fences;
}

}  // namespace

InteriorPoints place_interior_points(const std::vector<Vec2>& points,
                                     const std::vector<std::vector<std::uint32_t>>& loops,
                                     const SizeField& size, const FrontOptions& options) {
  Segments segments;
  for (const std::vector<std::uint32_t>& loop : loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) segments.emplace_back(loop[i], loop[(i + 1) % loop.size()]);
  }
  std::vector<double> estimates;  // the pieces' predicted triangles
  std::vector<Fence> fences = pieces_of(points, segments, size, options.piece_triangles, estimates);
  if (fences.size() == 1) return Advancer(points, segments, size, options, Fence{}).run();

  // The pieces' fronts, each from the boundary segments that meet its box, each advancing only
  // the segments whose steps stay inside it: what lies beyond is never looked at (a segment
  // that does not meet the box never is), so the pieces are independent (a worker thread each,
  // with its own copy of the size field and the monitor).
  const std::size_t pieces = fences.size();
  std::vector<InteriorPoints> parts(pieces);
  const std::size_t workers = detail::worker_count(options.threads, pieces);
  std::vector<SizeField> sizes(workers - 1, size);
  std::vector<RunMonitor> monitors;
  for (std::size_t w = 1; w < workers; ++w) {
    monitors.push_back(options.monitor ? options.monitor->without_progress() : RunMonitor{});
  }
  detail::for_chunks(pieces, workers, [&](std::size_t k, std::size_t worker) {
    Segments near;
    for (auto [a, b] : segments) {
      BBox s;
      s.add(points[a]);
      s.add(points[b]);
      if (fences[k].meets(s)) near.emplace_back(a, b);
    }
    FrontOptions piece_options = options;
    if (worker > 0) piece_options.monitor = &monitors[worker - 1];
    Advancer advancer(points, near, worker == 0 ? size : sizes[worker - 1], piece_options, fences[k], {}, {},
                      estimates[k]);
    parts[k] = advancer.run();
    // What the piece left open, whether or not its triangles are kept.
    if (!options.keep_triangles) parts[k].triangulation.open = advancer.open_front();
  });

  // One front of what is left: a segment made in a piece lies inside it, and a boundary segment
  // one piece advanced lies inside that piece, so each piece's front is the true front where the
  // segments' midpoints lie in the piece; a boundary segment no piece advanced is on the front of
  // every piece it meets and taken once, by its midpoint.
  // With keep_triangles the pieces' triangles are renumbered into one triangulation (nodes as in
  // `all`, half-edges one piece after another), which the seams' front extends: a segment it
  // takes from a piece keeps its right half-edge.
  std::vector<Vec2> all = points;
  {
    std::size_t count = all.size();
    for (const InteriorPoints& part : parts) count += part.points.size();
    all.reserve(count);
  }
  Segments seams;
  std::vector<std::uint32_t> rights;
  FrontTriangulation formed;
  if (options.keep_triangles) {
    // With room for the seams' triangles (a few per segment the pieces leave to the seams: 3.5
    // at 1e6 and at 1e7, about 1 % of the triangles), so that the arrays are not copied into
    // larger ones at their largest.
    std::size_t half_edges = 0, open = 0;
    for (const InteriorPoints& part : parts) {
      half_edges += part.triangulation.origin.size();
      open += part.triangulation.open.size();
    }
    const std::size_t room = 3 * std::max(8 * open, half_edges / 3 / 50);
    formed.origin.reserve(half_edges + room);
    formed.twin.reserve(half_edges + room);
  }
  InteriorPoints result;
  for (std::size_t k = 0; k < pieces; ++k) {
    const std::uint32_t first_new = static_cast<std::uint32_t>(points.size());
    const std::uint32_t offset = static_cast<std::uint32_t>(all.size());
    auto global = [&](std::uint32_t id) { return id < first_new ? id : id - first_new + offset; };
    auto at = [&](std::uint32_t id) { return id < first_new ? points[id] : parts[k].points[id - first_new]; };
    // The piece's triangles (none without keep_triangles) and the segments it left open that
    // it owns.
    FrontTriangulation& piece = parts[k].triangulation;
    const auto edge_offset = static_cast<std::uint32_t>(formed.origin.size());
    auto edge = [edge_offset](std::uint32_t e) { return e == kNone ? kNone : e + edge_offset; };
    for (std::uint32_t v : piece.origin) formed.origin.push_back(global(v));
    for (std::uint32_t e : piece.twin) formed.twin.push_back(edge(e));
    for (const FrontTriangulation::Open& o : piece.open) {
      if (!fences[k].owns(0.5 * (at(o.a) + at(o.b)))) continue;
      seams.emplace_back(global(o.a), global(o.b));
      rights.push_back(edge(o.right));
    }
    piece = {};
    all.insert(all.end(), parts[k].points.begin(), parts[k].points.end());
    add_stats(result.stats, parts[k].stats);
    parts[k].points = {};
    // The piece's arrays, freed, are as large as what the merged ones take next: given back, the
    // merged arrays grow into the same memory (at 1e6 the peak of the stage was 1.7 times the
    // pieces' results without this).
    detail::give_back_free_memory();
  }
  // The seams' front needs only the points on its front: the ends of its segments (no other
  // point can join a front but a new one). They are numbered in their order in `all`, so every
  // choice that compares ids compares them as before; the seams' own points follow, as in `all`.
  // Its per-point arrays then stay as small as the seams.
  std::vector<std::uint32_t> global_of;
  for (auto [a, b] : seams) global_of.insert(global_of.end(), {a, b});
  std::sort(global_of.begin(), global_of.end());
  global_of.erase(std::unique(global_of.begin(), global_of.end()), global_of.end());
  auto local = [&](std::uint32_t v) {
    return static_cast<std::uint32_t>(std::lower_bound(global_of.begin(), global_of.end(), v) - global_of.begin());
  };
  std::vector<Vec2> seam_points;
  seam_points.reserve(global_of.size());
  for (std::uint32_t v : global_of) seam_points.push_back(all[v]);
  for (auto& [a, b] : seams) {
    a = local(a);
    b = local(b);
  }
  const auto known = static_cast<std::uint32_t>(global_of.size());
  const auto first_edge = static_cast<std::uint32_t>(formed.origin.size());
  InteriorPoints seam = Advancer(std::move(seam_points), seams, size, options, Fence{}, std::move(formed), rights).run();
  // Back to `all`'s numbering: the seams' triangles and what they left open.
  const auto offset = static_cast<std::uint32_t>(all.size());
  auto global = [&](std::uint32_t v) { return v < known ? global_of[v] : v - known + offset; };
  result.triangulation = std::move(seam.triangulation);
  for (std::size_t e = first_edge; e < result.triangulation.origin.size(); ++e) {
    result.triangulation.origin[e] = global(result.triangulation.origin[e]);
  }
  for (FrontTriangulation::Open& o : result.triangulation.open) {
    o.a = global(o.a);
    o.b = global(o.b);
  }
  all.insert(all.end(), seam.points.begin(), seam.points.end());
  add_stats(result.stats, seam.stats);
  result.stats.seam_steps = seam.stats.steps;
  result.stats.seam_points = seam.stats.points_added;
  result.stats.pieces = static_cast<int>(pieces);
  all.erase(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(points.size()));
  result.points = std::move(all);
  return result;
}

}  // namespace frontmesh
