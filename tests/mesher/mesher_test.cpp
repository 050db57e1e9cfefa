// End-to-end meshing: every mesh the tests make goes through the validity checker.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "frontmesh/boundary.h"
#include "frontmesh/delaunay.h"
#include "frontmesh/front.h"
#include "frontmesh/geo.h"
#include "frontmesh/io.h"
#include "frontmesh/mesher.h"
#include "frontmesh/quality.h"
#include "support/mesh_checker.h"
#include "support/paths.h"

namespace frontmesh {
namespace {

using testing::check_mesh;
using testing::CheckOptions;

Model model_of(const std::string& text) { return read_geo_string(text, "test.geo").model; }

std::string msh_text(const Mesh& mesh) {
  std::ostringstream out;
  write_msh41(mesh, out);
  return out.str();
}

// Runs stages 1-3 on every surface and checks the constrained Delaunay property before smoothing.
void expect_delaunay_before_smoothing(const Model& model, Strategy strategy = Strategy::heap) {
  SizeField size = SizeField::from_model(model);
  BoundaryMesh boundary = discretize_boundary(model, size);
  for (const PlaneSurface& s : model.surfaces()) {
    SurfaceBoundary sb = surface_boundary(model, boundary, s.id);
    std::vector<Vec2> points = boundary.nodes;
    FrontOptions options;
    options.strategy = strategy;
    InteriorPoints interior = place_interior_points(points, sb.loops, size, options);
    points.insert(points.end(), interior.points.begin(), interior.points.end());
    std::vector<Triangle> triangles = triangulate_frontal(points, sb.loops);
    CheckOptions check;
    check.delaunay = true;
    EXPECT_EQ(testing::check_triangulation(points, triangles, sb.loops, check), "") << "surface " << s.id;
  }
}

const char* kSquare = R"(
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
)";

TEST(Mesher, UnitSquareUniformSize) {
  Model model = model_of(kSquare);
  MeshResult r = mesh(model);
  EXPECT_EQ(check_mesh(r.mesh, model), "");
  QualitySummary q = measure_quality(r.mesh, &r.size);
  // About area / (sqrt(3)/4 h^2) = 231 triangles.
  EXPECT_GT(q.triangles, 180u);
  EXPECT_LT(q.triangles, 300u);
  EXPECT_GT(q.alpha_min, 0.8);
  EXPECT_GT(q.alpha_mean, 0.97);
  EXPECT_GT(q.conformity_in_range, 0.97);
  expect_delaunay_before_smoothing(model);
}

TEST(Mesher, SharedCasesMeetTheTargets) {
  for (const char* name : {"naca0012_f5.geo", "naca0012_f6.geo"}) {
    Model model = read_geo_file(testing::shared_case(name)).model;
    MeshResult r = mesh(model);
    EXPECT_EQ(check_mesh(r.mesh, model), "") << name;
    QualitySummary q = measure_quality(r.mesh, &r.size);
    EXPECT_GE(q.alpha_min, 0.80) << name;
    EXPECT_GE(q.beta_min, 0.75) << name;
    EXPECT_GE(q.conformity_in_range, 0.97) << name;
    EXPECT_GE(q.alpha_mean, 0.965) << name;
    expect_delaunay_before_smoothing(model);
  }
}

TEST(Mesher, EveryStrategyGivesAValidMesh) {
  Model model = read_geo_file(testing::shared_case("naca0012_f5.geo")).model;
  for (Strategy s : {Strategy::heap, Strategy::random, Strategy::fifo}) {
    Options options;
    options.strategy = s;
    MeshResult r = mesh(model, options);
    EXPECT_EQ(check_mesh(r.mesh, model), "") << strategy_name(s);
    expect_delaunay_before_smoothing(model, s);
  }
}

TEST(Mesher, SameInputSameBytes) {
  Model model = read_geo_file(testing::shared_case("naca0012_f5.geo")).model;
  for (Strategy s : {Strategy::heap, Strategy::random}) {
    Options options;
    options.strategy = s;
    options.seed = 7;
    EXPECT_EQ(msh_text(mesh(model, options).mesh), msh_text(mesh(model, options).mesh)) << strategy_name(s);
  }
  Options a, b;
  a.strategy = b.strategy = Strategy::random;
  a.seed = 1;
  b.seed = 2;
  EXPECT_NE(msh_text(mesh(model, a).mesh), msh_text(mesh(model, b).mesh)) << "the seed must matter";
}

TEST(Mesher, SquareWithHolesAndArcs) {
  Model model = model_of(R"(
lc = 0.08;
Point(1) = {0, 0, 0, lc}; Point(2) = {2, 0, 0, lc}; Point(3) = {2, 1, 0, lc}; Point(4) = {0, 1, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
// a circular hole of four arcs
Point(10) = {0.5, 0.5, 0, lc}; Point(11) = {0.7, 0.5, 0, 0.03}; Point(12) = {0.5, 0.7, 0, 0.03};
Point(13) = {0.3, 0.5, 0, 0.03}; Point(14) = {0.5, 0.3, 0, 0.03};
Circle(10) = {11, 10, 12}; Circle(11) = {12, 10, 13}; Circle(12) = {13, 10, 14}; Circle(13) = {14, 10, 11};
Curve Loop(2) = {10, 11, 12, 13};
// a triangular hole, clockwise in the file
Point(20) = {1.4, 0.3, 0, lc}; Point(21) = {1.5, 0.7, 0, lc}; Point(22) = {1.7, 0.35, 0, lc};
Line(20) = {20, 21}; Line(21) = {21, 22}; Line(22) = {22, 20};
Curve Loop(3) = {20, 21, 22};
Plane Surface(1) = {1, 2, 3};
)");
  MeshResult r = mesh(model);
  EXPECT_EQ(check_mesh(r.mesh, model), "");
  QualitySummary q = measure_quality(r.mesh, &r.size);
  EXPECT_GT(q.alpha_min, 0.6);
  expect_delaunay_before_smoothing(model);
}

const char* kTwoSurfaces = R"(
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Point(5) = {2, 0, 0, 0.2}; Point(6) = {2, 1, 0, 0.2};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {2, 5}; Line(6) = {5, 6}; Line(7) = {6, 3};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, -2};
Plane Surface(1) = {1}; Plane Surface(2) = {2};
Physical Surface("left", 1) = {1};
Physical Surface("right", 2) = {2};
)";

