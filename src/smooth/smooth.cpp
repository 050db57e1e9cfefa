// Stage (4): smoothing with Delaunay flips. See smooth.h.
//
// Every move is decided on the vertex's star, gathered once per vertex into a small array of
// (b, c) pairs: triangle (v, b, c) counter-clockwise for each outgoing half-edge v -> b.
//
//            c_1 ----- b_1 = c_0
//           /   \     /   \          a move of v is valid when every (v, b_i, c_i) stays
//         ...     v  ---- b_0        counter-clockwise (exact orient2d behind a floating-point
//           \   /     \   /          filter)
//            ...  ----- c_last
#include "frontmesh/smooth.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "frontmesh/predicates.h"
#include "frontmesh/quality.h"
#include "frontmesh/sizing.h"

#include "core/parallel.h"

namespace frontmesh {

namespace {

constexpr double kAlphaNorm = 3.4641016151377544;  // 2 sqrt(3)

// The triangles around one vertex, as the pairs (b, c) opposite to it.
//
// Every quantity of a triangle that does not depend on where the vertex is (the rim b - c and its
// squared length) is computed once per gather, not once per trial position. The trial formulas
// use p - b and p - c only: b - p is exactly -(p - b) in IEEE arithmetic, so cross(b - p, c - p)
// is exactly cross(p - b, p - c), and c.x - b.x exactly -(b - c).x; the values are those of the
// formulas written out.
//
// The coordinates are kept as separate arrays (x apart from y), and a trial position is measured
// in three loops: the per-triangle formulas, independent from triangle to triangle, so that the
// compiler computes two triangles at once in the packed SSE2 instructions (the same IEEE
// operations on each lane, so the same values); then the orientation checks; then the sums and
// the minimum, in triangle order as before. The arrays are filled to an even length (the last
// triangle repeated), so the packed loop has no odd remainder; the copy is never summed.
class Rings;

struct Star {
  static constexpr int kCapacity = 64;
  alignas(16) std::array<double, kCapacity> bx, by, cx, cy;
  alignas(16) std::array<double, kCapacity> rim_x, rim_y;  // b - c
  alignas(16) std::array<double, kCapacity> rim2;          // |b - c|^2
  int size = 0;
  int padded = 0;              // size rounded up to even
  double shortest = INFINITY;  // shortest edge from the vertex
  double mean_square = 0.0;    // mean squared length of the edges from the vertex

  Vec2 b(int i) const { return {bx[i], by[i]}; }
  Vec2 c(int i) const { return {cx[i], cy[i]}; }

  // The star of v, from its ring when `rings` holds one, else by walking the half-edges; false
  // when v is in no triangle or in more than kCapacity.
  bool gather(const HalfEdgeMesh& mesh, const Rings& rings, std::uint32_t v);

 private:
  // Appends the triangle (v at p, pb, pc).
  [[gnu::always_inline]] void add(Vec2 p, Vec2 pb, Vec2 pc, double& shortest_square) {
    const Vec2 rim = pb - pc;
    bx[size] = pb.x;
    by[size] = pb.y;
    cx[size] = pc.x;
    cy[size] = pc.y;
    rim_x[size] = rim.x;
    rim_y[size] = rim.y;
    rim2[size] = norm2(rim);
    double square = norm2(p - pb);
    shortest_square = std::min(shortest_square, square);
    mean_square += square;
    ++size;
  }

  // The even padding and the spoke lengths, once the triangles are in.
  bool finish(bool fits, double shortest_square) {
    padded = size;
    if (size % 2 == 1) {
      const int last = size - 1;
      bx[size] = bx[last];
      by[size] = by[last];
      cx[size] = cx[last];
      cy[size] = cy[last];
      rim_x[size] = rim_x[last];
      rim_y[size] = rim_y[last];
      rim2[size] = rim2[last];
      ++padded;
    }
    // One square root: it is monotonic and correctly rounded, so this is the shortest distance.
    shortest = std::sqrt(shortest_square);
    if (size > 0) mean_square /= size;
    return fits && size > 0;
  }

