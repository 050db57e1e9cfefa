// The frontmesh command line (DESIGN.md section 5). It only parses options and calls the library.
//
// Exit codes: 0 done; 2 bad input or usage; 1 meshing failed. Messages go to stderr as
// `FILE:LINE:COL: error: ...` where a place is known.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <tuple>

#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "frontmesh/geo.h"
#include "frontmesh/io.h"
#include "frontmesh/mesher.h"
#include "frontmesh/plot.h"
#include "frontmesh/quality.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitMeshingFailed = 1;
constexpr int kExitBadInput = 2;

struct CommandLine {
  std::string input;
  std::string output;
  std::string format;  // --format; empty = from the output's extension
  bool binary = false;
  std::string report;
  std::string plot, plot_quality, plot_size, plot_window;
  std::string strategy = "heap";
  std::string triangulator = "front";
  frontmesh::Options options;
  bool quiet = false;
  bool verbose = false;
};

// q: the mesh's quality (unused for a boundary-only run).
void print_summary(const frontmesh::MeshResult& result, const CommandLine& cli, const frontmesh::QualitySummary* q) {
  const frontmesh::Mesh& m = result.mesh;
  if (cli.options.boundary_only) {
    std::fprintf(stderr, "nod=%zu seg=%zu curves=%zu time=%.3fs\n", m.node_count(), m.edges.size(),
                 static_cast<std::size_t>(std::count_if(m.entities.begin(), m.entities.end(),
                                                        [](const auto& e) { return e.dim == 1; })),
                 result.stats.seconds_total);
    return;
  }
  std::fprintf(stderr,
               "tri=%zu nod=%zu alpha min/mean %.4f/%.4f beta min/mean %.4f/%.4f conformity %.1f%% "
               "angles %.1f-%.1f time=%.3fs\n",
               m.triangle_count(), m.node_count(), q->alpha_min, q->alpha_mean, q->beta_min, q->beta_mean,
               100.0 * q->conformity_in_range, q->angle_min, q->angle_max, result.stats.seconds_total);
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int run(const CommandLine& cli) {
  // Check the output choice before meshing, so a typo does not cost a whole run.
  frontmesh::WriteOptions write;
  if (!cli.output.empty()) {
    write.format = cli.format.empty() ? frontmesh::format_from_path(cli.output) : frontmesh::format_from_name(cli.format);
    write.binary = cli.binary;
    if (write.binary && write.format == frontmesh::MeshFormat::triangle) {
      throw frontmesh::UsageError("--binary does not apply to Triangle files (.node/.ele/.poly are text)");
    }
  } else if (!cli.format.empty() || cli.binary) {
    throw frontmesh::UsageError("--format and --binary need an output file (-o FILE)");
  }
  frontmesh::PlotOptions plot;
  if (!cli.plot_size.empty()) std::tie(plot.width, plot.height) = frontmesh::parse_plot_size(cli.plot_size);
  if (!cli.plot_window.empty()) plot.window = frontmesh::parse_plot_window(cli.plot_window);
  if (!cli.plot.empty()) (void)frontmesh::plot_format_from_path(cli.plot);
  if (!cli.plot_quality.empty()) (void)frontmesh::plot_format_from_path(cli.plot_quality);
  frontmesh::GeoDocument document = ends_with(cli.input, ".poly") ? frontmesh::read_poly_file(cli.input)
                                                                  : frontmesh::read_geo_file(cli.input);
  if (!cli.quiet) {
    for (const frontmesh::GeoWarning& w : document.warnings) {
      std::cerr << (w.where.known() ? w.where.str() + ": " : std::string()) << "warning: " << w.message << '\n';
    }
  }
  // Progress on a terminal only, and only once a run has lasted a second.
  frontmesh::Options options = cli.options;
  bool progress_shown = false;
  if (!cli.quiet && isatty(STDERR_FILENO)) {
    options.progress = [&progress_shown](const frontmesh::Progress& p) {
      if (p.seconds < 1.0) return;
      std::fprintf(stderr, "\r\033[Kfrontmesh: %s: %zu (%.1f s)", p.stage, p.done, p.seconds);
      std::fflush(stderr);
      progress_shown = true;
    };
  }
  struct ClearLine {
    bool& shown;
    ~ClearLine() {
      if (shown) std::fprintf(stderr, "\r\033[K");
    }
  };
  frontmesh::MeshResult result = [&] {
    ClearLine clear{progress_shown};
    return frontmesh::mesh(document.model, options);
  }();
  if (!cli.output.empty()) {
    frontmesh::write_mesh(result.mesh, cli.output, write);
    if (!cli.quiet) {
      for (const std::string& w : frontmesh::output_warnings(result.mesh)) std::cerr << "warning: " << w << '\n';
    }
  }
  if (!cli.plot.empty()) frontmesh::plot_mesh(result.mesh, cli.plot, plot);
  if (!cli.plot_quality.empty()) frontmesh::plot_quality(result.mesh, cli.plot_quality, plot);
  // The quality is measured once, for the report and the summary.
  std::optional<frontmesh::QualitySummary> quality;
  if (!cli.report.empty() || (!cli.quiet && !cli.options.boundary_only)) {
#if defined(__GLIBC__)
    // The meshing and the writing freed most of what they held, but glibc keeps freed heap (its
    // mmap threshold grows with the large blocks freed) and the measure's arrays would not fit in
    // its holes: given back first, the peak stays the meshing's (68.7 MB against 79.9 MB at 1e6).
    malloc_trim(0);
#endif
    quality = frontmesh::measure_quality(result.mesh, &result.size, cli.options.threads);
  }
  if (!cli.report.empty()) {
    frontmesh::ReportInput input(result, cli.options, cli.input, FRONTMESH_VERSION);
    input.quality = &*quality;
    frontmesh::write_report(cli.report, input);
  }
  if (!cli.quiet) print_summary(result, cli, quality ? &*quality : nullptr);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CommandLine cli;
  CLI::App app{"frontmesh: two-dimensional triangular meshes of Gmsh .geo models by the heap-driven "
               "advancing front and frontal Delaunay triangulation",
               "frontmesh"};
  app.add_option("input", cli.input, "input model (.geo, or a Triangle .poly with --size)")->required();
  app.add_option("-o,--output", cli.output, ".msh (MSH 4.1), .vtu, .node (Triangle .node/.ele/.poly)");
  app.add_option("--format", cli.format, "msh41, msh22, vtu or triangle (overrides the extension)")
      ->check(CLI::IsMember({"msh41", "msh22", "vtu", "triangle"}));
  app.add_flag("--binary", cli.binary, "binary MSH, or appended binary VTU");
  app.add_option("--report", cli.report, "write counts, quality, conformity, timings and options as JSON");
  app.add_option("--plot", cli.plot, "picture of the mesh coloured by alpha (.png, .svg, .pdf)");
  app.add_option("--plot-quality", cli.plot_quality, "histograms of alpha and beta (.png, .svg, .pdf)");
  app.add_option("--plot-size", cli.plot_size, "picture size WxH (default 1200x1200)");
  app.add_option("--plot-window", cli.plot_window, "zoom window x0,y0,x1,y1 of the mesh picture");
  app.add_option("--strategy", cli.strategy, "front segment choice: heap (smallest first), random, fifo")
      ->check(CLI::IsMember({"heap", "random", "fifo"}));
  app.add_option("--seed", cli.options.seed, "seed for --strategy random");
  app.add_option("--triangulator", cli.triangulator,
                 "stage 3: front (default: stage 2's own triangles flipped to Delaunay), incremental "
                 "(insertion in Hilbert/BRIO order) or frontal (advancing-front Delaunay after Lo)")
      ->check(CLI::IsMember({"frontal", "incremental", "front"}));
  app.add_option("--smooth", cli.options.smooth, "Laplacian smoothing sweeps (0 = none)")
      ->check(CLI::Range(0, 1000));
  app.add_option("--size-factor", cli.options.size_factor, "multiply the mesh size everywhere")
      ->check(CLI::PositiveNumber);
  app.add_option("--size", cli.options.size_expression, "replace the size field by an expression of x and y");
  app.add_option("--size-from", cli.options.size_from,
                 "background size from a mesh file (MSH with node data 'size'), combined by min");
  app.add_option("--gradation", cli.options.gradation,
                 "limit the size's growth: |grad h| <= G (0 = off; default chosen by measurement)");
  app.add_option("--threads", cli.options.threads, "threads: surfaces in parallel, and smoothing and quality inside (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--piece-triangles", cli.options.piece_triangles,
                 "stage 2 in pieces of at least this many predicted triangles, on threads, then the seams "
                 "(0 = one front; default 200000)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-elements", cli.options.max_elements,
                 "refuse to start a mesh predicted to exceed this many triangles")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-memory", cli.options.max_memory_gib,
                 "refuse a mesh predicted to need more GiB than this (default: the memory available)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--time-limit", cli.options.time_limit, "stop with exit code 1 after this many seconds")
      ->check(CLI::PositiveNumber);
  app.add_flag("--boundary-only", cli.options.boundary_only, "stop after the boundary discretization (1D mesh)");
  app.add_flag("-q,--quiet", cli.quiet, "print nothing but errors");
  app.add_flag("-v,--verbose", cli.verbose, "print more");
  app.set_version_flag("--version", std::string("frontmesh ") + FRONTMESH_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "frontmesh: error: " << e.what() << "\n(run frontmesh --help for the options)\n";
    return kExitBadInput;
  }
  if (cli.strategy == "random") cli.options.strategy = frontmesh::Strategy::random;
  if (cli.strategy == "fifo") cli.options.strategy = frontmesh::Strategy::fifo;
  if (cli.triangulator == "frontal") cli.options.triangulator = frontmesh::Triangulator::frontal;
  if (cli.triangulator == "incremental") cli.options.triangulator = frontmesh::Triangulator::incremental;
  if (cli.triangulator == "front") cli.options.triangulator = frontmesh::Triangulator::front;

  try {
    return run(cli);
  } catch (const frontmesh::InputError& e) {
    std::cerr << (e.where().known() ? std::string() : std::string("frontmesh: error: ")) << e.what() << '\n';
    return kExitBadInput;
  } catch (const frontmesh::MeshingError& e) {
    std::cerr << "frontmesh: meshing failed: " << e.what() << '\n';
    return kExitMeshingFailed;
  } catch (const std::bad_alloc&) {
    std::cerr << "frontmesh: meshing failed: out of memory\n";
    return kExitMeshingFailed;
  } catch (const std::exception& e) {
    std::cerr << "frontmesh: internal error: " << e.what() << '\n';
    return kExitMeshingFailed;
  }
}
