// Gradation control: a size field h with |grad h| <= G built from any size field rho.
//
// After the H-correction of Pippa and Caligiana (the paper's reference [11]): sizes are lowered
// wherever they would grow faster than G per unit length, h(x) = min(h(x), h(y) + G |x - y|).
//
//  1. Samples. rho is sampled at the corners and centres of a quadtree over the domain (made
//     square), refined level by level while a leaf is larger than cell_fraction times the
//     smallest of its five samples, or larger than violation_fraction times it where two of
//     them break the bound (a jump or a steep slope), until max_depth or the max_nodes budget;
//     then balanced (neighbouring leaves differ by one level at most), so a leaf edge holds at
//     most one extra node, its midpoint.
//
//  2. Correction. Every sample y carries a cone c_y(x) = rho(y) + G |x - y|. A label-correcting
//     Dijkstra pass over the graph that joins all nodes of each leaf (corners, midpoints,
//     centre: 8 to 16 directions around every node) hands each node the lowest cone among its
//     neighbours' cones: node x keeps the source s(x) with the smallest c_s(x). The cones are
//     exact Euclidean ones, so the graph only decides which sources are compared, not the
//     distances: the stencil's angular error of a plain graph distance (8% with 8 directions)
//     does not appear; a node can miss its best source only when no chain of neighbours leads
//     to it with decreasing cone values, which the 16 directions make rare.
//
//  3. Evaluation. h(p) = min(rho(p), min over the nodes v of p's leaf of c_s(v)(p)). The minimum
//     of cones is G-Lipschitz; taking rho where it is lower keeps h <= rho, and wherever rho is
//     G-Lipschitz around p no cone is below it, so h = rho there exactly. Inside one leaf rho
//     may still vary faster than G (a jump between two samples becomes a jump of at most G
//     times the leaf size, a leaf being about rho / 8 there).
//
// Propagation is Euclidean across holes of the domain (the quadtree covers the box): sizes can
// only come out smaller than a geodesic correction would give, never larger.
#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

#include <fmt/format.h>

#include "frontmesh/fields.h"

namespace frontmesh {

namespace {

struct Cell {
  std::uint32_t ix = 0, iy = 0;  // lower-left corner on the lattice
  int level = 0;
  std::int32_t child = -1;  // first of four children ((0,0), (1,0), (0,1), (1,1)); -1 = leaf
  std::int32_t leaf = -1;   // index among the leaves once built
};

std::uint64_t key_of(std::uint32_t x, std::uint32_t y) { return (static_cast<std::uint64_t>(x) << 32) | y; }

// The sampled, corrected quadtree; immutable once built, shared by the field's clones.
struct GradedData {
  double gradation = 0.0;
  Vec2 origin;        // lattice (0, 0)
  double unit = 1.0;  // world length of one lattice step
  int lattice_levels = 0;
  std::uint32_t lattice_size = 0;  // root size in lattice steps: 2^lattice_levels
  std::vector<Cell> cells;         // cells[0] is the root
  std::vector<std::uint32_t> leaf_start, leaf_nodes;  // nodes of each leaf (compressed rows)
  std::vector<Vec2> positions;
  std::vector<double> samples;  // rho at the nodes; +infinity where rho sets no size
  std::vector<std::uint32_t> source;  // node whose cone is lowest at each node

  std::uint32_t size_of(const Cell& c) const { return lattice_size >> c.level; }

  // The leaf holding lattice point (x, y) (cells are half-open).
  std::uint32_t locate(std::uint32_t x, std::uint32_t y) const {
    std::uint32_t c = 0;
    while (cells[c].child >= 0) {
      std::uint32_t half = size_of(cells[c]) / 2;
      std::uint32_t k = (x >= cells[c].ix + half ? 1u : 0u) + (y >= cells[c].iy + half ? 2u : 0u);
      c = static_cast<std::uint32_t>(cells[c].child) + k;
    }
    return c;
  }
  std::uint32_t locate(Vec2 p) const {
    auto to_lattice = [this](double t) {
      double v = std::floor(t / unit);
      return static_cast<std::uint32_t>(std::clamp(v, 0.0, static_cast<double>(lattice_size - 1)));
    };
    return locate(to_lattice(p.x - origin.x), to_lattice(p.y - origin.y));
  }

