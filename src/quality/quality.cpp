// Quality measures. See quality.h.
#include "frontmesh/quality.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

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

QualitySummary measure_quality(const Mesh& mesh, const SizeField* size) {
  QualitySummary q;
  q.triangles = mesh.triangles.size();
  q.nodes = mesh.points.size();
  auto bin = [](double v) { return std::clamp(static_cast<int>(v * kHistogramBins), 0, kHistogramBins - 1); };
  double alpha_sum = 0, beta_sum = 0;
  q.alpha_min = q.beta_min = q.angle_min = INFINITY;
  q.angle_max = 0;
  for (const auto& tri : mesh.triangles) {
    Vec2 a = mesh.points[tri[0]], b = mesh.points[tri[1]], c = mesh.points[tri[2]];
    double alpha = triangle_alpha(a, b, c), beta = triangle_beta(a, b, c);
    auto angles = triangle_angles(a, b, c);
    alpha_sum += alpha;
    beta_sum += beta;
    q.alpha_min = std::min(q.alpha_min, alpha);
    q.beta_min = std::min(q.beta_min, beta);
    q.angle_min = std::min(q.angle_min, angles[0]);
    q.angle_max = std::max(q.angle_max, angles[1]);
    ++q.alpha_histogram[bin(alpha)];
    ++q.beta_histogram[bin(beta)];
  }
  if (q.triangles > 0) {
    q.alpha_mean = alpha_sum / static_cast<double>(q.triangles);
    q.beta_mean = beta_sum / static_cast<double>(q.triangles);
  } else {
    q.alpha_min = q.beta_min = q.angle_min = 0;
  }
  // Unique undirected edges of the triangles (or the line elements of a 1D mesh), in increasing
  // order of their key (min, max): the first edge of each group.
  auto ends = [&mesh](std::size_t e) {
    if (mesh.triangles.empty()) return std::pair<std::uint32_t, std::uint32_t>{mesh.edges[e][0], mesh.edges[e][1]};
    const auto& t = mesh.triangles[e / 3];
    return std::pair<std::uint32_t, std::uint32_t>{t[e % 3], t[(e + 1) % 3]};
  };
  std::size_t count = mesh.triangles.empty() ? mesh.edges.size() : 3 * mesh.triangles.size();
  const bool conformity = size != nullptr;
  double sum = 0;
  std::size_t in_range = 0, edges = 0;
  q.conformity_min = INFINITY;
  q.conformity_max = 0;
  const double lo = 1.0 / std::sqrt(2.0), hi = std::sqrt(2.0);
  detail::for_each_edge_group(count, ends, [&](const std::uint32_t* first, const std::uint32_t*) {
    ++edges;
    if (!conformity) return;
    auto [u, v] = ends(*first);
    Vec2 p = mesh.points[u], r = mesh.points[v];
    double c = distance(p, r) / (*size)(0.5 * (p + r));
    sum += c;
    in_range += (c >= lo && c <= hi) ? 1 : 0;
    q.conformity_min = std::min(q.conformity_min, c);
    q.conformity_max = std::max(q.conformity_max, c);
  });
  q.edges = edges;
  if (conformity && edges > 0) {
    q.has_conformity = true;
    q.conformity_mean = sum / static_cast<double>(edges);
    q.conformity_in_range = static_cast<double>(in_range) / static_cast<double>(edges);
  } else {
    q.conformity_min = q.conformity_max = 0;
  }
  return q;
}

}  // namespace frontmesh
