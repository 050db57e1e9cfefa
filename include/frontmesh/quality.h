// frontmesh quality: the paper's triangle quality measures and the size conformity of a mesh.
//
//   alpha(ABC) = 2 sqrt(3) |AB x AC| / (|AB|^2 + |BC|^2 + |CA|^2)     (paper, eq. 1)
//   beta(ABC)  = 2 r / R   (inscribed over circumscribed radius)      (paper, eq. 2)
// Both are 1 for the equilateral triangle and tend to 0 for degenerate ones. The size
// conformity of an edge is its length over rho at its midpoint; a mesh reports the fraction of
// edges with conformity in [1/sqrt(2), sqrt(2)], and the mean, min and max (DESIGN.md section 8).
#pragma once

#include <array>
#include <vector>

#include "frontmesh/core.h"
#include "frontmesh/mesh.h"
#include "frontmesh/sizing.h"

namespace frontmesh {

double triangle_alpha(Vec2 a, Vec2 b, Vec2 c);
double triangle_beta(Vec2 a, Vec2 b, Vec2 c);
// The smallest and largest interior angle, in degrees.
std::array<double, 2> triangle_angles(Vec2 a, Vec2 b, Vec2 c);

inline constexpr int kHistogramBins = 20;  // bins of width 0.05 over [0, 1]

struct QualitySummary {
  std::size_t triangles = 0, nodes = 0, edges = 0;
  double alpha_min = 0, alpha_mean = 0, beta_min = 0, beta_mean = 0;
  double angle_min = 0, angle_max = 0;  // degrees
  std::array<std::size_t, kHistogramBins> alpha_histogram{}, beta_histogram{};
  // Size conformity (only when measured against a size field).
  bool has_conformity = false;
  double conformity_in_range = 0;  // fraction of edges with length / rho in [1/sqrt 2, sqrt 2]
  double conformity_mean = 0, conformity_min = 0, conformity_max = 0;
};

// Quality of every triangle of the mesh (alpha[t], beta[t]).
std::vector<double> triangle_alphas(const Mesh& mesh);
std::vector<double> triangle_betas(const Mesh& mesh);

// Summary of the whole mesh; conformity when `size` is given (evaluated at edge midpoints). On up
// to `threads` threads (0 = all cores), with the same figures, bit for bit, for any count.
QualitySummary measure_quality(const Mesh& mesh, const SizeField* size = nullptr, int threads = 1);

}  // namespace frontmesh
