// SizeField: combines the size sources of a model in Gmsh's order. See sizing.h.
#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "frontmesh/fields.h"
#include "frontmesh/sizing.h"

namespace frontmesh {

namespace {

class FunctionField final : public Field {
 public:
  FunctionField(std::function<double(Vec2)> function, std::string description)
      : function_(std::move(function)), description_(std::move(description)) {}
  double value(Vec2 p) const override { return function_(p); }
  std::unique_ptr<Field> clone() const override { return std::make_unique<FunctionField>(*this); }
  std::string describe() const override { return description_; }

 private:
  std::function<double(Vec2)> function_;
  std::string description_;
};

// The size without its gradation (a copy of the SizeField before grading): what graded_field
// samples. NaN where that size is not defined (outside the model's fields, errors).
class UngradedSize final : public Field {
 public:
  explicit UngradedSize(SizeField size) : size_(std::move(size)) {}
  double value(Vec2 p) const override { return size_.at_or_nan(p); }
  std::unique_ptr<Field> clone() const override { return std::make_unique<UngradedSize>(*this); }
  std::string describe() const override { return size_.describe(); }

 private:
  SizeField size_;
};

// Curvature samples per polynomial piece of a spline (between two breaks) and per arc.
constexpr int kCurvatureSamplesPerPiece = 16;

// The gradation's quadtree leaves where rho is smooth, as a multiple of rho: coarse, since the
// cones are exact and only regions where the samples break the bound need fine leaves (there the
// leaves go down to GradationOptions::violation_fraction of rho). Costs about one sample per
// eight triangles of the mesh instead of two per triangle.
constexpr double kGradationCellFraction = 2.0;
// And its budget: bounds the cost on huge meshes (the grading runs before --time-limit and
// --max-elements can stop anything); beyond it the correction is coarser, never above rho.
constexpr std::size_t kGradationMaxNodes = 100'000;

class ConstantField final : public Field {
 public:
  explicit ConstantField(double h) : h_(h) {}
  double value(Vec2) const override { return h_; }
  std::unique_ptr<Field> clone() const override { return std::make_unique<ConstantField>(*this); }
  std::string describe() const override { return fmt::format("constant size {}", h_); }