  double cones(Vec2 p) const {
    const Cell& c = cells[locate(p)];
    double h = INFINITY;
    for (std::uint32_t k = leaf_start[c.leaf]; k < leaf_start[c.leaf + 1]; ++k) {
      std::uint32_t s = source[leaf_nodes[k]];
      h = std::min(h, samples[s] + gradation * distance(p, positions[s]));
    }
    return h;
  }
};

class GradedField final : public Field {
 public:
  GradedField(std::shared_ptr<const GradedData> data, std::unique_ptr<Field> rho, std::string description)
      : data_(std::move(data)), rho_(std::move(rho)), description_(std::move(description)) {}
  GradedField(const GradedField& other)
      : Field(), data_(other.data_), rho_(other.rho_->clone()), description_(other.description_) {}

  double value(Vec2 p) const override {
    double r = rho_->value(p);
    if (std::isnan(r)) return r;
    return std::min(r, data_->cones(p));
  }
  std::unique_ptr<Field> clone() const override { return std::make_unique<GradedField>(*this); }
  std::string describe() const override { return description_; }

 private:
  std::shared_ptr<const GradedData> data_;
  std::unique_ptr<Field> rho_;
  std::string description_;
};

class Builder {
 public:
  Builder(const Field& rho, const std::vector<SizeSample>& sources, double gradation, const GradationOptions& options,
          GradedData& data)
      : rho_(rho), sources_(sources), g_(gradation), options_(options), d_(data) {}

  void run(GradationStats& stats) {
    // All sources start in the root; refinement hands them down to the children.
    cell_sources_.resize(1);
    for (std::uint32_t i = 0; i < sources_.size(); ++i) {
      const SizeSample& s = sources_[i];
      if (s.size > 0.0 && std::isfinite(s.size) && is_finite(s.at)) cell_sources_[0].push_back(i);
    }
    refine(stats);
    balance();
    collect_nodes();
    add_sources();
    correct(stats);
    stats.leaves = d_.leaf_start.size() - 1;
    stats.nodes = d_.positions.size();
    for (const Cell& c : d_.cells) stats.depth = std::max(stats.depth, c.level);
  }

 private:
  Vec2 world(std::uint32_t x, std::uint32_t y) const {
    return {d_.origin.x + d_.unit * x, d_.origin.y + d_.unit * y};
  }
  double sample(std::uint32_t x, std::uint32_t y) {
    auto [it, fresh] = cache_.try_emplace(key_of(x, y), 0.0);
    if (fresh) {
      double v = rho_.value(world(x, y));
      it->second = (v > 0.0 && std::isfinite(v)) ? v : INFINITY;  // no size there
    }
    return it->second;
  }

  void split(std::uint32_t c) {
    Cell parent = d_.cells[c];
    std::uint32_t half = d_.size_of(parent) / 2;
    auto first = static_cast<std::uint32_t>(d_.cells.size());
    d_.cells[c].child = static_cast<std::int32_t>(first);
    for (std::uint32_t k = 0; k < 4; ++k) {
      Cell child;
      child.ix = parent.ix + (k & 1u ? half : 0u);
      child.iy = parent.iy + (k & 2u ? half : 0u);
      child.level = parent.level + 1;
      d_.cells.push_back(child);
    }
    if (c < cell_sources_.size() && !cell_sources_[c].empty()) {
      cell_sources_.resize(d_.cells.size());
      double middle_x = d_.origin.x + d_.unit * (parent.ix + half);
      double middle_y = d_.origin.y + d_.unit * (parent.iy + half);
      for (std::uint32_t i : cell_sources_[c]) {
        Vec2 p = sources_[i].at;
        std::uint32_t k = (p.x >= middle_x ? 1u : 0u) + (p.y >= middle_y ? 2u : 0u);
        cell_sources_[first + k].push_back(i);
      }
      cell_sources_[c].clear();
      cell_sources_[c].shrink_to_fit();
    }
  }