TEST(Mesher, TwoSurfacesShareACurveConformingly) {
  Model model = model_of(kTwoSurfaces);
  MeshResult r = mesh(model);
  EXPECT_EQ(check_mesh(r.mesh, model), "");
  // The shared curve 2 is discretized once: both surfaces use the same nodes on it, so every
  // edge of curve 2 is in exactly one triangle of each surface.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::set<int>> surfaces_of_edge;
  for (std::size_t t = 0; t < r.mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = r.mesh.triangles[t][k], b = r.mesh.triangles[t][(k + 1) % 3];
      surfaces_of_edge[{std::min(a, b), std::max(a, b)}].insert(r.mesh.triangle_surface[t]);
    }
  }
  int shared = 0;
  for (std::size_t i = 0; i < r.mesh.edges.size(); ++i) {
    if (r.mesh.edge_curve[i] != 2) continue;
    auto e = r.mesh.edges[i];
    const std::set<int> both{1, 2};
    EXPECT_EQ(surfaces_of_edge[std::make_pair(std::min(e[0], e[1]), std::max(e[0], e[1]))], both);
    ++shared;
  }
  EXPECT_EQ(shared, 10);
}

TEST(Mesher, ThinChannelSharpAngleAndHugeSize) {
  // A channel 1 x 0.01 with a size of 0.1: the front must close without interior points.
  Model channel = model_of(R"(
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 0.01, 0, 0.1}; Point(4) = {0, 0.01, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
)");
  MeshResult r = mesh(channel);
  EXPECT_EQ(check_mesh(r.mesh, channel), "");
  // A 2-degree wedge.
  Model wedge = model_of(R"(
a = 2 * Pi / 180;
Point(1) = {0, 0, 0, 0.05}; Point(2) = {1, 0, 0, 0.05}; Point(3) = {Cos(a), Sin(a), 0, 0.05};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3}; Plane Surface(1) = {1};
)");
  r = mesh(wedge);
  EXPECT_EQ(check_mesh(r.mesh, wedge), "");
  // A size 100 times the domain.
  Options huge;
  huge.size_expression = "100";
  Model square = model_of(kSquare);
  r = mesh(square, huge);
  EXPECT_EQ(check_mesh(r.mesh, square), "");
  EXPECT_EQ(r.mesh.triangles.size(), 2u);
}

