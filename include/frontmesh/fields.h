// frontmesh fields: Gmsh's size fields, background meshes, gradation control and curvature sizes.
//
// Fields (Gmsh 4.8's meaning and option names; docs/sizing.md lists every option):
//   MathEval   an expression of x, y, z and of other fields' values F1, F2, ...
//   Distance   distance to listed points and to NumPointsPerCurve (alias Sampling) points per
//              listed curve at u = i / (N - 1), i = 1 .. N - 2 (Gmsh's sampling), found with a
//              kd-tree over the samples
//   Threshold  SizeMin below DistMin, SizeMax above DistMax, linear or sigmoid in between
//   Box, Ball  VIn inside, VOut outside, linear over an optional Thickness around
//   Min, Max   of a list of fields
//   Restrict   another field inside listed surfaces / on listed curves and points, kMaxSize
//              elsewhere (Gmsh >= 4.9 semantics with IncludeBoundary)
//   Constant   VIn on listed entities, VOut elsewhere (a Gmsh >= 4.9 field)
//   PostView   node values of a mesh read from a .msh file (read_mesh_views)
// Every field refers to other fields by id; make_gmsh_field builds the whole tree (a field used
// twice is built twice) and rejects unknown types and options, missing required options, values
// of the wrong kind, references to entities or fields that do not exist, and reference cycles,
// with an InvalidSizeField at the offending option's location.
//
// Gradation (graded_field): the size h is made to satisfy |grad h| <= G by taking, at every
// point, the smallest cone h0(y) + G |x - y| over samples y of the input on a quadtree adapted to
// it, never more than the input itself (extra point sources, such as curvature sizes on the
// curves, add their cones). Curvature sizes (curvature_size): 2 pi R(u) / N.
//
// Invariants: fields are immutable once built, except for evaluation hints (the background
// mesh's last triangle), which make a field object unsafe to share between threads: clone() it
// per thread.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "frontmesh/core.h"
#include "frontmesh/geometry.h"
#include "frontmesh/sizing.h"