  // The smallest source size inside cell c (+infinity when none).
  double smallest_source(std::uint32_t c) const {
    double h = INFINITY;
    if (c < cell_sources_.size()) {
      for (std::uint32_t i : cell_sources_[c]) h = std::min(h, sources_[i].size);
    }
    return h;
  }

  bool wants_split(std::uint32_t index) {
    const Cell& c = d_.cells[index];
    std::uint32_t s = d_.size_of(c), h = s / 2;
    // A source needs leaves of its own size around it, as a sample would.
    if (d_.unit * s > options_.cell_fraction * smallest_source(index)) return true;
    const std::uint32_t xs[5] = {c.ix, c.ix + s, c.ix, c.ix + s, c.ix + h};
    const std::uint32_t ys[5] = {c.iy, c.iy, c.iy + s, c.iy + s, c.iy + h};
    double v[5];
    double smallest = INFINITY;
    for (int k = 0; k < 5; ++k) {
      v[k] = sample(xs[k], ys[k]);
      smallest = std::min(smallest, v[k]);
    }
    if (!std::isfinite(smallest)) return false;
    double size = d_.unit * s;
    if (size > options_.cell_fraction * smallest) return true;
    if (size <= options_.violation_fraction * smallest) return false;
    for (int a = 0; a < 5; ++a) {
      for (int b = a + 1; b < 5; ++b) {
        if (!std::isfinite(v[a]) || !std::isfinite(v[b])) {
          if (std::isfinite(v[a]) != std::isfinite(v[b])) return true;  // where the size starts
          continue;
        }
        double length = d_.unit * std::hypot(static_cast<double>(xs[a]) - xs[b], static_cast<double>(ys[a]) - ys[b]);
        if (std::fabs(v[a] - v[b]) > g_ * length) return true;
      }
    }
    return false;
  }

  // Level by level, so that a budget stop leaves a tree refined evenly up to some level.
  void refine(GradationStats& stats) {
    std::vector<std::uint32_t> current = {0};
    for (int level = 0; level < options_.max_depth && !current.empty(); ++level) {
      std::vector<std::uint32_t> next;
      for (std::uint32_t c : current) {
        if (!wants_split(c)) continue;
        // A third of the budget for the refinement: balancing and the leaves' centres add up to
        // about twice as many nodes again. A split samples at most 9 new points.
        if (3 * (cache_.size() + 9) > options_.max_nodes) {
          stats.budget_reached = true;
          return;
        }
        split(c);
        for (int k = 0; k < 4; ++k) next.push_back(static_cast<std::uint32_t>(d_.cells[c].child + k));
      }
      current = std::move(next);
    }
  }

  // 2:1 balance: a leaf is split while a neighbour across one of its edges has leaves two or
  // more levels finer along that edge (probed just outside the edge at 1/4 and 3/4 of it).
  void balance() {
    bool changed = true;
    while (changed) {
      changed = false;
      std::size_t count = d_.cells.size();
      for (std::uint32_t c = 0; c < count; ++c) {
        if (d_.cells[c].child >= 0) continue;
        Cell cell = d_.cells[c];
        std::uint32_t s = d_.size_of(cell);
        if (s < 4) continue;
        std::uint32_t q1 = s / 4, q3 = 3 * (s / 4);
        bool must = false;
        auto probe = [&](std::uint32_t x, std::uint32_t y) {
          if (!must && d_.cells[d_.locate(x, y)].level > cell.level + 1) must = true;
        };
        if (cell.ix > 0) probe(cell.ix - 1, cell.iy + q1), probe(cell.ix - 1, cell.iy + q3);
        if (cell.ix + s < d_.lattice_size) probe(cell.ix + s, cell.iy + q1), probe(cell.ix + s, cell.iy + q3);
        if (cell.iy > 0) probe(cell.ix + q1, cell.iy - 1), probe(cell.ix + q3, cell.iy - 1);
        if (cell.iy + s < d_.lattice_size) probe(cell.ix + q1, cell.iy + s), probe(cell.ix + q3, cell.iy + s);
        if (must) {
          split(c);
          changed = true;
        }
      }
    }
  }

