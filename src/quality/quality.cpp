// Quality measures. See quality.h.
#include "frontmesh/quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "core/parallel.h"
#include "mesh/edge_order.h"

namespace frontmesh {

double triangle_alpha(Vec2 a, Vec2 b, Vec2 c) {
  double area2 = cross(b - a, c - a);  // twice the signed area
  double sum = norm2(b - a) + norm2(c - b) + norm2(a - c);
  if (!(sum > 0.0)) return 0.0;
  return 2.0 * std::sqrt(3.0) * area2 / sum;
}

double triangle_beta(Vec2 a, Vec2 b, Vec2 c) {
  // r = area / s, R = |AB||BC||CA| / (4 area)  =>  2r/R = 8 area^2 / (s |AB||BC||CA|)
  double la = distance(b, c), lb = distance(c, a), lc = distance(a, b);
  double s = 0.5 * (la + lb + lc);
  double area = 0.5 * cross(b - a, c - a);
  double product = la * lb * lc;
  if (!(product > 0.0) || !(s > 0.0)) return 0.0;
  double beta = 8.0 * area * std::fabs(area) / (s * product);
  return beta;
}

std::array<double, 2> triangle_angles(Vec2 a, Vec2 b, Vec2 c) {
  auto angle = [](Vec2 p, Vec2 q, Vec2 r) {  // at p
    Vec2 u = q - p, v = r - p;
    return std::atan2(std::fabs(cross(u, v)), dot(u, v)) * 180.0 / std::numbers::pi;
  };
  double x = angle(a, b, c), y = angle(b, c, a), z = angle(c, a, b);
  return {std::min({x, y, z}), std::max({x, y, z})};
}

std::vector<double> triangle_alphas(const Mesh& mesh) {
  std::vector<double> out(mesh.triangles.size());
  for (std::size_t t = 0; t < out.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    out[t] = triangle_alpha(mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]);
  }
  return out;
}

std::vector<double> triangle_betas(const Mesh& mesh) {
  std::vector<double> out(mesh.triangles.size());
  for (std::size_t t = 0; t < out.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    out[t] = triangle_beta(mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]);
  }
  return out;
}

namespace {

constexpr std::size_t kChunk = std::size_t{1} << 16;  // triangles or vertices per parallel chunk

// The part of a summary one chunk of triangles or edges contributes.
struct Partial {
  double alpha_sum = 0, beta_sum = 0;
  double alpha_min = INFINITY, beta_min = INFINITY, angle_min = INFINITY, angle_max = 0;
  std::array<std::size_t, kHistogramBins> alpha_histogram{}, beta_histogram{};
  double conformity_sum = 0, conformity_min = INFINITY, conformity_max = 0;
  std::size_t in_range = 0, edges = 0;
};

int bin(double v) { return std::clamp(static_cast<int>(v * kHistogramBins), 0, kHistogramBins - 1); }

// Passes over the triangles that cannot change the smallest or the largest angle found so far,
// so that only a few need triangle_angles' three arc tangents. The angle at a corner is
// atan2(y, x) with y = |u x v| and x = u . v, u and v the corner's two edges, exactly as
// triangle_angles computes them; it is safely above an angle m below 90 degrees when x <= 0 or
// y > tan(m) x (1 + kMargin), and safely below an angle M of 91 degrees or more when x > 0 or
// y > tan(180 - M) |x| (1 + kMargin). The margin is far above the rounding of atan2 and of the
// conversion to degrees, so a triangle passed over would not have changed either extreme: the
// summary is the one of all the triangles, bit for bit.
class AngleExtremes {
 public:
  AngleExtremes(double& smallest, double& largest) : smallest_(smallest), largest_(largest) { update(); }

  void add(Vec2 a, Vec2 b, Vec2 c) {
    if (inside(a, b, c) && inside(b, c, a) && inside(c, a, b)) return;
    std::array<double, 2> angles = triangle_angles(a, b, c);
    if (angles[0] < smallest_ || angles[1] > largest_) {
      smallest_ = std::min(smallest_, angles[0]);
      largest_ = std::max(largest_, angles[1]);
      update();
    }
  }