 public:
  // (v at p, b, c) is counter-clockwise. The floating-point area decides unless it is within its
  // error bound (a few ulps of the squared edge lengths), where the exact predicate decides.
  static bool ccw(Vec2 p, Vec2 b, Vec2 c, double area2, double squares) {
    if (area2 > 1e-14 * squares) return true;
    if (area2 < -1e-14 * squares) return false;
    return orientation(p, b, c) == Sign::positive;
  }

  // Every triangle (v at p, b, c) is counter-clockwise, given its doubled areas and sums of
  // squared edge lengths. First the plain comparisons, which decide for almost every trial; from
  // the first area within its error bound on, ccw() decides.
  bool all_ccw(Vec2 p, const double* a2, const double* sq) const {
    int i = 0;
    while (i < size && a2[i] > 1e-14 * sq[i]) ++i;
    for (; i < size; ++i) {
      if (!ccw(p, b(i), c(i), a2[i], sq[i])) return false;
    }
    return true;
  }

  // Triangle i with the vertex at p: p - b, p - c, the doubled area cross(b - p, c - p) and the
  // sum of the squared edge lengths.
  struct Terms {
    double pbx, pby, pcx, pcy, area2, squares;
  };
  [[gnu::always_inline]] Terms terms(int i, Vec2 p) const {
    const double pbx = p.x - bx[i], pby = p.y - by[i], pcx = p.x - cx[i], pcy = p.y - cy[i];
    return {pbx, pby, pcx, pcy, pbx * pcy - pby * pcx, (pbx * pbx + pby * pby) + rim2[i] + (pcx * pcx + pcy * pcy)};
  }

  // The plain comparison of all_ccw on its own, for the packed loops: when it holds for every
  // triangle (almost every trial), all_ccw is not called at all.
  [[gnu::always_inline]] static bool clearly_ccw(const Terms& t) { return t.area2 > 1e-14 * t.squares; }

  // The worst alpha of the star with the vertex at p, or -1 if a triangle would not be
  // counter-clockwise.
  double worst(Vec2 p) const {
    alignas(16) double a2[kCapacity], sq[kCapacity], alpha[kCapacity];
    double unsure = 0.0;  // 1 once a triangle is not clearly counter-clockwise
    for (int i = 0; i < padded; ++i) {
      const Terms t = terms(i, p);
      a2[i] = t.area2;
      sq[i] = t.squares;
      alpha[i] = kAlphaNorm * t.area2 / t.squares;
      unsure = clearly_ccw(t) ? unsure : 1.0;  // this form the vectorizer takes (not a bool or int)
    }
    if (unsure != 0.0 && !all_ccw(p, a2, sq)) return -1.0;
    double w = INFINITY;
    for (int i = 0; i < size; ++i) w = std::min(w, alpha[i]);
    return w;
  }

