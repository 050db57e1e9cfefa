// frontmesh sizing: the mesh size function rho(x, y).
//
// The size decides the whole mesh (the paper's premise). It comes from, in Gmsh's order:
//   1. the sources that apply: the background field (`Background Field = n`), the points'
//      characteristic lengths interpolated along curves (Mesh.MeshSizeFromPoints) and extended
//      inside (Mesh.MeshSizeExtendFromBoundary); their minimum is taken;
//   2. clamped to [Mesh.MeshSizeMin, Mesh.MeshSizeMax];
//   3. multiplied by Mesh.MeshSizeFactor (and the command line's --size-factor);
//   4. graded when asked (--gradation G, off by default): lowered where it grows faster than G per
//      unit length, so that |grad rho| <= G (graded_field in fields.h, an H-correction).
// A background mesh (--size-from FILE.msh) and the curvature sizes of arcs and splines
// (Mesh.MeshSizeFromCurvature = N, on the curves; inside through the gradation's cones) are
// sources combined by min in step 1. docs/sizing.md describes all of it.
// Where no source applies, the size is the model's bounding-box diagonal (Gmsh's fallback).
// Every value handed out is checked: a size that is <= 0, NaN or infinite is an InvalidSizeField
// error that names the point and the field.
//
// Fields are Gmsh's `Field[n]` objects. A SizeField owns its fields; copying clones them, so each
// thread can own a copy (fields such as a background mesh keep a walk hint and are not thread-safe).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frontmesh/core.h"
#include "frontmesh/geometry.h"

namespace frontmesh {

// One scalar field h(x, y) of Gmsh's Field[n] kind.
class Field {
 public:
  virtual ~Field() = default;
  // The raw value at p (may be anything, even NaN: SizeField checks the final size).
  virtual double value(Vec2 p) const = 0;
  // out[i] = value(p[i]) for i < n, the same values bit for bit, in one call (a MathEval field
  // evaluates a block of points per instruction). The default calls value() in order.
  virtual void values(const Vec2* p, std::size_t n, double* out) const;
  virtual std::unique_ptr<Field> clone() const = 0;
  // "field 1 (MathEval)"; used in error messages.
  virtual std::string describe() const = 0;
};

// Gmsh's MathEval field: an expression of x, y (and z = 0) compiled by CompiledExpression
// (src/sizing/expression.h) in muparser's dialect.
// Syntax: Gmsh's MathEx (+ - * / ^ %, parentheses, sqrt abs floor ceil round min max sign step,
// trigonometric/exponential/logarithmic functions, capitalised aliases such as Sqrt, constant pi)
// plus, as frontmesh extensions, comparisons, &&, ||, ?: and atan2. Throws InvalidSizeField at
// `where` (with the column inside the expression) for a syntax error.
std::unique_ptr<Field> make_math_eval_field(const std::string& expression, int id = 0,
                                            SourceLocation where = {});

// A field from a callable (C++ and Python users).
std::unique_ptr<Field> make_function_field(std::function<double(Vec2)> function,
                                           std::string description = "size function");

// Values at the nodes of a triangle mesh (counter-clockwise triangles), interpolated linearly;
// outside the mesh, the nearest triangle's value. Point location remembers the last triangle.
std::unique_ptr<Field> make_mesh_field(std::vector<Vec2> points,
                                       const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                       std::vector<double> values, std::string description);

// Builds Field[id] of the model (recursively, for fields that refer to other fields). Throws
// InvalidSizeField for an unknown type, a missing or bad option, or a reference cycle.
std::unique_ptr<Field> make_field(const Model& model, int id, const SourceLocation& where = {});

// Command-line / API adjustments applied on top of the model's own size specification.
struct SizeOverrides {
  double factor = 1.0;                    // multiplies Mesh.MeshSizeFactor (--size-factor)
  // Either replaces the model's whole size specification (background field and point sizes):
  std::optional<std::string> expression;  // --size "EXPR"
  std::shared_ptr<const Field> field;     // API callables
  // Combined with the model's specification by min (as Gmsh's Min field would):
  std::optional<std::string> size_from;   // --size-from FILE.msh (background mesh, view "size")
  std::optional<double> gradation;        // --gradation G (0 = off; none: kDefaultGradation)
};

// The gradation used when SizeOverrides::gradation is not given: 0 (off). docs/sizing.md has the
// measurements (0.3 raises alpha_min on the shared cases) and why it is not on by default.
extern const double kDefaultGradation;

class SizeField {
 public:
  SizeField() = default;
  SizeField(const SizeField& other);
  SizeField& operator=(const SizeField& other);
  SizeField(SizeField&&) noexcept = default;
  SizeField& operator=(SizeField&&) noexcept = default;
  ~SizeField() = default;