TEST(Mesher, SizeVarying1000To1) {
  Model model = model_of(kSquare);
  Options options;
  options.size_expression = "0.001 + x";  // 1000:1 across the square
  MeshResult r = mesh(model, options);
  EXPECT_EQ(check_mesh(r.mesh, model), "");
  QualitySummary q = measure_quality(r.mesh, &r.size);
  EXPECT_GT(q.alpha_min, 0.5);
  EXPECT_GT(q.conformity_in_range, 0.9);
}

// A model and the --piece-triangles to mesh it with.
struct PiecesCase {
  std::string name;
  Model model;
  double piece_triangles;
};

// The quality summary reads the unique edges off the neighbour table when the mesh has one, and
// groups the edges itself otherwise: the same edges (every conformity figure the same, the mean
// to the rounding of a sum in another order), on one front, in pieces and with two surfaces.
TEST(Quality, TheSameEdgesFromTheNeighboursAsFromTheirGrouping) {
  std::vector<PiecesCase> cases = {{"naca0012_f5", read_geo_file(testing::shared_case("naca0012_f5.geo")).model, 0},
                                   {"naca0012_f5 in pieces", read_geo_file(testing::shared_case("naca0012_f5.geo")).model, 200},
                                   {"two surfaces", model_of(kTwoSurfaces), 0}};
  for (const PiecesCase& c : cases) {
    Options options;
    options.piece_triangles = c.piece_triangles;
    MeshResult r = mesh(c.model, options);
    ASSERT_EQ(r.mesh.neighbours.size(), r.mesh.triangles.size()) << c.name;
    Mesh without = r.mesh;
    without.neighbours.clear();
    for (int threads : {1, 2}) {
      QualitySummary a = measure_quality(r.mesh, &r.size, threads), b = measure_quality(without, &r.size, threads);
      EXPECT_EQ(a.edges, b.edges) << c.name;
      EXPECT_GT(a.edges, r.mesh.triangles.size()) << c.name;
      EXPECT_EQ(a.conformity_in_range, b.conformity_in_range) << c.name;
      EXPECT_EQ(a.conformity_min, b.conformity_min) << c.name;
      EXPECT_EQ(a.conformity_max, b.conformity_max) << c.name;
      EXPECT_NEAR(a.conformity_mean, b.conformity_mean, 1e-12) << c.name;
      EXPECT_EQ(a.alpha_min, b.alpha_min) << c.name;
      EXPECT_EQ(a.alpha_mean, b.alpha_mean) << c.name;
    }
  }
}

TEST(Mesher, BoundaryOnlyStopsAfterStageOne) {
  Model model = read_geo_file(testing::shared_case("naca0012_f5.geo")).model;
  Options options;
  options.boundary_only = true;
  MeshResult r = mesh(model, options);
  EXPECT_TRUE(r.mesh.triangles.empty());
  EXPECT_EQ(r.mesh.edges.size(), r.mesh.points.size());  // closed loops: as many segments as nodes
}

// The mesher reads each surface's neighbours off its half-edges and pairs only the edges the
// surfaces share: the same neighbours as Mesh::compute_neighbours on the triangles, with and
// without smoothing (without, there are no half-edges and compute_neighbours runs).
TEST(Mesher, NeighboursAreThoseOfTheTriangles) {
  const std::vector<Model> models = {model_of(kTwoSurfaces),
                                     read_geo_file(testing::source_path("examples/three_surfaces.geo")).model,
                                     read_geo_file(testing::shared_case("naca0012_f5.geo")).model};
  for (std::size_t m = 0; m < models.size(); ++m) {
    for (int sweeps : {-1, 0}) {
      Options options;
      options.smooth = sweeps;
      MeshResult r = mesh(models[m], options);
      Mesh recomputed = r.mesh;
      recomputed.neighbours.clear();
      recomputed.compute_neighbours();
      ASSERT_EQ(r.mesh.neighbours.size(), r.mesh.triangles.size());
      EXPECT_EQ(r.mesh.neighbours, recomputed.neighbours) << "model " << m << ", smooth " << sweeps;
      // Across a shared curve the neighbour is in the other surface.
      std::size_t across = 0;
      for (std::size_t t = 0; t < r.mesh.triangles.size(); ++t) {
        for (std::uint32_t n : r.mesh.neighbours[t]) {
          if (n != kNone && r.mesh.triangle_surface[n] != r.mesh.triangle_surface[t]) ++across;
        }
      }
      if (m < 2) {
        EXPECT_GT(across, 0u) << "model " << m;
      } else {
        EXPECT_EQ(across, 0u);
      }
    }
  }
}

}  // namespace
}  // namespace frontmesh

