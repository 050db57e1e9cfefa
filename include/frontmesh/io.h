// frontmesh io: mesh writers, the Triangle .poly reader and the JSON report.
//
// Formats (docs/formats.md has the details and the readers they are tested with):
//   msh41     Gmsh MSH 4.1, ASCII or binary: $PhysicalNames, $Entities, $Nodes, $Elements
//   msh22     Gmsh MSH 2.2, ASCII or binary: $PhysicalNames, $Nodes, $Elements with the
//             physical and the elementary tag of every element
//   vtu       VTK XML UnstructuredGrid, ASCII or appended raw binary: triangles with cell data
//             (surface, physical, alpha, beta) and point data (entity dimension and tag)
//   triangle  Shewchuk's Triangle .node, .ele and .poly (boundary markers = physical curve tags)
//
// Invariants of every file written:
//  - node tags are 1..N in the Mesh's node order (dolfinx asserts exactly this), every node is
//    used by an element written (dolfinx crashes on an orphan node); element tags are 1..E in
//    the order geometry points, boundary lines, triangles;
//  - the whole file is produced in a temporary file beside the target and renamed at the end,
//    so a failure never leaves a partial or stale-mixed output behind;
//  - when the mesh has physical groups, MSH files carry the geometry points and lines of the
//    entities in a physical group only (Gmsh's Mesh.SaveAll = 0 convention, which meshio also
//    needs), but always every triangle: output_warnings() names the triangles in no group.
// Binary files use the machine's byte order, declared in the file (MSH: the int 1; VTU:
// byte_order).
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "frontmesh/geo.h"
#include "frontmesh/mesh.h"

namespace frontmesh {

struct QualitySummary;  // quality.h

struct MeshResult;
struct Options;

enum class MeshFormat { msh41, msh22, vtu, triangle };

struct WriteOptions {
  MeshFormat format = MeshFormat::msh41;
  bool binary = false;  // MSH: binary MSH; VTU: appended raw binary; Triangle: a UsageError
  int first_index = 1;  // Triangle files: the number of the first node, triangle, segment (0 or 1)
};

// "msh41", "msh22", "vtu", "triangle": the names --format takes.
const char* format_name(MeshFormat format);
// The inverse of format_name; throws UsageError naming the accepted values.
MeshFormat format_from_name(const std::string& name);
// The format implied by the file name's extension: .msh -> msh41, .vtu -> vtu,
// .node/.ele/.poly -> triangle (case-insensitive); throws UsageError for any other extension.
MeshFormat format_from_path(const std::string& path);
// The three files a Triangle output named `path` consists of: `path` without a .node, .ele or
// .poly extension (any other name is kept whole) followed by .node, .ele and .poly.
std::vector<std::string> triangle_paths(const std::string& path);

// Writes the mesh in options.format (Triangle: the three files of triangle_paths(path), all or
// none). Throws IoError when a file cannot be written (nothing is left behind), UsageError for
// an option the format does not have, InternalError when the mesh breaks its own invariants
// (an orphan node, an index out of range, an element on an entity the mesh does not list).
void write_mesh(const Mesh& mesh, const std::string& path, const WriteOptions& options = {});

// What a user should know about a mesh before handing its file to a solver: e.g. triangles on
// surfaces in no physical group while other groups exist (dolfinx imports only grouped elements).
std::vector<std::string> output_warnings(const Mesh& mesh);

// The single-stream writers (binary streams must be opened in binary mode).
void write_msh41(const Mesh& mesh, std::ostream& out, bool binary = false);
void write_msh22(const Mesh& mesh, std::ostream& out, bool binary = false);
void write_vtu(const Mesh& mesh, std::ostream& out, bool binary = false);
void write_triangle_node(const Mesh& mesh, std::ostream& out, int first_index = 1);
void write_triangle_ele(const Mesh& mesh, std::ostream& out, int first_index = 1);
void write_triangle_poly(const Mesh& mesh, std::ostream& out, int first_index = 1);

// Triangle boundary markers (also used by the .poly segments): for a boundary line, the first
// physical curve tag of its curve, else the curve id; for a node on a curve, the same for its
// curve; for a geometry point, its first physical point tag, else the marker of the first
// boundary line (in Mesh order) that ends there; 0 for interior nodes.
std::vector<int> edge_markers(const Mesh& mesh);
std::vector<int> node_markers(const Mesh& mesh);

// A point strictly inside each hole of the meshed domain (a bounded region enclosed by the
// triangles but not covered by them), in the order of the hole loops' smallest node. A hole for
// which no candidate point passes the checks is counted in `missed` and left out.
struct HolePoints {
  std::vector<Vec2> points;
  std::size_t missed = 0;
};
HolePoints hole_points(const Mesh& mesh);

// Reads a Triangle .poly file as an input model: vertices (numbered from 0 or 1, as the first
// one is; zero vertices means they are in the .node file of the same name), segments (straight
// Lines, numbered like the file's segments when it counts from 1), holes and regional attributes.
// The segments must chain into closed loops without branches. The loops nest; the region inside
// a loop and outside its children becomes a Plane Surface (outer loop + children as holes)
// unless a hole point lies in it. Segment boundary markers other than 0 become Physical Curve
// groups of that tag; integer regional attributes other than 0 become Physical Surface groups.
// Warnings: vertices on no segment, area constraints and non-integer attributes (ignored).
// Throws IoError (unreadable file) and ParseError / InvalidGeometry with FILE:LINE.
GeoDocument read_poly_file(const std::string& path);
GeoDocument read_poly_string(std::string_view text, const std::string& filename = "<string>");

// Writes `path` atomically: `produce` fills the stream of a temporary file in the same folder,
// which is then renamed to `path`. On any exception the temporary file is removed.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& produce,
                      bool binary = false);

// Several files as one: all are produced in temporary files first and renamed only when every
// one succeeded; on a failure none of the targets is left (a target renamed before a later
// rename failed is removed again).
struct AtomicOutput {
  std::string path;
  std::function<void(std::ostream&)> produce;
  bool binary = false;
};
void write_atomically(const std::vector<AtomicOutput>& outputs);

// The JSON report (--report). Keys in a fixed order: frontmesh version, input (path, SHA-256),
// options, counts (nodes, triangles, boundary edges, per surface and per curve), quality
// (alpha/beta min/mean and 20-bin histograms, angle min/max), size conformity, timings per
// stage in seconds, peak resident memory (VmHWM) in bytes.
struct ReportInput {
  ReportInput(const MeshResult& result_, const Options& options_, std::string input_path_ = {},
              std::string version_ = {})
      : result(result_),
        options(options_),
        input_path(std::move(input_path_)),
        version(std::move(version_)) {}

  const MeshResult& result;
  const Options& options;
  std::string input_path;  // "" when the model did not come from a file (no hash then)
  std::string version;     // "" = this library's version
  // The mesh's measure_quality against result.size when the caller has it already; null: the
  // report measures it (on options.threads threads).
  const QualitySummary* quality = nullptr;
};
std::string report_json(const ReportInput& input);  // the text write_report writes
void write_report(const std::string& path, const ReportInput& input);

// The SHA-256 (FIPS 180-4) of bytes or of a file's contents, as 64 lowercase hex digits.
// sha256_file throws IoError when the file cannot be read.
std::string sha256_hex(std::string_view bytes);
std::string sha256_file(const std::string& path);

}  // namespace frontmesh
