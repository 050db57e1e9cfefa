// The JSON report (--report). See io.h for the contents; docs/formats.md lists every key.
//
// nlohmann::ordered_json keeps the keys in the order they are set, so the file reads top-down
// (what, from where, how, result, cost) and is byte-identical for identical runs apart from
// the timings and the memory figure.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "frontmesh/io.h"
#include "frontmesh/mesher.h"
#include "frontmesh/quality.h"

#ifndef FRONTMESH_VERSION
#define FRONTMESH_VERSION "unknown"
#endif

namespace frontmesh {

namespace {

using Json = nlohmann::ordered_json;

constexpr int kReportFormat = 1;

// Peak resident set size (VmHWM of /proc/self/status) in bytes, when the system tells it.
std::optional<std::uint64_t> peak_rss_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::uint64_t kilobytes = std::stoull(line.substr(6));
      return kilobytes * 1024;
    }
  }
  return std::nullopt;
}

Json histogram(const std::array<std::size_t, kHistogramBins>& bins) {
  Json out = Json::array();
  for (std::size_t count : bins) out.push_back(count);
  return out;
}

Json counts(const Mesh& mesh, const MeshStats& stats) {
  Json c;
  c["nodes"] = mesh.points.size();
  c["triangles"] = mesh.triangles.size();
  c["boundary_edges"] = mesh.edges.size();
  c["boundary_nodes"] = stats.boundary_nodes;
  c["interior_points"] = stats.interior_points;
  c["front_pieces"] = stats.front_pieces;
  c["predicted_triangles"] = stats.predicted_triangles;

  // Per surface: its triangles, the nodes they use, and their alpha range.
  struct Surface {
    std::size_t triangles = 0, nodes = 0;
    double alpha_min = INFINITY, alpha_sum = 0;
  };
  std::map<int, Surface> surfaces;
  for (const MeshEntity& e : mesh.entities) {
    if (e.dim == 2) surfaces[e.tag];
  }
  // The triangles come in runs of one surface (the mesher writes each surface's in one run).
  // The runs are visited surface by surface (in their order within a surface), so a node's
  // distinct surfaces are counted with one stamp per node: the surface it was last counted for.
  struct Run {
    int surface;
    std::size_t begin, end;
  };
  std::vector<Run> runs;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (runs.empty() || mesh.triangle_surface[t] != mesh.triangle_surface[t - 1])
      runs.push_back({mesh.triangle_surface[t], t, t});
    runs.back().end = t + 1;
  }
  std::stable_sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.surface < b.surface; });
  std::vector<std::uint32_t> stamp(mesh.points.size(), kNone);
  std::uint32_t group = 0;  // counts the surfaces visited
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (r > 0 && runs[r].surface != runs[r - 1].surface) ++group;
    Surface& info = surfaces[runs[r].surface];
    for (std::size_t t = runs[r].begin; t < runs[r].end; ++t) {
      ++info.triangles;
      const auto& tri = mesh.triangles[t];
      double alpha = triangle_alpha(mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]);
      info.alpha_min = std::min(info.alpha_min, alpha);
      info.alpha_sum += alpha;
      for (std::uint32_t v : tri) {
        if (stamp[v] != group) {
          stamp[v] = group;
          ++info.nodes;
        }
      }
    }
  }
  Json per_surface = Json::array();
  for (const auto& [id, info] : surfaces) {
    Json s;
    s["id"] = id;
    s["triangles"] = info.triangles;
    s["nodes"] = info.nodes;
    s["alpha_min"] = info.triangles ? info.alpha_min : 0.0;
    s["alpha_mean"] = info.triangles ? info.alpha_sum / static_cast<double>(info.triangles) : 0.0;
    per_surface.push_back(s);
  }
  c["surfaces"] = per_surface;

  std::map<int, std::size_t> edges_per_curve;
  for (const MeshEntity& e : mesh.entities) {
    if (e.dim == 1) edges_per_curve[e.tag];
  }
  for (int curve : mesh.edge_curve) ++edges_per_curve[curve];
  Json per_curve = Json::array();
  for (const auto& [id, count] : edges_per_curve)
    per_curve.push_back(Json{{"id", id}, {"edges", count}});
  c["curves"] = per_curve;
  return c;
}