 private:
  double h_;
};

}  // namespace

// Off by default. Measured (docs/sizing.md, bench/gradation_study.py): 0.3 raises alpha_min on
// both shared cases, but the grading runs before --time-limit and --max-elements can act and
// costs seconds on meshes of millions of triangles, so it is asked for explicitly.
const double kDefaultGradation = 0.0;

std::unique_ptr<Field> make_function_field(std::function<double(Vec2)> function, std::string description) {
  return std::make_unique<FunctionField>(std::move(function), std::move(description));
}

std::unique_ptr<Field> make_field(const Model& model, int id, const SourceLocation& where) {
  // Gmsh's field types (src/sizing/fields*.cpp).
  return make_gmsh_field(model, id, where);
}

SizeField::SizeField(const SizeField& other)
    : background_(other.background_ ? other.background_->clone() : nullptr),
      extension_(other.extension_ ? std::shared_ptr<const Field>(other.extension_->clone()) : nullptr),  // own state per copy (threads)
      point_lc_(other.point_lc_),
      has_point_sizes_(other.has_point_sizes_),
      from_points_(other.from_points_),
      extend_from_boundary_(other.extend_from_boundary_),
      min_(other.min_),
      max_(other.max_),
      factor_(other.factor_),
      fallback_(other.fallback_),
      where_(other.where_),
      from_curvature_(other.from_curvature_),
      gradation_(other.gradation_),
      domain_(other.domain_),
      curvature_samples_(other.curvature_samples_),
      graded_(other.graded_ ? other.graded_->clone() : nullptr) {}

SizeField& SizeField::operator=(const SizeField& other) {
  if (this != &other) *this = SizeField(other);
  return *this;
}

SizeField SizeField::from_model(const Model& model, const SizeOverrides& overrides) {
  SizeField s;
  s.min_ = model.size.min;
  s.max_ = model.size.max > 0.0 ? model.size.max : 1e22;
  s.factor_ = model.size.factor * overrides.factor;
  s.from_points_ = model.size.from_points;
  s.extend_from_boundary_ = model.size.extend_from_boundary;
  if (!(s.factor_ > 0.0) || !std::isfinite(s.factor_)) {
    throw InvalidSizeField(fmt::format("the mesh size factor must be positive and finite, got {}", s.factor_));
  }
  if (!(s.min_ >= 0.0) || !(s.min_ <= s.max_)) {
    throw InvalidSizeField(
        fmt::format("Mesh.MeshSizeMin = {} and Mesh.MeshSizeMax = {} do not make a range", s.min_, s.max_));
  }
  // A size given by the caller replaces the model's whole size specification (points included).
  if (overrides.field) {
    s.background_ = overrides.field->clone();
    s.from_points_ = false;
  } else if (overrides.expression) {
    s.background_ = make_math_eval_field(*overrides.expression, 0, SourceLocation{"--size", 0, 0});
    s.from_points_ = false;
  } else if (model.background_field > 0) {
    s.background_ = make_field(model, model.background_field, model.background_field_where);
    s.where_ = model.background_field_where;
  }
  // A background mesh joins the model's own specification by min, as a Gmsh Min field would.
  if (overrides.size_from) {
    std::unique_ptr<Field> mesh = read_size_mesh(*overrides.size_from);
    if (s.background_) {
      std::vector<std::unique_ptr<Field>> both;
      both.push_back(std::move(s.background_));
      both.push_back(std::move(mesh));
      s.background_ = make_min_field(std::move(both), "the minimum of the model's field and " + *overrides.size_from);
    } else {
      s.background_ = std::move(mesh);
    }
  }
  if (s.from_points_) {
    for (const Point& p : model.points()) {
      if (p.lc > 0.0) s.point_lc_.emplace_back(p.id, p.lc);
    }
    std::sort(s.point_lc_.begin(), s.point_lc_.end());
    s.has_point_sizes_ = !s.point_lc_.empty();
  }
  double diagonal = model.bbox().diagonal();
  s.fallback_ = diagonal > 0.0 ? diagonal : 1.0;
  s.domain_ = model.bbox();

  double g = overrides.gradation.value_or(kDefaultGradation);
  if (!(g >= 0.0) || !std::isfinite(g)) {
    throw InvalidSizeField(
        fmt::format("the gradation must be a finite number >= 0 (0 = off), got {}", g),
        SourceLocation{"--gradation", 0, 0});
  }
  s.gradation_ = g;

  s.from_curvature_ = model.size.from_curvature;
  // The curvature samples are the gradation's point sources (on the curves themselves the
  // size takes curvature_size directly): only a graded field needs them.
  if (s.from_curvature_ > 0 && s.gradation_ > 0.0) {
    for (const Curve& c : model.curves()) {
      if (c.kind() == CurveKind::line) continue;
      const std::vector<double>& breaks = c.breaks();
      for (std::size_t piece = 0; piece + 1 < breaks.size(); ++piece) {
        for (int k = 0; k < kCurvatureSamplesPerPiece; ++k) {
          double u = breaks[piece] + (breaks[piece + 1] - breaks[piece]) * (k + 0.5) / kCurvatureSamplesPerPiece;
          double h = curvature_size(c, u, s.from_curvature_);
          if (std::isfinite(h)) s.curvature_samples_.emplace_back(c.eval(u), h);
        }
      }
    }
  }

  // With point sizes to extend inside, the mesher sets the extension next, and the grading is
  // done then, once, over all the sources (the boundary sizes are then not graded).
  if (s.gradation_ > 0.0 && !s.needs_boundary_extension()) s.grade();
  return s;
}

void SizeField::grade() {
  graded_.reset();
  if (!(gradation_ > 0.0) || domain_.empty()) return;
  // The sources are graded as the mesher sees them: clamped and scaled.
  std::vector<SizeSample> sources;
  sources.reserve(curvature_samples_.size());
  for (const auto& [at, h] : curvature_samples_) sources.push_back({at, std::clamp(h, min_, max_) * factor_});
  UngradedSize rho(*this);
  GradationOptions options;
  options.cell_fraction = kGradationCellFraction;
  options.max_nodes = kGradationMaxNodes;
  graded_ = graded_field(rho, sources, domain_, gradation_, options);
}

SizeField SizeField::constant(double h) {
  if (!(h > 0.0) || !std::isfinite(h)) {
    throw InvalidSizeField(fmt::format("a constant mesh size must be positive and finite, got {}", h));
  }
  SizeField s;
  s.background_ = std::make_unique<ConstantField>(h);
  s.fallback_ = h;
  return s;
}

void SizeField::set_boundary_extension(std::shared_ptr<const Field> extension) {
  extension_ = std::move(extension);
  if (gradation_ > 0.0) grade();
}

void Field::values(const Vec2* p, std::size_t n, double* out) const {
  for (std::size_t i = 0; i < n; ++i) out[i] = value(p[i]);
}

double SizeField::combine(Vec2 p, double point_lc) const {
  return combine(p, background_ ? background_->value(p) : INFINITY, point_lc);
}

double SizeField::combine(Vec2 p, double background, double point_lc) const {
  double raw = INFINITY;  // "no source"
  if (background_) {
    raw = background;
    if (std::isinf(raw)) throw_invalid(p, "infinite");
  }
  if (point_lc > 0.0) raw = std::fmin(raw, point_lc);
  if (point_lc == 0.0 && extension_) raw = std::fmin(raw, extension_->value(p));
  return raw;
}

double SizeField::finish(Vec2 p, double raw) const {
  if (std::isnan(raw)) throw_invalid(p, "NaN");
  if (raw == INFINITY && !background_) raw = fallback_;
  double h = std::clamp(raw, min_, max_);
  if (h >= 1e22 && !background_) h = fallback_;
  h *= factor_;
  if (!(h > 0.0) || !std::isfinite(h)) throw_invalid(p, nullptr, raw);
  return h;
}

[[gnu::cold, gnu::noinline]] void SizeField::throw_invalid(Vec2 p, const char* what, double raw) const {
  const std::string value = what ? std::string(what) : fmt::format("{}", raw);
  throw InvalidSizeField(fmt::format("{} is {} at ({:.17g}, {:.17g}); a mesh size must be positive and "
                                     "finite everywhere in the domain",
                                     describe(), value, p.x, p.y),
                         where_);
}

double SizeField::operator()(Vec2 p) const {
  if (graded_) {
    double h = graded_->value(p);
    if (h > 0.0 && std::isfinite(h)) return h;
    // Undefined there: the ungraded size says why (and throws).
  }
  return finish(p, combine(p, 0.0));
}

void SizeField::operator()(const Vec2* p, std::size_t n, double* out) const {
  auto one_by_one = [&] {
    for (std::size_t i = 0; i < n; ++i) out[i] = (*this)(p[i]);
  };
  if (graded_ || !background_) return one_by_one();
  // The background's values first (fields are pure functions of the point, so the order in which
  // they are asked does not change them), then the rest point by point, in order. A background
  // that throws: one by one, so that the error is the first point's, as it would be.
  try {
    background_->values(p, n, out);
  } catch (...) {
    return one_by_one();
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = finish(p[i], combine(p[i], out[i], 0.0));
}

void SizeField::at_or_nan(const Vec2* p, const double* point_lc, std::size_t n, double* out) const noexcept {
  auto one_by_one = [&] {
    for (std::size_t i = 0; i < n; ++i) out[i] = point_lc ? at_or_nan(p[i], point_lc[i]) : at_or_nan(p[i]);
  };
  if ((graded_ && !point_lc) || !background_) return one_by_one();
  try {
    background_->values(p, n, out);
  } catch (const Error&) {
    return one_by_one();  // the point that fails gives NaN, the others their values, as one by one
  }
  for (std::size_t i = 0; i < n; ++i) {
    try {
      out[i] = finish(p[i], combine(p[i], out[i], point_lc ? point_lc[i] : 0.0));
    } catch (const Error&) {
      out[i] = NAN;
    }
  }
}

double SizeField::at_or_nan(Vec2 p) const noexcept {
  try {
    if (graded_) {
      double h = graded_->value(p);
      return h > 0.0 && std::isfinite(h) ? h : NAN;
    }
  } catch (const Error&) {
    return NAN;
  }
  return at_or_nan(p, 0.0);
}

double SizeField::at_or_nan(Vec2 p, double point_lc) const noexcept {
  try {
    return finish(p, combine(p, point_lc));
  } catch (const Error&) {
    return NAN;
  }
}

double SizeField::on_curve(const Curve& curve, double u) const { return on_curve(curve, u, curve.eval(u)); }

double SizeField::point_size(int point_id) const {
  auto it = std::lower_bound(point_lc_.begin(), point_lc_.end(), std::make_pair(point_id, -HUGE_VAL));
  return it != point_lc_.end() && it->first == point_id ? it->second : 0.0;
}

double SizeField::point_size_on_curve(const Curve& curve, double u) const {
  if (!has_point_sizes_) return 0.0;
  if (curve.periodic()) {
    // No end points: the smallest lc of its control points (else the closed curve would have
    // no point size at all, and a handful of chords).
    double smallest = 0.0;
    for (int id : curve.point_ids()) {
      double lc = point_size(id);
      if (lc > 0.0 && (smallest == 0.0 || lc < smallest)) smallest = lc;
    }
    return smallest;
  }
  double a = point_size(curve.start_point()), b = point_size(curve.end_point());
  if (a > 0.0 && b > 0.0) return (1.0 - u) * a + u * b;
  return std::fmax(a, b);
}

double SizeField::on_curve(const Curve& curve, double u, Vec2 at) const {
  double raw = combine(at, point_size_on_curve(curve, u));
  if (from_curvature_ > 0) raw = std::fmin(raw, curvature_size(curve, u, from_curvature_));
  double h = finish(at, raw);
  if (graded_) h = std::fmin(h, graded_->value(at));  // fmin: a NaN (no size) leaves h
  return h;
}

std::string SizeField::describe() const {
  if (background_) return "the mesh size (" + background_->describe() + ")";
  return "the mesh size";
}

}  // namespace frontmesh