 private:
  static constexpr double kMargin = 1e-9;
  static constexpr double kDegree = std::numbers::pi / 180.0;

  void update() {
    // Only a smallest angle of at most 60 degrees (plus rounding) and a largest one of 91
    // degrees or more allow passing over (nearer 90 the tangent is too steep for the margin):
    // before the first triangle, and in meshes without such an angle, every triangle is measured.
    above_ = smallest_ <= 60.001 ? std::tan(smallest_ * kDegree) * (1.0 + kMargin) : -1.0;
    below_ = largest_ >= 91.0 && largest_ <= 180.0 ? std::tan((180.0 - largest_) * kDegree) * (1.0 + kMargin) : -1.0;
  }

  // The angle at p of triangle (p, q, r) is safely inside (smallest, largest).
  bool inside(Vec2 p, Vec2 q, Vec2 r) const {
    if (above_ < 0.0 || below_ < 0.0) return false;
    Vec2 u = q - p, v = r - p;
    double y = std::fabs(cross(u, v)), x = dot(u, v);
    return x > 0.0 ? y > above_ * x : y > below_ * -x;
  }

  double& smallest_;
  double& largest_;
  double above_ = -1.0, below_ = -1.0;
};

void add_triangles(const Mesh& mesh, std::size_t first, std::size_t last, Partial& p) {
  AngleExtremes angles(p.angle_min, p.angle_max);
  for (std::size_t t = first; t < last; ++t) {
    const auto& tri = mesh.triangles[t];
    Vec2 a = mesh.points[tri[0]], b = mesh.points[tri[1]], c = mesh.points[tri[2]];
    double alpha = triangle_alpha(a, b, c), beta = triangle_beta(a, b, c);
    angles.add(a, b, c);
    p.alpha_sum += alpha;
    p.beta_sum += beta;
    p.alpha_min = std::min(p.alpha_min, alpha);
    p.beta_min = std::min(p.beta_min, beta);
    ++p.alpha_histogram[bin(alpha)];
    ++p.beta_histogram[bin(beta)];
  }
}

}  // namespace