Json report(const ReportInput& in) {
  const MeshResult& result = in.result;
  const Mesh& mesh = result.mesh;
  const MeshStats& stats = result.stats;
  QualitySummary q = in.quality ? *in.quality : measure_quality(mesh, &result.size, in.options.threads);

  Json r;
  r["report_format"] = kReportFormat;
  r["frontmesh_version"] = in.version.empty() ? std::string(FRONTMESH_VERSION) : in.version;

  Json input;
  if (in.input_path.empty()) {
    input["path"] = nullptr;
    input["sha256"] = nullptr;
  } else {
    input["path"] = in.input_path;
    input["sha256"] = sha256_file(in.input_path);
  }
  r["input"] = input;

  const Options& o = in.options;
  Json options;
  options["strategy"] = strategy_name(o.strategy);
  options["seed"] = o.seed;
  options["triangulator"] = triangulator_name(o.triangulator);
  options["smooth"] = o.smooth;
  options["smoothing_sweeps"] = stats.smoothing_sweeps;
  options["boundary_only"] = o.boundary_only;
  options["size_factor"] = o.size_factor;
  options["size_expression"] = o.size_expression ? Json(*o.size_expression) : Json(nullptr);
  options["max_elements"] = o.max_elements;
  options["time_limit"] = o.time_limit;
  options["size_from"] = o.size_from ? Json(*o.size_from) : Json(nullptr);
  options["gradation"] = in.result.size.gradation();  // the one used (0 = off)
  options["max_memory_gib"] = o.max_memory_gib;
  options["threads"] = o.threads;
  options["piece_triangles"] = o.piece_triangles;
  r["options"] = options;

  r["counts"] = counts(mesh, stats);

  Json quality;
  quality["alpha"] = Json{
      {"min", q.alpha_min}, {"mean", q.alpha_mean}, {"histogram", histogram(q.alpha_histogram)}};
  quality["beta"] =
      Json{{"min", q.beta_min}, {"mean", q.beta_mean}, {"histogram", histogram(q.beta_histogram)}};
  quality["histogram_bins"] = Json{{"count", kHistogramBins}, {"from", 0.0}, {"to", 1.0}};
  quality["angle_degrees"] = Json{{"min", q.angle_min}, {"max", q.angle_max}};
  r["quality"] = quality;

  Json conformity;
  conformity["edges"] = q.edges;
  conformity["range"] = Json::array({1.0 / std::sqrt(2.0), std::sqrt(2.0)});
  if (q.has_conformity) {
    conformity["fraction_in_range"] = q.conformity_in_range;
    conformity["mean"] = q.conformity_mean;
    conformity["min"] = q.conformity_min;
    conformity["max"] = q.conformity_max;
  }
  r["size_conformity"] = conformity;

  Json timings;
  timings["validate"] = stats.seconds_validate;
  timings["boundary"] = stats.seconds_boundary;
  timings["front"] = stats.seconds_front;
  timings["triangulate"] = stats.seconds_triangulate;
  timings["smooth"] = stats.seconds_smooth;
  timings["total"] = stats.seconds_total;
  r["timings_seconds"] = timings;

  std::optional<std::uint64_t> rss = peak_rss_bytes();
  r["peak_rss_bytes"] = rss ? Json(*rss) : Json(nullptr);
  return r;
}

}  // namespace

std::string report_json(const ReportInput& input) {
  return report(input).dump(2) + "\n";
}

void write_report(const std::string& path, const ReportInput& input) {
  std::string text = report_json(input);
  write_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace frontmesh