  static SizeField from_model(const Model& model, const SizeOverrides& overrides = {});
  // A constant size h everywhere (tests, simple uses).
  static SizeField constant(double h);

  // rho at p (background field, extension of point sizes; clamped; scaled; graded). Checked.
  double operator()(Vec2 p) const;
  // out[i] = (*this)(p[i]) for i < n, the same values bit for bit (the background field is
  // evaluated for all the points at once); throws as operator() would at the first point that
  // has no valid size.
  void operator()(const Vec2* p, std::size_t n, double* out) const;
  // The same without the check: NaN where rho is not a positive finite number (for trial points
  // that may lie outside the domain, where the size need not be defined).
  double at_or_nan(Vec2 p) const noexcept;
  // The same with `point_lc` (> 0) standing for the point sizes' extension at p (the mesher's
  // prediction before the extension is built); the gradation is not applied.
  double at_or_nan(Vec2 p, double point_lc) const noexcept;
  // out[i] = at_or_nan(p[i]) (point_lc null), or at_or_nan(p[i], point_lc[i]), for i < n: the same
  // values bit for bit, the background field evaluated for all the points at once.
  void at_or_nan(const Vec2* p, const double* point_lc, std::size_t n, double* out) const noexcept;
  // rho at parameter u of a curve of the model: as operator() at curve.eval(u), plus the points'
  // lc interpolated linearly in u between the curve's end points (Mesh.MeshSizeFromPoints) and
  // the curvature size 2 pi R(u) / N (Mesh.MeshSizeFromCurvature = N), by min.
  double on_curve(const Curve& curve, double u) const;
  double on_curve(const Curve& curve, double u, Vec2 at) const;  // at == curve.eval(u)

  // True when the points give sizes that Mesh.MeshSizeExtendFromBoundary extends inside: the
  // mesher then calls set_boundary_extension (the interior size is the minimum of that and the
  // background field, as in Gmsh).
  bool needs_boundary_extension() const { return extend_from_boundary_ && has_point_sizes_; }
  // The field that extends the boundary sizes inside (built by the mesher from the boundary mesh).
  // Its values are raw point sizes: they are clamped and scaled like every other source. With a
  // gradation and point sizes to extend, the graded field is built here (from_model leaves it
  // for this call, so that it is built once, over the sources including the extension).
  void set_boundary_extension(std::shared_ptr<const Field> extension);
  // The raw point size (lc) at parameter u of a curve, interpolated between its end points
  // (a periodic curve, without end points: the smallest lc of its control points); 0 = none.
  double point_size_on_curve(const Curve& curve, double u) const;
  // The raw lc of a point (0 = none).
  double point_size(int point_id) const;

  double min_size() const { return min_; }
  double max_size() const { return max_; }
  double factor() const { return factor_; }
  bool has_background() const { return background_ != nullptr; }
  double gradation() const { return gradation_; }  // 0 = not graded
  int from_curvature() const { return from_curvature_; }
  std::string describe() const;

 private:
  // Unscaled, unclamped minimum of the sources at p; `point_lc` is the interpolated point size
  // (0 = none).
  double combine(Vec2 p, double point_lc) const;
  // The same with the background field's value at p given (ignored without a background field).
  double combine(Vec2 p, double background, double point_lc) const;
  double finish(Vec2 p, double raw) const;
  // Throws the InvalidSizeField of a size that is `what` at p ("infinite", "NaN"; null: the value
  // raw); out of line, so that combine() and finish() stay small enough to be inlined.
  [[noreturn]] void throw_invalid(Vec2 p, const char* what, double raw = 0.0) const;
  // Builds graded_ from a copy of this field without it (and the curvature samples as sources).
  void grade();

  std::unique_ptr<Field> background_;
  std::shared_ptr<const Field> extension_;
  std::vector<std::pair<int, double>> point_lc_;  // (point id, lc > 0), sorted by id
  bool has_point_sizes_ = false;
  bool from_points_ = true;
  bool extend_from_boundary_ = true;
  double min_ = 0.0;
  double max_ = 1e22;
  double factor_ = 1.0;
  double fallback_ = 1.0;  // model bounding-box diagonal
  SourceLocation where_;   // of the background field statement
  int from_curvature_ = 0;   // Mesh.MeshSizeFromCurvature (0 = off)
  double gradation_ = 0.0;   // 0 = off
  BBox domain_;              // the model's bounding box (the gradation's quadtree)
  std::vector<std::pair<Vec2, double>> curvature_samples_;  // (point, raw curvature size) on curves
  std::unique_ptr<Field> graded_;  // the final size when gradation_ > 0 (finished values)
};

}  // namespace frontmesh