QualitySummary measure_quality(const Mesh& mesh, const SizeField* size, int threads) {
  QualitySummary q;
  q.triangles = mesh.triangles.size();
  q.nodes = mesh.points.size();
  const bool conformity = size != nullptr;
  // The unique undirected edges. With the neighbour table (the mesher's meshes have it), each
  // triangle's edges that have no neighbour or a neighbour of a higher number: every edge once,
  // in triangle order, in chunks of kChunk triangles. Without it (a 1D mesh, or triangles alone),
  // the edges grouped by their key (min, max), in increasing order: the first edge of each group,
  // the buckets (by smaller end) in chunks of kChunk vertices.
  const bool by_neighbours = !mesh.triangles.empty() && mesh.neighbours.size() == mesh.triangles.size();
  auto ends = [&mesh](std::size_t e) {
    if (mesh.triangles.empty()) return std::pair<std::uint32_t, std::uint32_t>{mesh.edges[e][0], mesh.edges[e][1]};
    const auto& t = mesh.triangles[e / 3];
    return std::pair<std::uint32_t, std::uint32_t>{t[e % 3], t[(e + 1) % 3]};
  };
  detail::EdgeBuckets buckets(by_neighbours ? 0 : (mesh.triangles.empty() ? mesh.edges.size() : 3 * mesh.triangles.size()),
                              ends);

  // Chunks of triangles, then chunks of edges, each summed on its own and combined in order.
  const std::size_t triangle_chunks = detail::chunk_count(q.triangles, kChunk);
  const std::size_t edge_chunks = by_neighbours ? triangle_chunks : detail::chunk_count(buckets.bucket_count(), kChunk);
  const std::size_t chunks = triangle_chunks + edge_chunks;
  std::vector<Partial> partial(chunks);
  const std::size_t workers = detail::worker_count(threads, chunks);
  std::vector<SizeField> copies;  // worker w > 0 evaluates copies[w - 1] (fields are not shared)
  if (conformity) copies.assign(workers - 1, *size);
  const double lo = 1.0 / std::sqrt(2.0), hi = std::sqrt(2.0);
  detail::for_chunks(chunks, workers, [&](std::size_t chunk, std::size_t worker) {
    Partial& p = partial[chunk];
    if (chunk < triangle_chunks) {
      add_triangles(mesh, chunk * kChunk, std::min(q.triangles, (chunk + 1) * kChunk), p);
      return;
    }
    const SizeField* field = !conformity || worker == 0 ? size : &copies[worker - 1];
    // The sizes at the edges' midpoints are asked kBatch at a time (a MathEval field evaluates
    // them a block per instruction); the edges are summed in the same order as one by one.
    constexpr std::size_t kBatch = 256;
    std::array<Vec2, kBatch> midpoints;
    std::array<double, kBatch> lengths, sizes;
    std::size_t pending = 0;
    auto flush = [&] {
      (*field)(midpoints.data(), pending, sizes.data());
      for (std::size_t i = 0; i < pending; ++i) {
        double c = lengths[i] / sizes[i];
        p.conformity_sum += c;
        p.in_range += (c >= lo && c <= hi) ? 1 : 0;
        p.conformity_min = std::min(p.conformity_min, c);
        p.conformity_max = std::max(p.conformity_max, c);
      }
      pending = 0;
    };
    auto edge = [&](std::uint32_t u, std::uint32_t v) {
      ++p.edges;
      if (!field) return;
      Vec2 a = mesh.points[u], b = mesh.points[v];
      lengths[pending] = distance(a, b);
      midpoints[pending] = 0.5 * (a + b);
      if (++pending == kBatch) flush();
    };
    std::size_t first = (chunk - triangle_chunks) * kChunk;
    if (by_neighbours) {
      for (std::size_t t = first; t < std::min(q.triangles, first + kChunk); ++t) {
        const auto& corners = mesh.triangles[t];
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t across = mesh.neighbours[t][k];
          if (across == kNone || across > t) edge(corners[(k + 1) % 3], corners[(k + 2) % 3]);
        }
      }
    } else {
      buckets.for_each_group(first, std::min(buckets.bucket_count(), first + kChunk),
                             [&](const std::uint32_t* group, const std::uint32_t*) {
                               auto [u, v] = ends(*group);
                               edge(u, v);
                             });
    }
    if (pending > 0) flush();
  });

  Partial all;
  for (const Partial& p : partial) {
    all.alpha_sum += p.alpha_sum;
    all.beta_sum += p.beta_sum;
    all.alpha_min = std::min(all.alpha_min, p.alpha_min);
    all.beta_min = std::min(all.beta_min, p.beta_min);
    all.angle_min = std::min(all.angle_min, p.angle_min);
    all.angle_max = std::max(all.angle_max, p.angle_max);
    for (int k = 0; k < kHistogramBins; ++k) {
      all.alpha_histogram[k] += p.alpha_histogram[k];
      all.beta_histogram[k] += p.beta_histogram[k];
    }
    all.conformity_sum += p.conformity_sum;
    all.in_range += p.in_range;
    all.edges += p.edges;
    all.conformity_min = std::min(all.conformity_min, p.conformity_min);
    all.conformity_max = std::max(all.conformity_max, p.conformity_max);
  }
  q.edges = all.edges;
  q.alpha_histogram = all.alpha_histogram;
  q.beta_histogram = all.beta_histogram;
  if (q.triangles > 0) {
    q.alpha_min = all.alpha_min;
    q.beta_min = all.beta_min;
    q.angle_min = all.angle_min;
    q.angle_max = all.angle_max;
    q.alpha_mean = all.alpha_sum / static_cast<double>(q.triangles);
    q.beta_mean = all.beta_sum / static_cast<double>(q.triangles);
  }
  if (conformity && q.edges > 0) {
    q.has_conformity = true;
    q.conformity_mean = all.conformity_sum / static_cast<double>(q.edges);
    q.conformity_in_range = static_cast<double>(all.in_range) / static_cast<double>(q.edges);
    q.conformity_min = all.conformity_min;
    q.conformity_max = all.conformity_max;
  }
  return q;
}

}  // namespace frontmesh
