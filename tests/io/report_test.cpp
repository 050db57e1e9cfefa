// The JSON report: key order, counts against the mesh, quality against measure_quality, the
// input hash, and atomic writing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <map>
#include <set>

#include "frontmesh/quality.h"
#include "io_test_util.h"

namespace frontmesh {
namespace {

using Json = nlohmann::ordered_json;

std::vector<std::string> keys(const Json& object) {
  std::vector<std::string> out;
  for (auto it = object.begin(); it != object.end(); ++it) out.push_back(it.key());
  return out;
}

TEST(Report, KeysAndValuesOfTheNacaMesh) {
  const MeshResult& result = io_test::naca_result(true);
  Options options;
  options.smooth = 3;
  options.size_expression = "0.1";
  const std::string input = testing::shared_case("naca0012_f5.geo");
  Json r = Json::parse(report_json(ReportInput(result, options, input, "9.9.9")));

  EXPECT_EQ(keys(r), (std::vector<std::string>{"report_format", "frontmesh_version", "input",
                                               "options", "counts", "quality", "size_conformity",
                                               "timings_seconds", "peak_rss_bytes"}));
  EXPECT_EQ(r["frontmesh_version"], "9.9.9");
  EXPECT_EQ(r["input"]["path"], input);
  EXPECT_EQ(r["input"]["sha256"], sha256_file(input));
  EXPECT_EQ(r["options"]["strategy"], "heap");
  EXPECT_EQ(r["options"]["smooth"], 3);
  EXPECT_EQ(r["options"]["size_expression"], "0.1");
  EXPECT_EQ(r["options"]["smoothing_sweeps"], result.stats.smoothing_sweeps);
  EXPECT_TRUE(r["options"]["size_from"].is_null());
  EXPECT_EQ(r["options"]["gradation"], result.size.gradation());
  EXPECT_EQ(r["options"]["threads"], 0);
  EXPECT_EQ(r["options"]["piece_triangles"], options.piece_triangles);

  const Mesh& mesh = result.mesh;
  const Json& c = r["counts"];
  EXPECT_EQ(c["nodes"], mesh.points.size());
  EXPECT_EQ(c["triangles"], mesh.triangles.size());
  EXPECT_EQ(c["boundary_edges"], mesh.edges.size());
  EXPECT_EQ(c["front_pieces"], result.stats.front_pieces);
  ASSERT_EQ(c["surfaces"].size(), 1u);
  EXPECT_EQ(c["surfaces"][0]["triangles"], mesh.triangles.size());
  EXPECT_EQ(c["surfaces"][0]["nodes"], mesh.points.size());
  ASSERT_EQ(c["curves"].size(), 6u);
  std::size_t edges = 0;
  for (const Json& curve : c["curves"]) edges += curve["edges"].get<std::size_t>();
  EXPECT_EQ(edges, mesh.edges.size());

  QualitySummary q = measure_quality(mesh, &result.size);
  EXPECT_EQ(r["quality"]["alpha"]["min"], q.alpha_min);
  EXPECT_EQ(r["quality"]["beta"]["mean"], q.beta_mean);
  EXPECT_EQ(r["quality"]["angle_degrees"]["min"], q.angle_min);
  EXPECT_EQ(c["surfaces"][0]["alpha_min"], q.alpha_min);
  std::size_t in_histogram = 0;
  ASSERT_EQ(r["quality"]["alpha"]["histogram"].size(), static_cast<std::size_t>(kHistogramBins));
  for (const Json& bin : r["quality"]["alpha"]["histogram"]) in_histogram += bin.get<std::size_t>();
  EXPECT_EQ(in_histogram, mesh.triangles.size());
  EXPECT_EQ(r["size_conformity"]["fraction_in_range"], q.conformity_in_range);
  EXPECT_EQ(r["size_conformity"]["max"], q.conformity_max);
  EXPECT_EQ(r["timings_seconds"]["total"], result.stats.seconds_total);
  EXPECT_GT(r["peak_rss_bytes"].get<std::uint64_t>(), 0u);
}

// A mesh whose surfaces come in interleaved runs (1, 2, 1): each surface's nodes are counted once,
// and a node shared by two surfaces once for each.
TEST(Report, NodesPerSurfaceWithInterleavedRuns) {
  MeshResult result = io_test::naca_result(false);
  Mesh& mesh = result.mesh;
  const std::size_t n = mesh.triangles.size();
  for (std::size_t t = n / 3; t < 2 * n / 3; ++t) mesh.triangle_surface[t] = 2;
  std::map<int, std::set<std::uint32_t>> nodes;
  std::map<int, std::size_t> triangles;
  for (std::size_t t = 0; t < n; ++t) {
    ++triangles[mesh.triangle_surface[t]];
    for (std::uint32_t v : mesh.triangles[t]) nodes[mesh.triangle_surface[t]].insert(v);
  }
  ASSERT_EQ(nodes.size(), 2u);
  std::size_t shared = 0;
  for (std::uint32_t v : nodes[2]) shared += nodes[1].count(v);
  ASSERT_GT(shared, 0u);
  Json r = Json::parse(report_json(ReportInput(result, Options{})));
  const Json& surfaces = r["counts"]["surfaces"];
  ASSERT_EQ(surfaces.size(), 2u);
  for (const Json& surface : surfaces) {
    int id = surface["id"].get<int>();
    EXPECT_EQ(surface["nodes"], nodes[id].size()) << "surface " << id;
    EXPECT_EQ(surface["triangles"], triangles[id]) << "surface " << id;
  }
}

TEST(Report, WithoutAnInputFileTheHashIsNull) {
  const MeshResult& result = io_test::naca_result(false);
  Json r = Json::parse(report_json(ReportInput(result, Options{})));
  EXPECT_TRUE(r["input"]["path"].is_null());
  EXPECT_TRUE(r["input"]["sha256"].is_null());
  EXPECT_FALSE(r["frontmesh_version"].get<std::string>().empty());
  EXPECT_TRUE(r["options"]["size_expression"].is_null());
}

TEST(Report, KeyOrderIsStableAcrossRuns) {
  const MeshResult& result = io_test::naca_result(false);
  Json a = Json::parse(report_json(ReportInput(result, Options{})));
  Json b = Json::parse(report_json(ReportInput(result, Options{})));
  a.erase("peak_rss_bytes");
  b.erase("peak_rss_bytes");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(Report, WrittenAtomically) {
  std::string dir = testing::temp_dir("report");
  const MeshResult& result = io_test::naca_result(false);
  write_report(dir + "/r.json", ReportInput(result, Options{}));
  EXPECT_EQ(Json::parse(io_test::read_bytes(dir + "/r.json"))["counts"]["triangles"],
            result.mesh.triangles.size());
  EXPECT_THROW(write_report(dir + "/missing/r.json", ReportInput(result, Options{})), IoError);
  // An unreadable input makes the report fail before any file is made.
  EXPECT_THROW(write_report(dir + "/s.json", ReportInput(result, Options{}, dir + "/nothing.geo")),
               IoError);
  EXPECT_EQ(io_test::folder_entries(dir), (std::vector<std::string>{"r.json"}));
}

}  // namespace
}  // namespace frontmesh