  void collect_nodes() {
    std::unordered_map<std::uint64_t, std::uint32_t> node_of;  // lookups only: order comes from the leaves
    auto add = [&](std::uint32_t x, std::uint32_t y) {
      auto [it, fresh] = node_of.try_emplace(key_of(x, y), static_cast<std::uint32_t>(d_.positions.size()));
      if (fresh) {
        d_.positions.push_back(world(x, y));
        d_.samples.push_back(sample(x, y));
      }
      return it->second;
    };
    std::vector<std::uint32_t> leaves;
    for (std::uint32_t c = 0; c < d_.cells.size(); ++c) {
      if (d_.cells[c].child < 0) leaves.push_back(c);
    }
    // Corners first (they decide which edge midpoints exist), then the lists.
    for (std::uint32_t c : leaves) {
      const Cell& cell = d_.cells[c];
      std::uint32_t s = d_.size_of(cell);
      add(cell.ix, cell.iy), add(cell.ix + s, cell.iy), add(cell.ix, cell.iy + s), add(cell.ix + s, cell.iy + s);
    }
    d_.leaf_start.push_back(0);
    for (std::uint32_t c : leaves) {
      Cell& cell = d_.cells[c];
      cell.leaf = static_cast<std::int32_t>(d_.leaf_start.size() - 1);
      std::uint32_t s = d_.size_of(cell), h = s / 2;
      const std::uint32_t corner_x[4] = {cell.ix, cell.ix + s, cell.ix, cell.ix + s};
      const std::uint32_t corner_y[4] = {cell.iy, cell.iy, cell.iy + s, cell.iy + s};
      for (int k = 0; k < 4; ++k) d_.leaf_nodes.push_back(node_of.at(key_of(corner_x[k], corner_y[k])));
      const std::uint32_t mid_x[4] = {cell.ix + h, cell.ix + s, cell.ix + h, cell.ix};
      const std::uint32_t mid_y[4] = {cell.iy, cell.iy + h, cell.iy + s, cell.iy + h};
      for (int k = 0; k < 4; ++k) {
        auto it = node_of.find(key_of(mid_x[k], mid_y[k]));
        if (it != node_of.end()) d_.leaf_nodes.push_back(it->second);
      }
      if (h > 0) d_.leaf_nodes.push_back(add(cell.ix + h, cell.iy + h));
      d_.leaf_start.push_back(static_cast<std::uint32_t>(d_.leaf_nodes.size()));
    }
  }

  // Each source becomes a node joined both ways to the nodes of the leaf that holds it (it is in
  // no leaf's list: it reaches evaluation through its neighbours' sources).
  void add_sources() {
    for (const SizeSample& s : sources_) {
      if (!(s.size > 0.0) || !std::isfinite(s.size) || !is_finite(s.at)) continue;
      Vec2 local = s.at - d_.origin;
      double side = d_.unit * d_.lattice_size;
      if (local.x < 0.0 || local.y < 0.0 || local.x >= side || local.y >= side) continue;
      auto v = static_cast<std::uint32_t>(d_.positions.size());
      d_.positions.push_back(s.at);
      d_.samples.push_back(s.size);
      const Cell& cell = d_.cells[d_.locate(s.at)];
      for (std::uint32_t k = d_.leaf_start[cell.leaf]; k < d_.leaf_start[cell.leaf + 1]; ++k) {
        source_pairs_.emplace_back(v, d_.leaf_nodes[k]);
        source_pairs_.emplace_back(d_.leaf_nodes[k], v);
      }
    }
  }

