// Property test on random domains: every model of tests/support/random_models.h is accepted by
// validate(), meshes without an exception, and passes the full validity checker; the same seed
// gives the same bytes of MSH 4.1.
//
// FRONTMESH_PROPERTY_COUNT (default 300) models, seeds FRONTMESH_PROPERTY_FIRST_SEED (default 1)
// onwards, split over kShards test cases so that ctest -j runs them side by side. A failure
// prints the seed, what was drawn and the model as .geo text: save it and run
// `frontmesh model.geo <the printed options>` to reproduce. Failing seeds go into
// kRegressionSeeds, which run every time.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>

#include "frontmesh/geo.h"
#include "frontmesh/io.h"
#include "frontmesh/mesher.h"
#include "support/mesh_checker.h"
#include "support/random_models.h"

namespace frontmesh {
namespace {

using testing::check_mesh;
using testing::random_model;
using testing::RandomModel;
using testing::RandomModelOptions;

constexpr int kShards = 8;

// Seeds that once failed; they run in every build. 99 ... 4856: the generator's sampled
// simplicity check missed a crossing of two neighbouring curves near their shared corner, which
// validate() found (the generator now redraws what validate() rejects).
constexpr std::uint64_t kRegressionSeeds[] = {1,    2,    3,    99,   374,  379,  1605, 1937,
                                              2286, 2443, 2551, 2896, 3333, 3455, 3590, 4856};

// Valid models mesh() fails on: the outer loop is one periodic BSpline and the sizes are point
// sizes, which a curve without end points does not receive, so the loop gets three chords that
// cut through the domain and cross the holes ("the boundary edge ... crosses the boundary
// edge ..." or "the region on the left of the loops is unbounded"). Found by the first run of
// 10,000 seeds; reported to the lead (docs/robustness.md, findings).
constexpr std::uint64_t kPeriodicOuterLoopSeeds[] = {522, 634, 2546, 3162, 3602};

std::uint64_t environment_number(const char* name, std::uint64_t fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  return std::strtoull(text, nullptr, 10);
}

std::uint64_t property_count() { return environment_number("FRONTMESH_PROPERTY_COUNT", 300); }
std::uint64_t first_seed() { return environment_number("FRONTMESH_PROPERTY_FIRST_SEED", 1); }

std::string msh_bytes(const Mesh& mesh) {
  std::ostringstream out;
  write_msh41(mesh, out);
  return out.str();
}

Options bounded(Options options) {
  options.max_elements = 20000;  // the generator aims at a few hundred
  options.time_limit = 60;       // a hang becomes a failure instead of a stuck test
  return options;
}

// "" when the model meshes into a valid mesh, else what went wrong (with the reproducer).
std::string mesh_problem(const RandomModel& m, std::string* bytes = nullptr) {
  static const bool trace = std::getenv("FRONTMESH_PROPERTY_TRACE") != nullptr;
  if (trace) std::fprintf(stderr, "%s\n", m.description.c_str());
  auto report = [&m](const std::string& what) {
    return what + "\n" + m.description + "\n--- model.geo ---\n" + m.geo + "--- frontmesh model.geo " +
           testing::options_to_arguments(m.options) + " ---";
  };
  try {
    validate(m.model);
  } catch (const InputError& e) {
    return report(std::string("validate() rejects a generated model: ") + e.what());
  }
  try {
    MeshResult r = mesh(m.model, bounded(m.options));
    if (r.mesh.triangles.empty()) return report("no triangles");
    std::string problem = check_mesh(r.mesh, m.model);
    if (!problem.empty()) return report("invalid mesh: " + problem);
    if (bytes) *bytes = msh_bytes(r.mesh);
  } catch (const std::exception& e) {
    return report(std::string("mesh() threw: ") + e.what());
  }
  return {};
}

class RandomDomains : public ::testing::TestWithParam<int> {};

TEST_P(RandomDomains, MeshAndCheck) {
  const int shard = GetParam();
  const std::uint64_t count = property_count(), first = first_seed();
  int failures = 0;
  for (std::uint64_t i = static_cast<std::uint64_t>(shard); i < count; i += kShards) {
    const std::uint64_t seed = first + i;
    const RandomModel m = random_model(seed);
    std::string bytes;
    const std::string problem = mesh_problem(m, i % 10 == 0 ? &bytes : nullptr);
    EXPECT_EQ(problem, "") << "seed " << seed;
    if (!problem.empty() && ++failures >= 5) {
      FAIL() << "stopping this shard after 5 failures";
    }
    if (problem.empty() && i % 10 == 0) {
      // Determinism: the generator and the mesher give the same bytes from the same seed.
      const RandomModel again = random_model(seed);
      EXPECT_EQ(again.geo, m.geo) << "seed " << seed;
      std::string second;
      EXPECT_EQ(mesh_problem(again, &second), "");
      EXPECT_TRUE(second == bytes) << "seed " << seed << ": two runs gave different MSH bytes\n" << m.description;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shards, RandomDomains, ::testing::Range(0, kShards));

TEST(RandomDomainsRegression, SeedsThatOnceFailed) {
  for (std::uint64_t seed : kRegressionSeeds) {
    EXPECT_EQ(mesh_problem(random_model(seed)), "") << "seed " << seed;
  }
}

// The generator reaches every shape, hole and size kind it claims to (over the first 300
// seeds), and the scaled and shifted variants.
TEST(RandomModels, GeneratorReachesEveryKind) {
  std::set<std::string> seen;
  const char* kinds[] = {"circle of", "periodic bspline of", "star polygon", "untangled polygon", "arc",
                         "bspline", "spline", "no holes", "[circle of", "[polygon of", "[periodic bspline",
                         "size constant", "size linear", "size gradient 10:1", "size gradient 100:1",
                         "size radial", "size step", "size wave", "size point sizes", "--strategy random",
                         "--strategy fifo", "--triangulator frontal", "--smooth 0", "--piece-triangles", "scale 1e-06",
                         "scale 1e+06", "scale 9.53674e-07", "scale 0.001", "scale 1000"};
  int shifted = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const RandomModel m = random_model(seed);
    for (const char* kind : kinds) {
      if (m.description.find(kind) != std::string::npos) seen.insert(kind);
    }
    shifted += m.description.find("offset (0, 0)") == std::string::npos ? 1 : 0;
  }
  for (const char* kind : kinds) EXPECT_TRUE(seen.count(kind)) << kind;
  EXPECT_GT(shifted, 5);
}

// The .geo text is a faithful reproducer: read back, it meshes to the same bytes.
TEST(RandomModels, GeoTextReproducesTheModel) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const RandomModel m = random_model(seed);
    const Model read = read_geo_string(m.geo, "random.geo").model;
    ASSERT_EQ(read.points().size(), m.model.points().size()) << m.geo;
    for (std::size_t i = 0; i < read.points().size(); ++i) {
      EXPECT_EQ(read.points()[i].xy, m.model.points()[i].xy) << "seed " << seed << " point " << i + 1;
      EXPECT_EQ(read.points()[i].lc, m.model.points()[i].lc) << "seed " << seed << " point " << i + 1;
    }
    std::string direct, reread;
    ASSERT_EQ(mesh_problem(m, &direct), "");
    RandomModel copy = m;
    copy.model = read;
    ASSERT_EQ(mesh_problem(copy, &reread), "");
    EXPECT_TRUE(direct == reread) << "seed " << seed;
  }
}

// A periodic outer loop whose only sizes are point sizes (finding F2): its size is the smallest
// lc of its control points.
TEST(RandomDomainsFindings, PeriodicOuterLoopWithPointSizes) {
  RandomModelOptions options;
  for (std::uint64_t seed : kPeriodicOuterLoopSeeds) {
    EXPECT_EQ(mesh_problem(random_model(seed, options)), "") << "seed " << seed;
  }
}

// Coarse sizes on curved boundaries: with a size much larger than the gap between a curved
// boundary and a hole, the first chords of the boundary discretization cross the other loop;
// the boundary stage splits such curves until no two segments meet (robustness finding F2).
TEST(RandomDomainsFindings, CoarseSizesOnCurvedBoundaries) {
  RandomModelOptions coarse;
  coarse.coarse_safe = false;
  coarse.target_min = 10;
  coarse.target_max = 60;
  int failures = 0;
  for (std::uint64_t seed = 1; seed <= 300 && failures < 5; ++seed) {
    const std::string problem = mesh_problem(random_model(seed, coarse));
    EXPECT_EQ(problem, "") << "seed " << seed;
    failures += problem.empty() ? 0 : 1;
  }
}

}  // namespace
}  // namespace frontmesh