namespace frontmesh {
namespace {

// Surfaces are meshed on --threads workers; the mesh must not depend on how many.
TEST(MesherThreads, SameBytesWhateverTheThreadCount) {
  Model model = read_geo_file(testing::source_path("examples/three_surfaces.geo")).model;
  Options one;
  one.threads = 1;
  MeshResult reference = mesh(model, one);
  EXPECT_EQ(check_mesh(reference.mesh, model), "");
  std::set<int> surfaces(reference.mesh.triangle_surface.begin(), reference.mesh.triangle_surface.end());
  EXPECT_EQ(surfaces, (std::set<int>{1, 2, 3}));
  std::string expected = msh_text(reference.mesh);
  for (int threads : {2, 3, 8, 0}) {
    Options options;
    options.threads = threads;
    EXPECT_EQ(msh_text(mesh(model, options).mesh), expected) << threads << " threads";
  }
}

// An error in a worker reaches the caller as the same exception type, not a crash.
TEST(MesherThreads, AWorkersErrorIsRethrown) {
  Model model = read_geo_file(testing::source_path("examples/three_surfaces.geo")).model;
  Options options;
  options.threads = 3;
  options.size_factor = 0.02;  // about 12 million triangles: the time limit stops it first
  options.max_elements = 1e9;
  options.time_limit = 0.3;
  EXPECT_THROW(mesh(model, options), TimeLimitExceeded);
}

// measure_quality splits the triangles and the edges into fixed chunks: the same figures, bit for
// bit, on any number of threads. A jittered grid of 180,000 triangles spans several chunks.
TEST(QualityThreads, SameSummaryWhateverTheThreadCount) {
  Model model = model_of(kSquare);
  SizeOverrides overrides;
  overrides.expression = "0.002 + 0.01 * x * y";
  SizeField size = SizeField::from_model(model, overrides);
  const std::uint32_t n = 300;
  Mesh grid;
  for (std::uint32_t j = 0; j <= n; ++j) {
    for (std::uint32_t i = 0; i <= n; ++i) {
      double jitter = 0.3 * std::sin(12.9898 * i + 78.233 * j);  // deterministic, in (-0.3, 0.3)
      grid.points.push_back(Vec2{(i + jitter) / n, (j - jitter) / n});
    }
  }
  for (std::uint32_t j = 0; j < n; ++j) {
    for (std::uint32_t i = 0; i < n; ++i) {
      std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      grid.triangles.push_back({a, b, d});
      grid.triangles.push_back({a, d, c});
    }
  }
  QualitySummary one = measure_quality(grid, &size, 1);
  EXPECT_EQ(one.triangles, 2u * n * n);
  EXPECT_EQ(one.edges, 2u * n * (n + 1) + n * n);
  EXPECT_TRUE(one.has_conformity);
  std::size_t histogram = 0;
  for (std::size_t k : one.alpha_histogram) histogram += k;
  EXPECT_EQ(histogram, one.triangles);
  EXPECT_GT(one.alpha_min, 0.0);
  EXPECT_LT(one.alpha_min, one.alpha_mean);
  EXPECT_LT(one.conformity_min, one.conformity_max);
  for (int threads : {2, 3, 8, 0}) {
    QualitySummary q = measure_quality(grid, &size, threads);
    EXPECT_EQ(q.edges, one.edges) << threads;
    EXPECT_EQ(q.alpha_min, one.alpha_min) << threads;
    EXPECT_EQ(q.alpha_mean, one.alpha_mean) << threads;
    EXPECT_EQ(q.beta_min, one.beta_min) << threads;
    EXPECT_EQ(q.beta_mean, one.beta_mean) << threads;
    EXPECT_EQ(q.angle_min, one.angle_min) << threads;
    EXPECT_EQ(q.angle_max, one.angle_max) << threads;
    EXPECT_EQ(q.alpha_histogram, one.alpha_histogram) << threads;
    EXPECT_EQ(q.beta_histogram, one.beta_histogram) << threads;
    EXPECT_EQ(q.conformity_in_range, one.conformity_in_range) << threads;
    EXPECT_EQ(q.conformity_mean, one.conformity_mean) << threads;
    EXPECT_EQ(q.conformity_min, one.conformity_min) << threads;
    EXPECT_EQ(q.conformity_max, one.conformity_max) << threads;
  }
}

// The summary's smallest and largest angles are those of triangle_angles over every triangle, bit
// for bit (measure_quality passes over the triangles that cannot change them), on meshes whose
// largest angle is below 91 degrees (all measured), just above 90, and far above, with
// degenerate triangles.
TEST(QualitySummary, AnglesAreTheExtremesOfEveryTriangle) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto expect_extremes = [](const Mesh& mesh, const char* what) {
    double smallest = INFINITY, largest = 0.0;
    for (const Triangle& t : mesh.triangles) {
      std::array<double, 2> a = triangle_angles(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
      smallest = std::min(smallest, a[0]);
      largest = std::max(largest, a[1]);
    }
    QualitySummary q = measure_quality(mesh, nullptr, 1);
    EXPECT_EQ(q.angle_min, smallest) << what;
    EXPECT_EQ(q.angle_max, largest) << what;
  };
  for (double jitter : {0.0, 0.002, 0.05, 0.3}) {
    // A grid of right triangles (largest angle 90 when not jittered), its points moved by up to
    // `jitter` of a cell.
    Mesh grid;
    const std::uint32_t n = 120;
    for (std::uint32_t j = 0; j <= n; ++j) {
      for (std::uint32_t i = 0; i <= n; ++i) {
        grid.points.push_back(Vec2{(i + jitter * (unit(random) - 0.5)) / n, (j + jitter * (unit(random) - 0.5)) / n});
      }
    }
    for (std::uint32_t j = 0; j < n; ++j) {
      for (std::uint32_t i = 0; i < n; ++i) {
        std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
        grid.triangles.push_back({a, b, d});
        grid.triangles.push_back({a, d, c});
      }
    }
    expect_extremes(grid, "grid");
  }
  // Random triangles of every shape, some with two corners nearly or exactly on each other, or
  // collinear.
  Mesh soup;
  for (std::uint32_t t = 0; t < 30000; ++t) {
    Vec2 a{unit(random), unit(random)}, b{unit(random), unit(random)}, c{unit(random), unit(random)};
    if (t % 97 == 0) c = a + 0.5 * (b - a);
    if (t % 89 == 0) b = a + Vec2{1e-12 * unit(random), 1e-12 * unit(random)};
    if (t % 83 == 0) c = a;
    std::uint32_t first = static_cast<std::uint32_t>(soup.points.size());
    soup.points.insert(soup.points.end(), {a, b, c});
    soup.triangles.push_back({first, first + 1, first + 2});
    // From here on, mostly well-shaped triangles: the extremes found first must hold.
    if (t > 1000) {
      double h = 0.01 * unit(random) + 0.001;
      soup.points.insert(soup.points.end(), {a, a + Vec2{h, 0.1 * h}, a + Vec2{0.4 * h, 0.9 * h}});
      soup.triangles.push_back({first + 3, first + 4, first + 5});
    }
  }
  expect_extremes(soup, "random triangles");
}

}  // namespace
}  // namespace frontmesh