  void correct(GradationStats& stats) {
    std::size_t n = d_.positions.size();
    // Neighbours: all pairs of nodes of each leaf (compressed rows, sorted, without repeats).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs = std::move(source_pairs_);
    for (std::size_t l = 0; l + 1 < d_.leaf_start.size(); ++l) {
      for (std::uint32_t a = d_.leaf_start[l]; a < d_.leaf_start[l + 1]; ++a) {
        for (std::uint32_t b = d_.leaf_start[l]; b < d_.leaf_start[l + 1]; ++b) {
          if (a != b) pairs.emplace_back(d_.leaf_nodes[a], d_.leaf_nodes[b]);
        }
      }
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    std::vector<std::uint32_t> start(n + 1, 0);
    for (const auto& p : pairs) ++start[p.first + 1];
    for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];

    std::vector<double> best(d_.samples);
    d_.source.resize(n);
    for (std::uint32_t v = 0; v < n; ++v) d_.source[v] = v;
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
    for (std::uint32_t v = 0; v < n; ++v) {
      if (std::isfinite(best[v])) heap.emplace(best[v], v);
    }
    while (!heap.empty()) {
      auto [h, v] = heap.top();
      heap.pop();
      if (h != best[v]) continue;  // superseded
      std::uint32_t s = d_.source[v];
      for (std::uint32_t k = start[v]; k < start[v + 1]; ++k) {
        std::uint32_t w = pairs[k].second;
        double cone = d_.samples[s] + g_ * distance(d_.positions[w], d_.positions[s]);
        // The margin keeps rounding from trading equal cones back and forth.
        if (cone < best[w] * (1.0 - 1e-12)) {
          best[w] = cone;
          d_.source[w] = s;
          heap.emplace(cone, w);
        }
      }
    }
    for (std::uint32_t v = 0; v < n; ++v) stats.corrected += d_.source[v] != v ? 1 : 0;
  }

  const Field& rho_;
  const std::vector<SizeSample>& sources_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> source_pairs_;
  std::vector<std::vector<std::uint32_t>> cell_sources_;  // per cell during refinement (indices into sources_)
  double g_;
  const GradationOptions& options_;
  GradedData& d_;
  std::unordered_map<std::uint64_t, double> cache_;  // rho at lattice points (lookups only)
};

}  // namespace

std::unique_ptr<Field> graded_field(const Field& rho, const BBox& domain, double gradation,
                                    const GradationOptions& options, GradationStats* stats) {
  return graded_field(rho, {}, domain, gradation, options, stats);
}

std::unique_ptr<Field> graded_field(const Field& rho, const std::vector<SizeSample>& sources, const BBox& domain,
                                    double gradation, const GradationOptions& options, GradationStats* stats) {
  if (!(gradation > 0.0) || !std::isfinite(gradation)) {
    throw InvalidSizeField(fmt::format("the gradation must be positive and finite, got {}", gradation));
  }
  if (domain.empty() || !is_finite(domain.lo) || !is_finite(domain.hi)) {
    throw InvalidSizeField("the gradation needs a finite, non-empty domain box");
  }
  if (!(options.cell_fraction > 0.0) || !(options.violation_fraction > 0.0) || options.max_depth < 1 ||
      options.max_depth > 28 || options.max_nodes < 16) {
    throw InvalidSizeField("bad gradation options (fractions must be positive, depth 1 to 28, max_nodes >= 16)");
  }
  auto data = std::make_shared<GradedData>();
  data->gradation = gradation;
  data->lattice_levels = options.max_depth + 2;  // so that 1/4 of the smallest leaf is a lattice step
  data->lattice_size = 1u << data->lattice_levels;
  double side = std::max(domain.width(), domain.height());
  if (!(side > 0.0)) side = 1.0;
  side *= 1.0 + 1e-9;  // the domain's far sides fall inside the half-open root
  Vec2 centre = 0.5 * (domain.lo + domain.hi);
  data->origin = centre - Vec2{0.5 * side, 0.5 * side};
  data->unit = side / data->lattice_size;
  data->cells.push_back(Cell{});

  GradationStats local;
  Builder(rho, sources, gradation, options, *data).run(local);
  if (stats) *stats = local;
  std::string description = fmt::format("{} graded to |grad| <= {}", rho.describe(), gradation);
  return std::make_unique<GradedField>(std::move(data), rho.clone(), std::move(description));
}

}  // namespace frontmesh