  // The mean and the worst alpha with the vertex at p, and the mean's gradient; false if a
  // triangle would not be counter-clockwise.
  // (Without the gradient, when the caller needs only the mean and the worst alpha: the same
  // values, and `gradient` is left alone.)
  template <bool kGradient = true>
  bool measure(Vec2 p, double& mean, double& worst_alpha, Vec2& gradient) const {
    alignas(16) double a2[kCapacity], sq[kCapacity], alpha[kCapacity], gx[kCapacity], gy[kCapacity];
    double unsure = 0.0;  // 1 once a triangle is not clearly counter-clockwise
    for (int i = 0; i < padded; ++i) {
      const Terms t = terms(i, p);
      a2[i] = t.area2;
      sq[i] = t.squares;
      alpha[i] = kAlphaNorm * t.area2 / t.squares;
      if constexpr (kGradient) {
        // d(a2)/dp = (b.y - c.y, c.x - b.x); d(sq)/dp = 2 (p - b) + 2 (p - c)
        const double scale = kAlphaNorm / (t.squares * t.squares);
        gx[i] = scale * (t.squares * rim_y[i] - (2.0 * t.area2) * (t.pbx + t.pcx));
        gy[i] = scale * (t.squares * -rim_x[i] - (2.0 * t.area2) * (t.pby + t.pcy));
      }
      unsure = clearly_ccw(t) ? unsure : 1.0;  // this form the vectorizer takes (not a bool or int)
    }
    if (unsure != 0.0 && !all_ccw(p, a2, sq)) return false;
    double sum = 0.0, w = INFINITY;
    Vec2 g{0, 0};
    for (int i = 0; i < size; ++i) {
      sum += alpha[i];
      w = std::min(w, alpha[i]);
      if constexpr (kGradient) {
        g.x += gx[i];
        g.y += gy[i];
      }
    }
    mean = sum / size;
    worst_alpha = w;
    if constexpr (kGradient) gradient = g / size;
    return true;
  }
};

bool interior(const HalfEdgeMesh& mesh, std::uint32_t v) {
  return !mesh.on_boundary(v) && mesh.outgoing(v) != kNone;
}

// The neighbours of every interior vertex in one array, in the order Star::gather walks them
// (counter-clockwise from the vertex's outgoing half-edge: b_0, b_1, ..., b_k-1, the triangles
// of its star being (v, b_i, b_i+1) and (v, b_k-1, b_0)). Read off the half-edges once, so that a
// visit reads a star from one short contiguous run instead of following twin after twin.
//
// A flip rewrites the two triangles' slots and the outgoing half-edges of its four corners
// (HalfEdgeMesh::flip), and nothing else that a star walk reads: only those four stars change.
// Their rings are dropped (drop()), and from then on those vertices walk the half-edges. Either
// way a star has the same triangles in the same order, so the smoothing computes the same values.
class Rings {
 public:
  // With `build` false, no vertex has a ring (every star is walked).
  Rings(const HalfEdgeMesh& mesh, bool build) : start_(mesh.vertex_count() + 1, 0) {
    if (!build) return;
    ids_.reserve(6 * mesh.vertex_count());
    for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
      start_[v] = static_cast<std::uint32_t>(ids_.size());
      if (!interior(mesh, v)) continue;
      const std::size_t first = ids_.size();
      mesh.for_outgoing(v, [&](std::uint32_t e) { ids_.push_back(mesh.target(e)); });
      // Too large a star for Star (the walk refuses it too), or offsets past 31 bits: none.
      if (ids_.size() - first > static_cast<std::size_t>(Star::kCapacity) || ids_.size() >= kDropped) {
        ids_.resize(first);
      }
    }
    start_.back() = static_cast<std::uint32_t>(ids_.size());
  }

  // The ring of v and its length, or nullptr when v has none (walk the half-edges).
  const std::uint32_t* find(std::uint32_t v, int& length) const {
    const std::uint32_t begin = start_[v];
    const std::uint32_t end = start_[v + 1] & ~kDropped;
    if ((begin & kDropped) || end == begin) return nullptr;
    length = static_cast<int>(end - begin);
    return ids_.data() + begin;
  }

  // The stars of these vertices changed.
  void drop(const std::vector<std::uint32_t>& vertices) {
    for (std::uint32_t v : vertices) start_[v] |= kDropped;
  }