namespace frontmesh {

// Gmsh's MAX_LC: the value of a field where it sets no size (Restrict outside its entities,
// Threshold beyond DistMax with StopAtDistMax, Constant's default VOut).
inline constexpr double kMaxSize = 1e22;

// ---------------------------------------------------------------------------------------------
// Fields of a model

// A post-processing view: a scalar per node of a triangle mesh (Gmsh's $NodeData).
struct MeshView {
  std::string name;  // the view's name (first string tag), may be empty
  std::string file;  // where it was read from, for messages
  std::vector<Vec2> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise
  std::vector<double> values;                           // per point
};

// Builds Field[id] of the model as Gmsh 4.8 would (see the list above and docs/sizing.md).
// `views` are the post-processing views a PostView field may refer to, in Gmsh's order (the
// i-th view has ViewIndex i and ViewTag i, as in a fresh Gmsh session).
std::unique_ptr<Field> make_gmsh_field(const Model& model, int id, const SourceLocation& where = {},
                                       const std::vector<MeshView>& views = {});

// MathEval with other fields as variables: `inputs[k].field` is evaluated at the point first and
// its value is the variable `inputs[k].name` (F1, F2, ... in Gmsh's files) of the expression.
// The expression syntax is that of make_math_eval_field (sizing.h).
struct NamedField {
  std::string name;
  std::unique_ptr<Field> field;
};
std::unique_ptr<Field> make_math_eval_field(const std::string& expression, std::vector<NamedField> inputs,
                                            int id = 0, SourceLocation where = {});

// The ids n of the F<n> variables an expression uses, ascending, each once (Gmsh's rule: an F
// that does not continue a name, followed by digits that do not run into a name).
std::vector<int> field_variables(const std::string& expression);

// ---------------------------------------------------------------------------------------------
// The fields as C++ values (what make_gmsh_field builds from the options)

// Distance to the points and samples (kd-tree nearest neighbour). Throws InvalidSizeField when
// there is no point at all.
std::unique_ptr<Field> make_distance_field(std::vector<Vec2> points, std::string description);
// The samples Gmsh 4.8's Distance field takes on a curve: u = i / (n - 1), i = 1 .. n - 2 (the
// end points are not included; list them in PointsList).
std::vector<Vec2> distance_samples(const Curve& curve, int n);

struct ThresholdOptions {
  double size_min = 0.1;          // SizeMin (LcMin): the size where the input is <= dist_min
  double size_max = 1.0;          // SizeMax (LcMax): the size where the input is >= dist_max
  double dist_min = 1.0;          // DistMin
  double dist_max = 10.0;         // DistMax (>= dist_min; equal: a step at dist_min)
  bool sigmoid = false;           // Sigmoid: s = 1 / (1 + exp(6 - 12 r)) instead of r
  bool stop_at_dist_max = false;  // StopAtDistMax: kMaxSize where the input is >= dist_max
};
std::unique_ptr<Field> make_threshold_field(std::unique_ptr<Field> input, const ThresholdOptions& options,
                                            std::string description);

struct BoxOptions {
  double v_in = 0.0, v_out = 0.0;      // VIn, VOut
  double x_min = 0.0, x_max = 0.0;     // XMin, XMax
  double y_min = 0.0, y_max = 0.0;     // YMin, YMax
  double z_min = 0.0, z_max = 0.0;     // ZMin, ZMax (the plane is z = 0)
  double thickness = 0.0;              // Thickness: linear from VIn to VOut over this distance
};
std::unique_ptr<Field> make_box_field(const BoxOptions& options, std::string description);

struct BallOptions {
  double v_in = 0.0, v_out = 0.0;  // VIn, VOut
  Vec2 centre;                     // XCenter, YCenter
  double z_centre = 0.0;           // ZCenter
  double radius = 0.0;             // Radius: VIn where the distance is < radius
  double thickness = 0.0;          // Thickness: linear from VIn to VOut over this distance
};
std::unique_ptr<Field> make_ball_field(const BallOptions& options, std::string description);

// Min / Max of the fields' values (at least one field).
std::unique_ptr<Field> make_min_field(std::vector<std::unique_ptr<Field>> fields, std::string description);
std::unique_ptr<Field> make_max_field(std::vector<std::unique_ptr<Field>> fields, std::string description);

// ---------------------------------------------------------------------------------------------
// Background meshes (--size-from FILE.msh, PostView)

// Every $NodeData block of a Gmsh mesh file (MSH 4.1 and 2.2, ASCII or binary) as a view on the
// file's triangles (3- and 6-node triangles, 4- and 9-node quadrangles split in two; other
// elements ignored). Node data must be scalar (one component). Throws IoError when the file
// cannot be read and ParseError (FILE:LINE) for a malformed or unsupported file: no triangles,
// z not 0, an unknown node tag, a node without a value, an edge in more than two triangles.
std::vector<MeshView> read_mesh_views(const std::string& path);

// The size from a mesh file: the view named "size", else the first one, interpolated linearly
// (make_mesh_field). Values must be positive and finite (ParseError naming the node otherwise).
std::unique_ptr<Field> read_size_mesh(const std::string& path);

// The view as a field (linear interpolation; outside the mesh, the nearest triangle's value).
std::unique_ptr<Field> make_view_field(const MeshView& view, std::string description);

// ---------------------------------------------------------------------------------------------
// Gradation control (--gradation G)

struct GradationOptions {
  double cell_fraction = 0.5;          // quadtree leaves are at most this fraction of rho
  double violation_fraction = 0.125;   // ... and of this fraction where the samples break the bound
  std::size_t max_nodes = 2'000'000;   // refinement stops (level by level) at a third of this many
                                       // samples, leaving room for balancing and the leaves' centres
  int max_depth = 22;                  // quadtree levels below the root square
};

struct GradationStats {
  std::size_t leaves = 0, nodes = 0;  // quadtree leaves and sample points
  std::size_t corrected = 0;          // samples whose size was lowered
  int depth = 0;                      // deepest leaf level
  bool budget_reached = false;        // refinement stopped by max_nodes
};

// A field h with |grad h| <= G (up to the sampling: see docs/sizing.md) and h <= rho everywhere,
// equal to rho wherever rho already satisfies the bound around the point. `rho` is sampled on a
// quadtree over `domain` (made square) with leaves of about cell_fraction * rho; where it is
// not a positive finite number it sets no size. G must be positive and finite. The input is
// cloned: the result owns everything it needs.
std::unique_ptr<Field> graded_field(const Field& rho, const BBox& domain, double gradation,
                                    const GradationOptions& options = {}, GradationStats* stats = nullptr);

// A size known at a point only (a curvature size on a curve): a source of cones for the
// gradation, like a sample of rho.
struct SizeSample {
  Vec2 at;
  double size = 0.0;  // positive and finite, else ignored
};
// The same with extra sources: h = min(rho, min over all samples and sources y of h(y) + G |x - y|)
// (up to the sampling). A source takes part in the correction through the quadtree leaf that
// holds it; sources outside the domain box are ignored.
std::unique_ptr<Field> graded_field(const Field& rho, const std::vector<SizeSample>& sources, const BBox& domain,
                                    double gradation, const GradationOptions& options = {},
                                    GradationStats* stats = nullptr);

// ---------------------------------------------------------------------------------------------
// Curvature sizes (Mesh.MeshSizeFromCurvature = N)

// 2 pi R(u) / n with R = |P'|^3 / |P' x P''| the radius of curvature at parameter u; +infinity
// where the curve is straight (P' x P'' = 0) or when n <= 0.
double curvature_size(const Curve& curve, double u, int n);

}  // namespace frontmesh