namespace frontmesh {
namespace {

struct StageTwo {
  std::vector<Vec2> points;  // boundary then interior
  InteriorPoints interior;
  SizeField size;
};

StageTwo stage_two(const Model& model, FrontOptions options) {
  SizeField size = SizeField::from_model(model);
  BoundaryMesh boundary = discretize_boundary(model, size);
  SurfaceBoundary sb = surface_boundary(model, boundary, model.surfaces().front().id);
  StageTwo r{boundary.nodes, place_interior_points(boundary.nodes, sb.loops, size, options), size};
  r.points.insert(r.points.end(), r.interior.points.begin(), r.interior.points.end());
  return r;
}

// The smallest distance between two points, relative to rho at their midpoint.
double closest_relative(const StageTwo& s) {
  double closest = INFINITY;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    for (std::size_t j = i + 1; j < s.points.size(); ++j) {
      Vec2 p = s.points[i], q = s.points[j];
      if (std::fabs(p.x - q.x) > 0.2 || std::fabs(p.y - q.y) > 0.2) continue;  // rho <= 0.2 here
      closest = std::min(closest, distance(p, q) / s.size(0.5 * (p + q)));
    }
  }
  return closest;
}

// Stage 2 in pieces: the pieces' fronts and the seams' give the same points on any number of
// threads, the seams are closed (no segment given up) and no point comes closer to another across
// a seam than the fronts allow anywhere else.
TEST(FrontPieces, SamePointsWhateverTheThreadsAndClosedSeams) {
  Model model = read_geo_file(testing::shared_case("naca0012_f5.geo")).model;
  FrontOptions one;
  one.piece_triangles = 0;
  StageTwo single = stage_two(model, one);
  EXPECT_EQ(single.interior.stats.pieces, 1);
  EXPECT_EQ(single.interior.stats.left_to_seams, 0u);
  FrontOptions pieces;
  pieces.piece_triangles = 200;  // the case has about 930 triangles: four pieces
  pieces.threads = 1;
  StageTwo reference = stage_two(model, pieces);
  EXPECT_EQ(reference.interior.stats.pieces, 4);
  EXPECT_GT(reference.interior.stats.left_to_seams, 0u);
  EXPECT_GT(reference.interior.stats.seam_points, 0u);
  EXPECT_LT(reference.interior.stats.seam_steps, reference.interior.stats.steps / 2);
  EXPECT_EQ(reference.interior.stats.set_aside, 0u);
  // About as many points as one front places.
  EXPECT_NEAR(static_cast<double>(reference.interior.points.size()), static_cast<double>(single.interior.points.size()),
              0.05 * static_cast<double>(single.interior.points.size()));
  EXPECT_GE(closest_relative(reference), 0.6 * closest_relative(single));
  for (int threads : {2, 3, 0}) {
    pieces.threads = threads;
    StageTwo again = stage_two(model, pieces);
    EXPECT_EQ(again.interior.points, reference.interior.points) << threads << " threads";
  }
}

// The three triangulators give the same mesh, byte for byte, on the shared cases (points in
// general position: one constrained Delaunay triangulation), with one front and in pieces, also
// without smoothing; the default is the front's own triangles.
TEST(Triangulators, SameMeshFromEach) {
  EXPECT_EQ(Options{}.triangulator, Triangulator::front);
  for (const char* name : {"naca0012_f5.geo", "naca0012_f6.geo"}) {
    Model model = read_geo_file(testing::shared_case(name)).model;
    for (double piece_triangles : {0.0, 200.0}) {
      for (int smooth : {-1, 0}) {
        Options options;
        options.piece_triangles = piece_triangles;
        options.smooth = smooth;
        options.threads = 2;
        const std::string front = msh_text(mesh(model, options).mesh);
        for (Triangulator other : {Triangulator::incremental, Triangulator::frontal}) {
          options.triangulator = other;
          EXPECT_EQ(msh_text(mesh(model, options).mesh), front)
              << name << ", " << triangulator_name(other) << ", piece_triangles " << piece_triangles << ", smooth "
              << smooth;
        }
      }
    }
  }
}

// Below twice piece_triangles there is one front: the same mesh as with pieces switched off.
TEST(FrontPieces, SmallDomainsKeepOneFront) {
  Model model = read_geo_file(testing::shared_case("naca0012_f5.geo")).model;
  Options off;
  off.piece_triangles = 0;
  MeshResult r = mesh(model);
  EXPECT_EQ(r.stats.front_pieces, 1);
  EXPECT_EQ(msh_text(r.mesh), msh_text(mesh(model, off).mesh));
}

// The pieces' meshes are valid, as good as one front's, and the same bytes on any number of
// threads; also where the pieces are narrower than the elements (everything is left to the seams).
TEST(FrontPieces, ValidMeshesAsGoodAsOneFront) {
  std::vector<PiecesCase> cases = {
      {"naca0012_f5", read_geo_file(testing::shared_case("naca0012_f5.geo")).model, 200},
      {"naca0012_f6", read_geo_file(testing::shared_case("naca0012_f6.geo")).model, 300},
      {"square, pieces narrower than the elements", model_of(kSquare), 10}};
  for (const PiecesCase& c : cases) {
    Options one;
    one.piece_triangles = 0;
    QualitySummary single = measure_quality(mesh(c.model, one).mesh, nullptr);
    Options options;
    options.piece_triangles = c.piece_triangles;
    options.threads = 1;
    MeshResult r = mesh(c.model, options);
    EXPECT_GE(r.stats.front_pieces, 4) << c.name;
    EXPECT_EQ(check_mesh(r.mesh, c.model), "") << c.name;
    QualitySummary q = measure_quality(r.mesh, &r.size);
    EXPECT_GE(q.alpha_min, 0.80) << c.name;
    EXPECT_GE(q.alpha_mean, single.alpha_mean - 0.005) << c.name;
    EXPECT_GE(q.conformity_in_range, 0.97) << c.name;
    std::string expected = msh_text(r.mesh);
    for (int threads : {2, 0}) {
      options.threads = threads;
      EXPECT_EQ(msh_text(mesh(c.model, options).mesh), expected) << c.name << ", " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace frontmesh
