#include "support/random_models.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "frontmesh/predicates.h"

namespace frontmesh::testing {

// ---------------------------------------------------------------------------------------------
// Sources of choices

std::uint64_t SeededChoices::next() {
  state_ += 0x9E3779B97F4A7C15ull;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double SeededChoices::unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

std::uint32_t SeededChoices::below(std::uint32_t n) {
  // Lemire's multiply-shift; the bias (below 2^-32 for our small n) does not matter here.
  return static_cast<std::uint32_t>(((next() >> 32) * static_cast<std::uint64_t>(n)) >> 32);
}

std::uint32_t ByteChoices::byte() { return at_ < size_ ? data_[at_++] : 0u; }

double ByteChoices::unit() {
  std::uint32_t v = byte() << 8;
  v |= byte();
  return static_cast<double>(v) / 65536.0;
}

std::uint32_t ByteChoices::below(std::uint32_t n) {
  if (n <= 1) return 0;
  std::uint32_t v = byte();
  if (n > 256) v = (v << 8) | byte();
  return v % n;
}

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kSamplesPerCurve = 24;
constexpr double kEquilateral = 0.4330127018922193;  // sqrt(3) / 4

std::string num(double v) { return fmt::format("{:.17g}", v); }

// ---------------------------------------------------------------------------------------------
// A model under construction, in unit coordinates (the outer loop within [-1, 1]^2).

struct DraftCurve {
  CurveKind kind;
  std::vector<int> points;  // 0-based indices into Draft::points
};

struct Draft {
  std::vector<Vec2> points;
  std::vector<DraftCurve> curves;
  std::vector<std::vector<int>> loops;  // signed 1-based curve numbers; loops[0] is the outer one
  std::vector<Curve> built;             // curves[i] as a Curve (unit coordinates), for sampling
  std::vector<std::string> words;       // for the description

  int point(Vec2 p) {
    points.push_back(p);
    return static_cast<int>(points.size()) - 1;
  }
  // Adds a curve and returns its 1-based number, or 0 when the Curve refuses the definition.
  int curve(CurveKind kind, std::vector<int> ids) {
    std::vector<Vec2> xy;
    std::vector<int> one_based;
    for (int p : ids) {
      xy.push_back(points[static_cast<std::size_t>(p)]);
      one_based.push_back(p + 1);
    }
    int id = static_cast<int>(curves.size()) + 1;
    try {
      built.emplace_back(id, kind, one_based, xy);
    } catch (const InputError&) {
      return 0;
    }
    curves.push_back(DraftCurve{kind, std::move(ids)});
    return id;
  }
};

// An edge of a polygon from a to b as a Line or a curve bulging by up to `bulge` times the chord
// to either side. Returns the signed curve number as the loop runs it (from a to b); reversed
// definitions are drawn too, so loops use negative references.
int edge(Draft& d, Choices& c, int a, int b, double curved, double bulge) {
  const Vec2 pa = d.points[static_cast<std::size_t>(a)], pb = d.points[static_cast<std::size_t>(b)];
  const Vec2 chord = pb - pa;
  const Vec2 normal = perp_left(chord);  // length of the chord
  const bool reverse = c.chance(0.3);
  auto finish = [&](CurveKind kind, std::vector<int> ids) {
    if (reverse) std::reverse(ids.begin(), ids.end());
    int id = d.curve(kind, ids);
    if (id == 0) {  // the Curve refused it (should not happen): fall back to a Line
      ids = reverse ? std::vector<int>{b, a} : std::vector<int>{a, b};
      id = d.curve(CurveKind::line, ids);
    }
    return reverse ? -id : id;
  };
  if (!c.chance(curved)) return finish(CurveKind::line, {a, b});
  const double side = c.chance(0.5) ? 1.0 : -1.0;
  switch (c.below(3)) {
    case 0: {  // Circle: sagitta s = h * chord; centre on the bisector, on the other side
      const double h = c.uniform(0.03, bulge);
      const double half = 0.5;  // in chord lengths
      const double radius = (half * half + h * h) / (2 * h);
      const Vec2 centre = pa + 0.5 * chord - side * (radius - h) * normal;
      int k = d.point(centre);
      d.words.push_back("arc");
      return finish(CurveKind::circle, {a, k, b});
    }
    case 1: {  // clamped BSpline with 2-4 inner control points
      const int inner = c.integer(2, 4);
      std::vector<int> ids{a};
      for (int i = 1; i <= inner; ++i) {
        double t = static_cast<double>(i) / (inner + 1);
        double h = side * c.uniform(0.0, 1.4 * bulge);
        ids.push_back(d.point(pa + t * chord + h * normal));
      }
      ids.push_back(b);
      d.words.push_back("bspline");
      return finish(CurveKind::bspline, ids);
    }
    default: {  // Catmull-Rom Spline through 1-2 inner points
      const int inner = c.integer(1, 2);
      std::vector<int> ids{a};
      for (int i = 1; i <= inner; ++i) {
        double t = static_cast<double>(i) / (inner + 1);
        double h = side * c.uniform(0.0, 0.8 * bulge);
        ids.push_back(d.point(pa + t * chord + h * normal));
      }
      ids.push_back(b);
      d.words.push_back("spline");
      return finish(CurveKind::spline, ids);
    }
  }
}

std::vector<double> random_angles(Choices& c, int n, double min_weight) {
  std::vector<double> weights(static_cast<std::size_t>(n));
  double total = 0.0;
  for (double& w : weights) total += (w = c.uniform(min_weight, 1.0));
  std::vector<double> angles;
  double at = c.uniform(0.0, 2 * kPi);
  for (double w : weights) {
    angles.push_back(at);
    at += 2 * kPi * w / total;
  }
  return angles;
}

// Star-shaped polygon around the origin.
std::vector<Vec2> star_polygon(Choices& c) {
  const int n = c.integer(3, 12);
  std::vector<Vec2> corners;
  for (double a : random_angles(c, n, 0.35)) {
    double r = c.uniform(0.45, 1.0);
    corners.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return corners;
}

bool cross_properly(Vec2 p, Vec2 q, Vec2 r, Vec2 s) { return segments_cross_properly(p, q, r, s); }

// Random points in [-1, 1]^2 joined in order, then untangled by 2-opt: while two edges cross,
// reverse the path between them. Each move shortens the perimeter, so it ends; the cap only
// guards against rounding.
std::vector<Vec2> untangled_polygon(Choices& c) {
  const int n = c.integer(4, 14);
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) p.push_back({c.uniform(-1, 1), c.uniform(-1, 1)});
  for (int moves = 0; moves < 20000; ++moves) {
    bool changed = false;
    for (int i = 0; i < n && !changed; ++i) {
      for (int j = i + 2; j < n && !changed; ++j) {
        if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
        if (cross_properly(p[i], p[i + 1], p[j], p[(j + 1) % n])) {
          std::reverse(p.begin() + i + 1, p.begin() + j + 1);
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
  return p;
}

// ---------------------------------------------------------------------------------------------
// Sampled geometry: polylines of the curves, their clearances, point location.

struct Segment {
  Vec2 a, b;
  int curve;  // 0-based
};

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 ab = b - a;
  double len2 = norm2(ab);
  double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + t * ab);
}

double segment_distance(const Segment& s, const Segment& t) {
  if (segments_intersect(s.a, s.b, t.a, t.b)) return 0.0;
  return std::min({point_segment_distance(s.a, t.a, t.b), point_segment_distance(s.b, t.a, t.b),
                   point_segment_distance(t.a, s.a, s.b), point_segment_distance(t.b, s.a, s.b)});
}

struct Sampled {
  std::vector<std::vector<Vec2>> loops;  // closed polylines (last point != first)
  std::vector<Segment> segments;
  std::vector<int> loop_of_curve;        // 0-based loop of each curve
};

Sampled sample(const Draft& d) {
  Sampled s;
  s.loop_of_curve.assign(d.curves.size(), -1);
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    std::vector<Vec2> poly;
    for (int signed_id : d.loops[l]) {
      const int c = std::abs(signed_id) - 1;
      s.loop_of_curve[static_cast<std::size_t>(c)] = static_cast<int>(l);
      const Curve& curve = d.built[static_cast<std::size_t>(c)];
      Vec2 previous = curve.eval(signed_id > 0 ? 0.0 : 1.0);
      for (int k = 1; k <= kSamplesPerCurve; ++k) {
        double u = static_cast<double>(k) / kSamplesPerCurve;
        Vec2 q = curve.eval(signed_id > 0 ? u : 1.0 - u);
        s.segments.push_back(Segment{previous, q, c});
        poly.push_back(previous);
        previous = q;
      }
    }
    s.loops.push_back(std::move(poly));
  }
  return s;
}

// Crossing number against a closed polyline (floating point; used only well away from it).
bool inside(const std::vector<Vec2>& poly, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

double distance_to_loop(const std::vector<Vec2>& poly, Vec2 p) {
  double best = INFINITY;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    best = std::min(best, point_segment_distance(p, poly[i], poly[(i + 1) % poly.size()]));
  }
  return best;
}

// Curves that share an end point within a loop are neighbours (they meet at a corner).
bool neighbours(const Draft& d, int c0, int c1) {
  if (c0 == c1) return true;
  const auto& a = d.curves[static_cast<std::size_t>(c0)].points;
  const auto& b = d.curves[static_cast<std::size_t>(c1)].points;
  return a.front() == b.front() || a.front() == b.back() || a.back() == b.front() || a.back() == b.back();
}

// Clearance between every pair of curves (infinity for neighbours), from the samples; -1 when
// the sampled loops are not simple (segments of neighbouring curves, or of one curve, that are
// not consecutive cross).
std::vector<std::vector<double>> clearances(const Draft& d, const Sampled& s, bool& simple) {
  const std::size_t n = d.curves.size();
  std::vector<std::vector<double>> gap(n, std::vector<double>(n, INFINITY));
  simple = true;
  for (std::size_t i = 0; i < s.segments.size(); ++i) {
    const Segment& p = s.segments[i];
    BBox bp;
    bp.add(p.a);
    bp.add(p.b);
    for (std::size_t j = i + 1; j < s.segments.size(); ++j) {
      const Segment& q = s.segments[j];
      const bool near = neighbours(d, p.curve, q.curve);
      if (near) {
        // Consecutive samples share an end; anything else must not even touch.
        if (p.a == q.a || p.a == q.b || p.b == q.a || p.b == q.b) continue;
        if (segments_intersect(p.a, p.b, q.a, q.b)) simple = false;
        continue;
      }
      double& g = gap[static_cast<std::size_t>(p.curve)][static_cast<std::size_t>(q.curve)];
      BBox bq;
      bq.add(q.a);
      bq.add(q.b);
      // Boxes farther apart than the best gap so far cannot improve it.
      double dx = std::max({0.0, bq.lo.x - bp.hi.x, bp.lo.x - bq.hi.x});
      double dy = std::max({0.0, bq.lo.y - bp.hi.y, bp.lo.y - bq.hi.y});
      if (std::hypot(dx, dy) >= g) continue;
      g = std::min(g, segment_distance(p, q));
      gap[static_cast<std::size_t>(q.curve)][static_cast<std::size_t>(p.curve)] = g;
    }
  }
  return gap;
}

// Largest curvature |P' x P''| / |P'|^3 of a curve, sampled finely.
double max_curvature(const Curve& curve) {
  if (curve.kind() == CurveKind::line) return 0.0;
  double best = 0.0;
  for (int k = 0; k <= 96; ++k) {
    double u = k / 96.0;
    Vec2 d1 = curve.derivative(u), d2 = curve.second_derivative(u);
    double speed = norm(d1);
    if (speed > 0) best = std::max(best, std::fabs(cross(d1, d2)) / (speed * speed * speed));
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Size fields in unit coordinates: a C++ function and the same formula as MathEval text of
// the unit coordinates (given as the texts `u` and `v`).

struct SizeShape {
  std::string name;
  std::function<double(Vec2)> f;
  std::function<std::string(const std::string& u, const std::string& v)> text;
  bool point_sizes = false;
};

SizeShape draw_size(Choices& c, const BBox& box, bool clamped) {
  const double theta = c.uniform(0, 2 * kPi), ct = std::cos(theta), st = std::sin(theta);
  // The range of the projection on the direction theta over the box.
  double t0 = INFINITY, t1 = -INFINITY;
  for (Vec2 corner : {box.lo, box.hi, Vec2{box.lo.x, box.hi.y}, Vec2{box.hi.x, box.lo.y}}) {
    double t = corner.x * ct + corner.y * st;
    t0 = std::min(t0, t);
    t1 = std::max(t1, t);
  }
  const double span = std::max(t1 - t0, 1e-3);
  auto projection = [=](const std::string& u, const std::string& v) {
    return fmt::format("({} * {} + {} * {})", u, num(ct), v, num(st));
  };
  // Linear across the box; with `clamped` held between 1 and the ratio outside it, so the
  // size stays positive wherever the mesher samples it (see RandomModelOptions).
  auto graded = [&](double ratio, const char* name) {
    SizeShape s;
    s.name = fmt::format("{} {:.3g}:1", name, ratio);
    s.f = [=](Vec2 p) {
      double t = (p.x * ct + p.y * st - t0) / span;
      return 1.0 + (ratio - 1.0) * (clamped ? std::clamp(t, 0.0, 1.0) : t);
    };
    s.text = [=](const std::string& u, const std::string& v) {
      std::string t = fmt::format("({} - ({})) / {}", projection(u, v), num(t0), num(span));
      if (clamped) t = "min(1, max(0, " + t + "))";
      return fmt::format("(1 + {} * {})", num(ratio - 1.0), t);
    };
    return s;
  };
  switch (c.below(8)) {
    case 0: {
      SizeShape s;
      s.name = "constant";
      s.f = [](Vec2) { return 1.0; };
      s.text = [](const std::string&, const std::string&) { return std::string("1"); };
      return s;
    }
    case 1: return graded(c.uniform(1.5, 4.0), "linear");
    case 2: return graded(10.0, "gradient");
    case 3: return graded(100.0, "gradient");
    case 4: {  // radial: ratio k from a centre out to radius R, constant beyond
      const double k = std::array<double, 3>{3.0, 10.0, 100.0}[c.below(3)];
      const Vec2 centre{c.uniform(box.lo.x, box.hi.x), c.uniform(box.lo.y, box.hi.y)};
      const double reach = c.uniform(0.3, 1.5);
      SizeShape s;
      s.name = fmt::format("radial {:.3g}:1", k);
      s.f = [=](Vec2 p) { return 1.0 + (k - 1.0) * std::min(1.0, distance(p, centre) / reach); };
      s.text = [=](const std::string& u, const std::string& v) {
        return fmt::format("(1 + {} * min(1, sqrt(({} - ({}))^2 + ({} - ({}))^2) / {}))", num(k - 1.0), u,
                           num(centre.x), v, num(centre.y), num(reach));
      };
      return s;
    }
    case 5: {  // a discontinuous step across a line
      double k = c.uniform(0.2, 5.0);
      if (std::fabs(k - 1.0) < 0.2) k = 3.0;
      const double cut = t0 + c.uniform(0.2, 0.8) * span;
      SizeShape s;
      s.name = fmt::format("step {:.3g}", k);
      s.f = [=](Vec2 p) { return p.x * ct + p.y * st < cut ? 1.0 : k; };
      s.text = [=](const std::string& u, const std::string& v) {
        return fmt::format("({} < {} ? 1 : {})", projection(u, v), num(cut), num(k));
      };
      return s;
    }
    case 6: {  // a smooth wave between 0.4 and 1.6
      const double omega = c.uniform(2.0, 8.0), phase = c.uniform(0, 2 * kPi);
      SizeShape s;
      s.name = fmt::format("wave {:.3g}", omega);
      s.f = [=](Vec2 p) { return 1.0 + 0.6 * std::sin(omega * p.x + phase) * std::cos(omega * p.y); };
      s.text = [=](const std::string& u, const std::string& v) {
        return fmt::format("(1 + 0.6 * sin({} * {} + {}) * cos({} * {}))", num(omega), u, num(phase), num(omega), v);
      };
      return s;
    }
    default: {
      SizeShape s;
      s.name = "point sizes";
      s.f = [](Vec2) { return 1.0; };
      s.point_sizes = true;
      return s;
    }
  }
}

// The integral of dA / f^2 over the sampled domain (midpoint rule on a 40 x 40 grid).
double inverse_square_integral(const Sampled& s, const BBox& box, const std::function<double(Vec2)>& f) {
  constexpr int kCells = 40;
  const double w = box.width() / kCells, h = box.height() / kCells;
  double sum = 0.0;
  int cells = 0;
  for (int i = 0; i < kCells; ++i) {
    for (int j = 0; j < kCells; ++j) {
      Vec2 p{box.lo.x + (i + 0.5) * w, box.lo.y + (j + 0.5) * h};
      if (!inside(s.loops[0], p)) continue;
      bool in_hole = false;
      for (std::size_t l = 1; l < s.loops.size() && !in_hole; ++l) in_hole = inside(s.loops[l], p);
      if (in_hole) continue;
      double v = f(p);
      sum += 1.0 / (v * v);
      ++cells;
    }
  }
  // A thin domain may miss every cell centre: count one cell then.
  if (cells == 0) sum = 1.0 / (f(s.loops[0][0]) * f(s.loops[0][0]));
  return sum * w * h;
}

// ---------------------------------------------------------------------------------------------

struct Attempt {
  Draft draft;
  std::string outer_name;
  std::vector<std::string> hole_names;
  bool valid = true;
};

Attempt draw_geometry(Choices& c, const RandomModelOptions& options, int attempt) {
  Attempt a;
  Draft& d = a.draft;
  // Later attempts draw simpler shapes, so the retry loop always ends with a valid model.
  const double curved = attempt < 8 ? 0.45 : (attempt < 14 ? 0.2 : 0.0);
  const std::uint32_t family = c.below(10);
  std::vector<int> outer;
  if (family < 2) {  // round: a circle of arcs or a periodic BSpline
    const int n = c.integer(3, 6);
    const std::vector<double> angles = random_angles(c, n, 0.7);
    const bool arcs = c.chance(0.6);
    if (arcs) {
      const int centre = d.point({0, 0});
      std::vector<int> ids;
      for (double t : angles) ids.push_back(d.point({std::cos(t), std::sin(t)}));
      for (int i = 0; i < n; ++i) {
        int id = d.curve(CurveKind::circle, {ids[i], centre, ids[(i + 1) % n]});
        if (id == 0) id = d.curve(CurveKind::line, {ids[i], ids[(i + 1) % n]});
        outer.push_back(id);
      }
      a.outer_name = fmt::format("circle of {} arcs", n);
    } else {
      std::vector<int> ids;
      for (double t : random_angles(c, n + 2, 0.5)) {
        double r = c.uniform(0.7, 1.0);
        ids.push_back(d.point({r * std::cos(t), r * std::sin(t)}));
      }
      ids.push_back(ids.front());
      outer.push_back(d.curve(CurveKind::bspline, ids));
      a.outer_name = fmt::format("periodic bspline of {}", n + 2);
    }
  } else {
    const bool star = family < 6;
    const std::vector<Vec2> corners = star ? star_polygon(c) : untangled_polygon(c);
    std::vector<int> ids;
    for (Vec2 p : corners) ids.push_back(d.point(p));
    const int n = static_cast<int>(ids.size());
    for (int i = 0; i < n; ++i) outer.push_back(edge(d, c, ids[i], ids[(i + 1) % n], curved, 0.22));
    a.outer_name = fmt::format("{} polygon of {}", star ? "star" : "untangled", n);
  }
  if (outer.empty() || std::count(outer.begin(), outer.end(), 0) > 0) {
    a.valid = false;
    return a;
  }
  if (c.chance(0.5)) {  // run the loop the other way round
    std::reverse(outer.begin(), outer.end());
    for (int& id : outer) id = -id;
  }
  d.loops.push_back(outer);

  const Sampled outer_samples = sample(d);
  const BBox box = [&] {
    BBox b;
    for (Vec2 p : outer_samples.loops[0]) b.add(p);
    return b;
  }();
  // Holes: a disk (centre, radius) strictly inside the outer loop and apart from the others.
  const int holes = options.max_holes > 0 ? c.integer(0, options.max_holes) : 0;
  std::vector<std::pair<Vec2, double>> disks;
  const double gap = 0.03;
  for (int h = 0; h < holes; ++h) {
    bool placed = false;
    Vec2 centre;
    double radius = 0;
    for (int tries = 0; tries < 30 && !placed; ++tries) {
      radius = c.uniform(0.05, 0.28);
      centre = {c.uniform(box.lo.x, box.hi.x), c.uniform(box.lo.y, box.hi.y)};
      if (!options.ensure_valid) {
        placed = true;
        break;
      }
      if (!inside(outer_samples.loops[0], centre)) continue;
      if (distance_to_loop(outer_samples.loops[0], centre) < radius + gap) continue;
      placed = std::all_of(disks.begin(), disks.end(), [&](const auto& other) {
        return distance(other.first, centre) >= other.second + radius + gap;
      });
    }
    if (!placed) continue;
    disks.push_back({centre, radius});
    std::vector<int> loop;
    const std::uint32_t kind = c.below(3);
    if (kind == 0) {
      const int arcs = c.chance(0.6) ? 4 : 3;
      const double phase = c.chance(0.3) ? 0.0 : c.uniform(0, 2 * kPi);
      const int k = d.point(centre);
      std::vector<int> ids;
      for (int i = 0; i < arcs; ++i) {
        double t = phase + 2 * kPi * i / arcs;
        ids.push_back(d.point(centre + radius * Vec2{std::cos(t), std::sin(t)}));
      }
      for (int i = 0; i < arcs; ++i) loop.push_back(d.curve(CurveKind::circle, {ids[i], k, ids[(i + 1) % arcs]}));
      a.hole_names.push_back(fmt::format("circle of {} arcs", arcs));
    } else if (kind == 1) {
      const int m = c.integer(3, 7);
      std::vector<int> ids;
      for (double t : random_angles(c, m, 0.6)) {
        ids.push_back(d.point(centre + c.uniform(0.5, 1.0) * radius * Vec2{std::cos(t), std::sin(t)}));
      }
      for (int i = 0; i < m; ++i) loop.push_back(d.curve(CurveKind::line, {ids[i], ids[(i + 1) % m]}));
      a.hole_names.push_back(fmt::format("polygon of {}", m));
    } else {
      const int m = c.integer(4, 8);
      std::vector<int> ids;
      for (double t : random_angles(c, m, 0.6)) {
        ids.push_back(d.point(centre + c.uniform(0.6, 1.0) * radius * Vec2{std::cos(t), std::sin(t)}));
      }
      ids.push_back(ids.front());
      loop.push_back(d.curve(CurveKind::bspline, ids));
      a.hole_names.push_back(fmt::format("periodic bspline of {}", m));
    }
    if (std::count(loop.begin(), loop.end(), 0) > 0) {
      a.valid = false;
      return a;
    }
    if (c.chance(0.5)) {
      std::reverse(loop.begin(), loop.end());
      for (int& id : loop) id = -id;
    }
    d.loops.push_back(loop);
  }
  return a;
}

Attempt fallback_geometry() {
  Attempt a;
  std::vector<int> ids, loop;
  for (int i = 0; i < 6; ++i) ids.push_back(a.draft.point({std::cos(i * kPi / 3), std::sin(i * kPi / 3)}));
  for (int i = 0; i < 6; ++i) loop.push_back(a.draft.curve(CurveKind::line, {ids[i], ids[(i + 1) % 6]}));
  a.draft.loops.push_back(loop);
  a.outer_name = "regular hexagon (fallback)";
  return a;
}

}  // namespace

RandomModel random_model(std::uint64_t seed, const RandomModelOptions& options) {
  SeededChoices choices(seed);
  RandomModel m = random_model(choices, options);
  m.description = fmt::format("seed {}: {}", seed, m.description);
  m.geo = "// " + m.description + "\n" + m.geo;
  return m;
}

// One draw; with `fallback` the geometry is the regular hexagon at once.
static RandomModel draw_model(Choices& c, const RandomModelOptions& options, bool fallback) {
  Attempt a;
  Sampled samples;
  std::vector<std::vector<double>> gaps;
  for (int attempt = 0;; ++attempt) {
    if (attempt > 40 || fallback) {  // the draws keep failing: a regular hexagon, always valid
      a = fallback_geometry();
      samples = sample(a.draft);
      bool simple = true;
      gaps = clearances(a.draft, samples, simple);
      break;
    }
    a = draw_geometry(c, options, attempt);
    if (!a.valid) continue;
    samples = sample(a.draft);
    bool simple = true;
    gaps = clearances(a.draft, samples, simple);
    if (!options.ensure_valid) break;
    double least = INFINITY;
    for (const auto& row : gaps) least = std::min(least, *std::min_element(row.begin(), row.end()));
    if (simple && least >= 0.02) break;
  }
  Draft& d = a.draft;
  BBox box;
  for (Vec2 p : samples.loops[0]) box.add(p);

  // Size: f scaled by s so that the predicted count lands in the target range.
  // (A periodic outer loop with point sizes only, finding F2, is drawn like any other model.)
  SizeShape shape = draw_size(c, box, options.clamp_linear_sizes);
  const double target = c.uniform(options.target_min, options.target_max);
  const double integral = inverse_square_integral(samples, box, shape.f);
  double s = std::sqrt(integral / (kEquilateral * target));
  std::vector<double> lc(d.points.size(), 0.0);
  if (shape.point_sizes) {
    for (double& v : lc) v = c.uniform(0.6, 1.6);
  }
  if (options.coarse_safe) {
    // Chord deviation kappa L^2 / 8 of the longest segment L <= min(length, 1.5 rho_max) of
    // each curve; neighbours meet at corners and are exempt.
    const std::size_t n = d.curves.size();
    std::vector<double> kappa(n), length(n), f_max(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      kappa[i] = max_curvature(d.built[i]);
      length[i] = d.built[i].length();
      for (int k = 0; k <= kSamplesPerCurve; ++k) {
        Vec2 p = d.built[i].eval(static_cast<double>(k) / kSamplesPerCurve);
        f_max[i] = std::max(f_max[i], shape.f(p));
      }
      if (shape.point_sizes) {
        for (int p : d.curves[i].points) f_max[i] = std::max(f_max[i], lc[static_cast<std::size_t>(p)]);
      }
    }
    auto deviation = [&](std::size_t i) {
      double l = std::min(length[i], 1.5 * s * f_max[i]);
      return 1.5 * kappa[i] * l * l / 8.0;
    };
    // Smaller sizes mean more triangles: stop at three times the largest target.
    const double s_floor = s * std::sqrt(target / (3.0 * options.target_max));
    for (int shrink = 0; shrink < 40 && s * 0.85 >= s_floor; ++shrink) {
      bool fine = true;
      for (std::size_t i = 0; i < n && fine; ++i) {
        for (std::size_t j = i + 1; j < n && fine; ++j) {
          if (std::isfinite(gaps[i][j]) && deviation(i) + deviation(j) >= 0.5 * gaps[i][j]) fine = false;
        }
      }
      if (fine) break;
      s *= 0.85;
    }
  }

  // Scale and shift.
  double scale = 1.0;
  Vec2 offset{0, 0};
  if (options.vary_scale && c.chance(0.25)) {
    static constexpr std::array<double, 8> kScales = {0x1.0p-20, 0x1.0p-10, 1e-3, 1e-6, 1e3, 1e6, 0x1.0p20, 7.0};
    scale = kScales[c.below(kScales.size())];
    if (c.chance(0.4)) {
      double reach = scale * std::pow(10.0, c.integer(1, 6));
      offset = {c.uniform(-reach, reach), c.uniform(-reach, reach)};
    }
  }
  auto place = [&](Vec2 p) { return Vec2{scale * p.x + offset.x, scale * p.y + offset.y}; };

  RandomModel m;
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    m.model.add_point(Point{static_cast<int>(i) + 1, place(d.points[i]), scale * s * lc[i], {}});
  }
  for (std::size_t i = 0; i < d.curves.size(); ++i) {
    std::vector<int> ids;
    std::vector<Vec2> xy;
    for (int p : d.curves[i].points) {
      ids.push_back(p + 1);
      xy.push_back(m.model.point(p + 1).xy);
    }
    m.model.add_curve(Curve(static_cast<int>(i) + 1, d.curves[i].kind, ids, xy));
  }
  std::vector<int> loop_ids;
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    CurveLoop loop;
    loop.id = static_cast<int>(l) + 1;
    for (int id : d.loops[l]) loop.curves.push_back(CurveRef{std::abs(id), id < 0});
    m.model.add_loop(loop);
    loop_ids.push_back(loop.id);
  }
  m.model.add_surface(PlaneSurface{1, loop_ids, {}});
  if (!shape.point_sizes) {
    const std::string u = scale == 1.0 && offset == Vec2{0, 0}
                              ? std::string("x")
                              : fmt::format("((x - ({})) / {})", num(offset.x), num(scale));
    const std::string v = scale == 1.0 && offset == Vec2{0, 0}
                              ? std::string("y")
                              : fmt::format("((y - ({})) / {})", num(offset.y), num(scale));
    FieldSpec field;
    field.id = 1;
    field.type = "MathEval";
    field.options["F"] = FieldOption{fmt::format("{} * {}", num(scale * s), shape.text(u, v)), {}};
    m.model.set_field(field);
    m.model.background_field = 1;
  }

  if (options.vary_options) {
    const std::uint32_t strategy = c.below(10);
    m.options.strategy = strategy < 6 ? Strategy::heap : (strategy < 8 ? Strategy::random : Strategy::fifo);
    m.options.seed = 1 + c.below(1000);
    const std::uint32_t triangulator = c.below(10);
    m.options.triangulator = triangulator < 6 ? Triangulator::front
                                              : (triangulator < 8 ? Triangulator::incremental : Triangulator::frontal);
    const std::uint32_t smooth = c.below(10);
    m.options.smooth = smooth < 6 ? -1 : (smooth < 8 ? 0 : static_cast<int>(1 + c.below(5)));
    // Stage 2 in pieces for a few hundred triangles (the default starts at 400,000).
    if (c.chance(0.3)) m.options.piece_triangles = static_cast<double>(20 + c.below(200));
  }

  std::string holes = a.hole_names.empty() ? std::string("no holes") : "holes:";
  for (const std::string& h : a.hole_names) holes += " [" + h + "]";
  std::string curves;
  for (const char* kind : {"arc", "bspline", "spline"}) {
    auto count = std::count(d.words.begin(), d.words.end(), kind);
    if (count > 0) curves += fmt::format(" {} {}", count, kind);
  }
  m.description = fmt::format("{}{}{}, {}, size {} (about {:.0f} triangles), scale {:g} offset ({:g}, {:g}), {}", a.outer_name,
                              curves.empty() ? "" : " with", curves, holes, shape.name,
                              integral / (kEquilateral * s * s), scale, offset.x, offset.y,
                              options_to_arguments(m.options));
  m.geo = model_to_geo(m.model);
  return m;
}

RandomModel random_model(Choices& c, const RandomModelOptions& options) {
  // The sampled checks above can miss a crossing near a shared corner that validate() finds
  // (sampling 24 points per curve): with ensure_valid such draws are redrawn, at most 8 times
  // before the hexagon.
  for (int round = 0;; ++round) {
    RandomModel m = draw_model(c, options, round >= 8);
    if (!options.ensure_valid || round >= 8) return m;
    try {
      validate(m.model);
      return m;
    } catch (const InvalidGeometry&) {
    }
  }
}

std::string model_to_geo(const Model& model) {
  std::string out;
  for (const Point& p : model.points()) {
    out += fmt::format("Point({}) = {{{}, {}, 0, {}}};\n", p.id, num(p.xy.x), num(p.xy.y), num(p.lc));
  }
  for (const Curve& c : model.curves()) {
    std::string ids;
    for (int id : c.point_ids()) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    out += fmt::format("{}({}) = {{{}}};\n", curve_kind_name(c.kind()), c.id(), ids);
  }
  for (const CurveLoop& l : model.loops()) {
    std::string ids;
    for (const CurveRef& r : l.curves) ids += (ids.empty() ? "" : ", ") + std::to_string(r.signed_id());
    out += fmt::format("Curve Loop({}) = {{{}}};\n", l.id, ids);
  }
  for (const PlaneSurface& s : model.surfaces()) {
    std::string ids;
    for (int id : s.loops) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    out += fmt::format("Plane Surface({}) = {{{}}};\n", s.id, ids);
  }
  for (const PhysicalGroup& g : model.physicals()) {
    static constexpr const char* kDim[] = {"Point", "Curve", "Surface"};
    std::string ids;
    for (int id : g.entities) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    std::string name = g.name.empty() ? std::string() : "\"" + g.name + "\", ";
    out += fmt::format("Physical {}({}{}) = {{{}}};\n", kDim[std::clamp(g.dim, 0, 2)], name, g.tag, ids);
  }
  for (const FieldSpec& f : model.fields) {
    out += fmt::format("Field[{}] = {};\n", f.id, f.type);
    for (const auto& [name, option] : f.options) {
      std::string value;
      if (const double* x = std::get_if<double>(&option.value)) {
        value = num(*x);
      } else if (const std::string* text = std::get_if<std::string>(&option.value)) {
        value = "\"" + *text + "\"";
      } else {
        for (double item : std::get<std::vector<double>>(option.value)) value += (value.empty() ? "" : ", ") + num(item);
        value = "{" + value + "}";
      }
      out += fmt::format("Field[{}].{} = {};\n", f.id, name, value);
    }
  }
  if (model.background_field != 0) out += fmt::format("Background Field = {};\n", model.background_field);
  const SizeOptions defaults;
  if (model.size.factor != defaults.factor) out += fmt::format("Mesh.MeshSizeFactor = {};\n", num(model.size.factor));
  if (model.size.min != defaults.min) out += fmt::format("Mesh.MeshSizeMin = {};\n", num(model.size.min));
  if (model.size.max != defaults.max) out += fmt::format("Mesh.MeshSizeMax = {};\n", num(model.size.max));
  if (model.size.from_points != defaults.from_points) {
    out += fmt::format("Mesh.MeshSizeFromPoints = {};\n", model.size.from_points ? 1 : 0);
  }
  if (model.size.extend_from_boundary != defaults.extend_from_boundary) {
    out += fmt::format("Mesh.MeshSizeExtendFromBoundary = {};\n", model.size.extend_from_boundary ? 1 : 0);
  }
  if (model.size.from_curvature != defaults.from_curvature) {
    out += fmt::format("Mesh.MeshSizeFromCurvature = {};\n", model.size.from_curvature);
  }
  if (model.smoothing >= 0) out += fmt::format("Mesh.Smoothing = {};\n", model.smoothing);
  return out;
}

std::string options_to_arguments(const Options& options) {
  std::string out = fmt::format("--strategy {}", strategy_name(options.strategy));
  if (options.strategy == Strategy::random) out += fmt::format(" --seed {}", options.seed);
  out += fmt::format(" --triangulator {}", triangulator_name(options.triangulator));
  if (options.smooth >= 0) out += fmt::format(" --smooth {}", options.smooth);
  if (options.piece_triangles != Options{}.piece_triangles) {
    out += fmt::format(" --piece-triangles {}", num(options.piece_triangles));
  }
  if (options.size_factor != 1.0) out += fmt::format(" --size-factor {}", num(options.size_factor));
  if (options.size_expression) out += fmt::format(" --size \"{}\"", *options.size_expression);
  return out;
}

}  // namespace frontmesh::testing
