// Stage (2): interior points by the advancing front. See front.h.
#include <algorithm>
#include <cmath>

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

class Advancer {
 public:
  Advancer(const std::vector<Vec2>& boundary, const std::vector<std::vector<std::uint32_t>>& loops,
           const SizeField& size, const FrontOptions& options)
      : points_(boundary),
        size_(size),
        options_(options),
        // The index's leaves follow rho: its construction evaluates rho a few times per leaf
        // and may be long for fine meshes, so it watches the time limit too.
        index_(bounds(boundary),
               [&size, monitor = options.monitor](Vec2 p) {
                 if (monitor) monitor->poll("the advancing front (spatial index)");
                 return size.at_or_nan(p);
               },
               kLeafFactor),
        front_(points_, index_, options.strategy, options.seed) {
    for (const std::vector<std::uint32_t>& loop : loops) {
      for (std::size_t i = 0; i < loop.size(); ++i) front_.add(loop[i], loop[(i + 1) % loop.size()]);
    }
  }

  InteriorPoints run() {
    std::size_t boundary_count = points_.size();
    for (;;) {
      std::uint32_t s = front_.next();
      if (s == kNone) break;
      if (!front_.alive(s)) continue;
      if (options_.monitor) options_.monitor->poll("the advancing front (points placed)", stats_.points_added);
      ++stats_.steps;
      if (advance(s)) continue;
      if (int attempts = front_.failed_attempt(s); attempts < options_.max_attempts) {
        ++stats_.deferred;
        front_.defer(s, 1.0 + 0.75 * attempts);
      } else {
        ++stats_.set_aside;
      }
    }
    InteriorPoints result;
    result.points.assign(points_.begin() + static_cast<std::ptrdiff_t>(boundary_count), points_.end());
    result.stats = stats_;
    return result;
  }

 private:
  static BBox bounds(const std::vector<Vec2>& points) {
    BBox b;
    for (Vec2 p : points) b.add(p);
    return b;
  }

  // The triangle (a, b, q), counter-clockwise, lies in the unmeshed region next to front
  // segment s = a -> b: its new edges cross no front segment, it holds no active point, and its
  // new edges a -> q, q -> b are not already on the front in the same direction.
  bool triangle_fits(std::uint32_t s, std::uint32_t a, std::uint32_t b, std::uint32_t q, Vec2 pq) const {
    Vec2 pa = points_[a], pb = points_[b];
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
    if (!ok) return false;
    for_points_near(box, [&](const NearPoint& near) {
      std::uint32_t x = near.id;
      if (!ok || x == a || x == b || x == q) return;
      Vec2 px = near.p;
      if (orientation(pa, pb, px) != Sign::negative && orientation(pb, pq, px) != Sign::negative &&
          orientation(pq, pa, px) != Sign::negative) {
        ok = false;
      }
    });
    return ok;
  }

  // A new point at p keeps its distance from the front.
  bool clear_of_front(std::uint32_t s, Vec2 p, double d) const {
    double point_gap = options_.point_clearance * d, segment_gap = options_.segment_clearance * d;
    bool ok = true;
    for_points_near(box_around(p, point_gap), [&](const NearPoint& near) {
      if (ok && distance(near.p, p) < point_gap) ok = false;
    });
    if (!ok) return false;
    for_segments_near(box_around(p, segment_gap), [&](const NearSegment& near) {
      if (!ok || near.id == s) return;
      if (point_segment_distance(p, near.pu, near.pv) < segment_gap) ok = false;
    });
    return ok;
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
    index_.for_segments(box, [&](std::uint32_t t) {
      if (front_.alive(t)) f(near_segment(t));
    });
  }

  // Takes segment s: places a point over it or closes it with a front point. False when neither
  // is possible now.
  bool advance(std::uint32_t s) {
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
    gather_near(box_around(p, radius));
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
    return false;
  }

  bool close_with(std::uint32_t s, std::uint32_t a, std::uint32_t b, std::uint32_t x) {
    ++stats_.closed_with_existing;
    front_.remove(s);
    front_.add_or_cancel(a, x);
    front_.add_or_cancel(x, b);
    return true;
  }

  // size_known: the size at p was evaluated without error already (SizeField::at_or_nan gave a
  // number there, so operator() would give the same and not throw).
  bool place(std::uint32_t s, std::uint32_t a, std::uint32_t b, Vec2 p, bool size_known) {
    if (!size_known) (void)size_(p);  // inside the domain the size must be valid: this throws otherwise
    std::uint32_t x = static_cast<std::uint32_t>(points_.size());
    points_.push_back(p);
    front_.point_added(x);
    ++stats_.points_added;
    front_.remove(s);
    front_.add_or_cancel(a, x);
    front_.add_or_cancel(x, b);
    return true;
  }

  std::vector<Vec2> points_;
  const SizeField& size_;
  FrontOptions options_;
  QuadIndex index_;
  FrontState front_;
  FrontStats stats_;
  std::vector<std::pair<double, std::uint32_t>> candidates_;
  BBox near_box_;  // empty until the first step
  std::vector<NearPoint> near_points_;
  std::vector<NearSegment> near_segments_;
};

}  // namespace

InteriorPoints place_interior_points(const std::vector<Vec2>& points,
                                     const std::vector<std::vector<std::uint32_t>>& loops,
                                     const SizeField& size, const FrontOptions& options) {
  Advancer advancer(points, loops, size, options);
  return advancer.run();
}

}  // namespace frontmesh
