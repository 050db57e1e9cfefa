// Sizes from the curvature of the boundary curves (Gmsh's Mesh.MeshSizeFromCurvature = N):
// N elements per 2 pi of turning, so an element spans 2 pi / N radians of the osculating
// circle: h = 2 pi R / N. See fields.h.
#include <cmath>
#include <numbers>

#include "frontmesh/fields.h"

namespace frontmesh {

double curvature_size(const Curve& curve, double u, int n) {
  if (n <= 0) return INFINITY;
  if (curve.kind() == CurveKind::line) return INFINITY;
  Vec2 d1 = curve.derivative(u);
  Vec2 d2 = curve.second_derivative(u);
  double speed = norm(d1);
  double turn = std::fabs(cross(d1, d2));  // |P' x P''| = kappa |P'|^3
  // Straight to within rounding (a collinear spline, an inflection point): no size from it.
  if (!(turn > 1e-14 * speed * norm(d2)) || !(speed > 0.0)) return INFINITY;
  double radius = speed * speed * speed / turn;
  return 2.0 * std::numbers::pi * radius / n;
}

}  // namespace frontmesh