 private:
  static constexpr std::uint32_t kDropped = std::uint32_t{1} << 31;
  std::vector<std::uint32_t> start_;  // by vertex, and the end; the high bit: ring dropped
  std::vector<std::uint32_t> ids_;
};

bool Star::gather(const HalfEdgeMesh& mesh, const Rings& rings, std::uint32_t v) {
  size = 0;
  mean_square = 0.0;
  const Vec2 p = mesh.point(v);
  double shortest_square = INFINITY;
  int length = 0;
  if (const std::uint32_t* ring = rings.find(v, length)) {
    for (int i = 0; i < length; ++i) add(p, mesh.point(ring[i]), mesh.point(ring[i + 1 < length ? i + 1 : 0]), shortest_square);
    return finish(true, shortest_square);
  }
  bool fits = true;
  mesh.for_outgoing(v, [&](std::uint32_t e) {
    if (size == kCapacity) {
      fits = false;
      return;
    }
    add(p, mesh.point(mesh.target(e)), mesh.point(mesh.origin(HalfEdgeMesh::prev(e))), shortest_square);
  });
  return finish(fits, shortest_square);
}

// Gradient ascent of the star's mean alpha, with backtracking; the star's worst alpha may not
// fall below the smaller of `threshold` and its worst alpha at p. Returns the new position (p
// itself if nothing improved).
//
// The first trial step is the Newton step of a regular star: with the vertex moved by delta from
// the centre of a regular hexagon of spoke L the mean alpha is 1 - (2/3) (delta / L)^2, so the
// gradient is (4/3) delta / L^2 and delta = 0.75 L^2 |g|. It is capped at 0.2 of the shortest
// spoke; backtracking halves it when it does not improve.
Vec2 ascend(const Star& star, Vec2 p, int iterations, double threshold) {
  double f, w;
  Vec2 g;
  if (!star.measure(p, f, w, g)) return p;
  const double floor = std::min(w, threshold);  // w is star.worst(p)
  for (int it = 0; it < iterations; ++it) {
    double gn = norm(g);
    // First-order gain of a step of 0.2 of the shortest edge below 1e-5 in alpha: done.
    if (!(gn * 0.2 * star.shortest > 1e-5)) break;
    double t = std::min(0.2 * star.shortest / gn, 0.75 * star.mean_square);
    bool improved = false;
    // The last step's gradient is not used: its trials measure without it.
    const bool last = it + 1 == iterations;
    for (int back = 0; back < 6; ++back, t *= 0.5) {
      Vec2 q = p + t * g;
      double fq, wq;
      Vec2 gq = g;
      const bool valid = last ? star.measure<false>(q, fq, wq, gq) : star.measure(q, fq, wq, gq);
      if (valid && fq > f + 1e-12 && wq >= floor) {
        p = q;
        f = fq;
        g = gq;
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  return p;
}

// The position that maximises the star's worst alpha, by compass search: eight directions at
// step h, the first that improves is taken, h halves when none does.
Vec2 lift_worst(const Star& star, Vec2 p) {
  double best = star.worst(p);
  if (best < 0.0) return p;
  double h = 0.25 * star.shortest, stop = 1e-4 * star.shortest;
  static const Vec2 kDirections[8] = {{1, 0}, {0.7071067811865476, 0.7071067811865476}, {0, 1},
                                      {-0.7071067811865476, 0.7071067811865476}, {-1, 0},
                                      {-0.7071067811865476, -0.7071067811865476}, {0, -1},
                                      {0.7071067811865476, -0.7071067811865476}};
  for (int iteration = 0; iteration < 200 && h > stop; ++iteration) {
    bool improved = false;
    for (Vec2 d : kDirections) {
      Vec2 q = p + h * d;
      double quality = star.worst(q);
      if (quality > best + 1e-12) {
        best = quality;
        p = q;
        improved = true;
        break;
      }
    }
    if (!improved) h *= 0.5;
  }
  return p;
}

Vec2 circumcentre(Vec2 a, Vec2 b, Vec2 c) {
  Vec2 ab = b - a, ac = c - a;
  double d = 2.0 * cross(ab, ac);
  double ab2 = norm2(ab), ac2 = norm2(ac);
  return a + Vec2{(ac.y * ab2 - ab.y * ac2) / d, (ab.x * ac2 - ac.x * ab2) / d};
}

// Where the smoothing rule wants the vertex at p.
Vec2 smoothing_target(const Star& star, Vec2 p, SmoothTarget rule, const SizeField* size) {
  Vec2 sum{0, 0};
  double weight = 0.0;
  switch (rule) {
    case SmoothTarget::centroid:
      for (int i = 0; i < star.size; ++i) sum += star.b(i);
      weight = star.size;
      break;
    case SmoothTarget::odt:
      // Optimal Delaunay triangulation (Chen and Xu): the area-weighted mean of the circumcentres.
      for (int i = 0; i < star.size; ++i) {
        double area = 0.5 * cross(star.b(i) - p, star.c(i) - p);
        sum += area * circumcentre(p, star.b(i), star.c(i));
        weight += area;
      }
      break;
    case SmoothTarget::cvt: {
      // Lloyd: the centroid of the Voronoi cell (the polygon of the star's circumcentres), with
      // density 1 / rho^4 when a size is given.
      auto density = [&](Vec2 q) {
        if (!size) return 1.0;
        double h = size->at_or_nan(q);
        if (!(h > 0.0)) h = size->at_or_nan(p);
        return 1.0 / (h * h * h * h);
      };
      for (int i = 0; i < star.size; ++i) {
        Vec2 u = circumcentre(p, star.b(i), star.c(i));
        int j = (i + 1) % star.size;
        Vec2 w = circumcentre(p, star.b(j), star.c(j));
        Vec2 g = (p + u + w) / 3.0;
        double area = 0.5 * cross(u - p, w - p) * density(g);
        sum += area * g;
        weight += area;
      }
      break;
    }
  }
  return weight > 0.0 ? sum / weight : p;
}

// What the visits of one block of a pass did: the vertices moved (increasing), and counts.
struct Tally {
  std::vector<std::uint32_t> moved;
  std::size_t moves = 0, reduced = 0, skipped = 0, ascended = 0;
};

// Runs the passes of the smoothing over a list of active vertices, on threads.
//
// The vertices are cut into blocks of kBlock consecutive ids (the points are in Hilbert order, so
// a block is a compact patch of the mesh), and the blocks are coloured greedily in id order so
// that no edge of the mesh joins two blocks of one colour. A pass visits the colours in turn; the
// blocks of one colour at once, each block's active vertices in increasing order (Gauss-Seidel).
// A visit moves only its vertex and reads only the vertex's star, so the blocks of a colour do
// not see each other: the pass gives the same mesh whatever the number of threads. A mesh of one
// block is visited in plain increasing order. Flips add edges, so after them (mesh_changed) the
// colouring is made again before the next pass.
class Passes {
 public:
  static constexpr std::uint32_t kBlock = 4096;

  Passes(const HalfEdgeMesh& mesh, const SmoothOptions& options) : mesh_(mesh), options_(options) {}

  void mesh_changed() { coloured_ = false; }

  // visit(v, star, size, tally) for every v of `active` (increasing); the tallies combined in
  // vertex order. size is the options' size field or the thread's copy of it.
  template <class Visit>
  Tally run(const std::vector<std::uint32_t>& active, std::size_t passes_done, Visit&& visit) {
    if (!coloured_) colour_blocks();
    // The runs of `active` that fall in one block each, and those runs by colour.
    std::vector<Range> blocks;
    for (std::size_t i = 0; i < active.size();) {
      std::size_t j = i + 1;
      while (j < active.size() && active[j] / kBlock == active[i] / kBlock) ++j;
      blocks.push_back({i, j});
      i = j;
    }
    std::vector<std::vector<std::uint32_t>> groups(colours_);
    for (std::uint32_t k = 0; k < blocks.size(); ++k) groups[colour_[active[blocks[k].begin] / kBlock]].push_back(k);

    std::vector<Tally> tallies(blocks.size());
    const std::size_t workers = detail::worker_count(options_.threads, blocks.size());
    std::vector<RunMonitor> monitors;
    std::vector<SizeField> sizes;
    if (workers > 1) {
      if (options_.monitor) monitors.assign(workers - 1, options_.monitor->without_progress());
      // Only the cvt target evaluates the size (a field may not be shared between threads).
      if (options_.size && options_.target == SmoothTarget::cvt) sizes.assign(workers - 1, *options_.size);
    }
    auto visit_block = [&](std::size_t k, std::size_t worker) {
      const RunMonitor* monitor = worker == 0 || monitors.empty() ? options_.monitor : &monitors[worker - 1];
      const SizeField* size = worker == 0 || sizes.empty() ? options_.size : &sizes[worker - 1];
      Star star;
      for (std::size_t i = blocks[k].begin; i < blocks[k].end; ++i) {
        if (monitor) monitor->poll("smoothing (sweeps and passes done)", passes_done);
        visit(active[i], star, size, tallies[k]);
      }
    };
    for (const std::vector<std::uint32_t>& group : groups) {
      detail::for_chunks(group.size(), workers,
                         [&](std::size_t g, std::size_t worker) { visit_block(group[g], worker); });
    }
    Tally all;
    for (Tally& t : tallies) {
      all.moved.insert(all.moved.end(), t.moved.begin(), t.moved.end());
      all.moves += t.moves;
      all.reduced += t.reduced;
      all.skipped += t.skipped;
      all.ascended += t.ascended;
    }
    return all;
  }

 private:
  struct Range {
    std::size_t begin, end;  // into the active list
  };

  // colour_[block]: greedy in block order over the blocks joined by an edge of the mesh.
  void colour_blocks() {
    const std::size_t count = (mesh_.vertex_count() + kBlock - 1) / kBlock;
    std::vector<std::vector<std::uint32_t>> lower(count);  // the lower blocks joined to each block
    auto join = [&](std::uint32_t a, std::uint32_t b) {
      if (a == b) return;
      std::vector<std::uint32_t>& l = lower[std::max(a, b)];
      if (std::find(l.begin(), l.end(), std::min(a, b)) == l.end()) l.push_back(std::min(a, b));
    };
    // Triangle by triangle (its half-edges 3t, 3t + 1, 3t + 2 join its corners in turn): most
    // triangles lie in one block and are passed over at once.
    for (std::uint32_t t = 0; t < mesh_.triangle_count(); ++t) {
      const std::uint32_t a = mesh_.origin(3 * t) / kBlock, b = mesh_.origin(3 * t + 1) / kBlock,
                          c = mesh_.origin(3 * t + 2) / kBlock;
      if (a == b && b == c) continue;
      join(a, b);
      join(b, c);
      join(c, a);
    }
    colour_.assign(count, 0);
    colours_ = count > 0 ? 1 : 0;
    std::vector<std::uint8_t> used;
    for (std::size_t block = 0; block < count; ++block) {
      used.assign(colours_ + 1, 0);
      for (std::uint32_t b : lower[block]) used[colour_[b]] = 1;
      std::uint32_t c = 0;
      while (used[c]) ++c;
      colour_[block] = c;
      colours_ = std::max<std::size_t>(colours_, c + 1);
    }
    coloured_ = true;
  }

  const HalfEdgeMesh& mesh_;
  const SmoothOptions& options_;
  bool coloured_ = false;
  std::vector<std::uint32_t> colour_;  // by block
  std::size_t colours_ = 0;
};

}  // namespace

SmoothStats smooth(HalfEdgeMesh& mesh, const SmoothOptions& options) {
  SmoothStats stats;
  Passes passes(mesh, options);
  std::size_t passes_done = 0;
  std::vector<std::uint32_t> moved;  // vertices moved in the current pass
  if (options.sweeps <= 0) return stats;
  Rings rings(mesh, options.star_rings);
  std::vector<std::uint32_t> flipped;  // the corners of the flips
  // Lawson's flips from the stars of the vertices moved in the last pass (`all`: from every
  // edge), then the rings and the colouring brought up to date.
  auto flip = [&](bool all) {
    if (!options.delaunay_flips || (!all && moved.empty())) return;
    flipped.clear();
    std::size_t flips = all ? mesh.make_delaunay(options.threads, &flipped)
                            : mesh.make_delaunay_around(moved, options.threads, &flipped);
    stats.flips += flips;
    rings.drop(flipped);
    if (flips > 0) passes.mesh_changed();
  };
  // The later passes revisit only the vertices next to a vertex that moved in the pass before
  // (the others' stars did not change); the first looks at all of them.
  std::vector<std::uint32_t> active;
  std::vector<std::uint8_t> queued(mesh.vertex_count(), 0);
  auto all_interior = [&] {
    active.clear();
    for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
      if (interior(mesh, v)) active.push_back(v);
    }
  };
  auto queue_neighbourhood_of_moved = [&] {
    auto mark = [&](std::uint32_t u) {
      if (interior(mesh, u)) queued[u] = 1;
    };
    for (std::uint32_t v : moved) {
      mark(v);
      mesh.for_outgoing(v, [&](std::uint32_t e) { mark(mesh.target(e)); });
    }
    // In increasing order, read off the marks in one scan.
    active.clear();
    for (std::uint32_t u = 0; u < queued.size(); ++u) {
      if (queued[u]) {
        queued[u] = 0;
        active.push_back(u);
      }
    }
  };

  all_interior();
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    Tally t = passes.run(active, passes_done, [&](std::uint32_t v, Star& star, const SizeField* size, Tally& out) {
      if (!star.gather(mesh, rings, v)) return;
      Vec2 old = mesh.point(v);
      Vec2 target = smoothing_target(star, old, options.target, size);
      double before = star.worst(old);
      for (double step : {1.0, 0.5, 0.25}) {
        Vec2 p = old + step * (target - old);
        double after = star.worst(p);
        if (after >= before && after > 0.0) {
          mesh.move(v, p);  // (not listed in out.moved: the flips after the sweeps test every edge)
          ++(step == 1.0 ? out.moves : out.reduced);
          return;
        }
      }
      ++out.skipped;
    });
    stats.moves += t.moves;
    stats.reduced += t.reduced;
    stats.skipped += t.skipped;
    ++stats.sweeps;
    ++passes_done;
  }
  // The sweeps and then the ascent passes each move most vertices, by less and less: the flips
  // come once after each of the two phases, which keeps the quality of flipping after every
  // pass (alpha min and mean the same to four digits on the shared cases and at 1e5 and 1e6
  // triangles, beta within 0.003) and saves ten of the twelve scans of every edge
  // (docs/benchmarks.md).
  flip(true);

  all_interior();
  for (int pass = 0; pass < options.ascent_passes && !active.empty(); ++pass) {
    Tally t = passes.run(active, passes_done, [&](std::uint32_t v, Star& star, const SizeField*, Tally& out) {
      if (!star.gather(mesh, rings, v)) return;
      Vec2 p = mesh.point(v);
      Vec2 q = ascend(star, p, options.ascent_steps, options.optimisation_threshold);
      if (!(q == p)) {
        mesh.move(v, q);
        // A move shorter than the settle distance changes the neighbours' optimum too little to
        // revisit them.
        if (distance(p, q) > options.settle_distance * star.shortest) out.moved.push_back(v);
        ++out.ascended;
      }
    });
    moved.swap(t.moved);
    stats.ascended += t.ascended;
    ++passes_done;
    queue_neighbourhood_of_moved();
  }
  if (options.ascent_passes > 0) flip(true);

  all_interior();
  for (int pass = 0; pass < options.optimisation_passes && !active.empty(); ++pass) {
    Tally t = passes.run(active, passes_done, [&](std::uint32_t v, Star& star, const SizeField*, Tally& out) {
      if (!star.gather(mesh, rings, v)) return;
      Vec2 p = mesh.point(v);
      if (star.worst(p) >= options.optimisation_threshold) return;
      Vec2 q = lift_worst(star, p);
      if (!(q == p)) {
        mesh.move(v, q);
        out.moved.push_back(v);
      }
    });
    moved.swap(t.moved);
    stats.optimised += moved.size();
    ++passes_done;
    flip(false);
    queue_neighbourhood_of_moved();
  }
  // Every edge is locally Delaunay now: the scans of every edge left none that fails, and each
  // worst-case pass's flips start from every edge whose quadrilateral has a moved vertex (the
  // only ones a move can spoil), Lawson's flips then testing the edges around each flip.
  return stats;
}

}  // namespace frontmesh
