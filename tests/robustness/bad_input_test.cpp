// Bad input through the command line (issue 5, item 1): every class of bad input gets one clear
// message (`FILE:LINE:COL: error: ...` where a place exists), exit code 2, and no output file
// (nor a temporary one) is left behind. The library-level checks of the same classes are in
// tests/geometry/validate_test.cpp and tests/geo; here the whole program runs, as a user runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/paths.h"
#include "support/run.h"

namespace frontmesh {
namespace {

using testing::run_cli;
using testing::write_text;
namespace fs = std::filesystem;

// The unit square as lines 1-4, loop 1 (four lines of text).
const std::string kSquareLoop =
    "Point(1) = {0, 0, 0, 0.2}; Point(2) = {1, 0, 0, 0.2};\n"
    "Point(3) = {1, 1, 0, 0.2}; Point(4) = {0, 1, 0, 0.2};\n"
    "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
    "Curve Loop(1) = {1, 2, 3, 4};\n";

// The square meshed with a MathEval background field as the only size.
std::string square_with_size(const std::string& expression) {
  return kSquareLoop + "Plane Surface(1) = {1};\n" + "Field[1] = MathEval; Field[1].F = \"" + expression +
         "\";\nBackground Field = 1;\nMesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0;\n";
}

struct BadCase {
  std::string name;                   // file name
  std::string text;                   // its contents
  std::vector<std::string> expected;  // each must appear in stderr
  std::vector<std::string> extra_arguments = {};
};

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// Writes the case into a fresh folder, runs `frontmesh NAME -o NAME.msh`, and checks the exit
// code, the message and that the folder holds the input file only.
void expect_rejected(const BadCase& c) {
  SCOPED_TRACE(c.name);
  const std::string dir = testing::temp_dir("bad-" + c.name);
  write_text(dir + "/" + c.name, c.text);
  std::vector<std::string> arguments{c.name, "-o", c.name + ".msh"};
  arguments.insert(arguments.end(), c.extra_arguments.begin(), c.extra_arguments.end());
  const testing::RunResult r = testing::run(testing::cli_path(), arguments, dir, 120);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const std::string& e : c.expected) EXPECT_NE(r.err.find(e), std::string::npos) << "want: " << e << "\ngot: " << r.err;
  // One message: a single line "error:" and nothing like a crash report.
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Sanitizer"), std::string::npos) << r.err;
  EXPECT_EQ(entries(dir), std::vector<std::string>{c.name}) << "an output or temporary file was left";
}

TEST(BadInputLoops, OpenLoop) {
  expect_rejected({"open.geo",
                   "Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Point(3) = {1,1,0,0.1};\n"
                   "Line(1) = {1,2}; Line(2) = {2,3};\nCurve Loop(1) = {1,2};\nPlane Surface(1) = {1};\n",
                   {"open.geo:3:1: error: curve loop 1 is not closed"}});
}

TEST(BadInputLoops, SelfIntersectingLoop) {
  expect_rejected({"bowtie.geo",
                   "Point(1) = {0, 0, 0, 0.2}; Point(2) = {1, 1, 0, 0.2}; Point(3) = {1, 0, 0, 0.2};\n"
                   "Point(4) = {0, 1, 0, 0.2};\n"
                   "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
                   "Curve Loop(1) = {1, 2, 3, 4};\nPlane Surface(1) = {1};\n",
                   {"bowtie.geo:4:1: error: curve loop 1 intersects itself: curve 1 crosses curve 3 near (0.5, 0.5)"}});
}

TEST(BadInputLoops, HoleTouchingTheOuterLoop) {
  expect_rejected({"touch.geo",
                   kSquareLoop +
                       "Point(5) = {1, 0.5, 0, 0.2}; Point(6) = {0.5, 0.75, 0, 0.2}; Point(7) = {0.5, 0.25, 0, 0.2};\n"
                       "Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 5};\nCurve Loop(2) = {5, 6, 7};\n"
                       "Plane Surface(1) = {1, 2};\n",
                   {"touch.geo:8:1: error: curve loops 1 and 2 of surface 1 cross: curve 2 meets curve 5 near (1, 0.5)",
                    "must not cross or touch"}});
}

TEST(BadInputLoops, HoleCrossingTheOuterLoop) {
  expect_rejected({"cross.geo",
                   kSquareLoop +
                       "Point(5) = {0.5, 0.25, 0, 0.2}; Point(6) = {1.5, 0.25, 0, 0.2};\n"
                       "Point(7) = {1.5, 0.75, 0, 0.2}; Point(8) = {0.5, 0.75, 0, 0.2};\n"
                       "Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};\n"
                       "Curve Loop(2) = {5, 6, 7, 8};\nPlane Surface(1) = {1, 2};\n",
                   {"cross.geo:9:1: error: curve loops 1 and 2 of surface 1 cross: curve 2 meets curve 5 near (1, 0.25)"}});
}

TEST(BadInputLoops, HoleOutsideTheOuterLoop) {
  expect_rejected({"outside.geo",
                   kSquareLoop +
                       "Point(5) = {2, 2, 0, 0.2}; Point(6) = {3, 2, 0, 0.2}; Point(7) = {2.5, 3, 0, 0.2};\n"
                       "Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 5};\nCurve Loop(2) = {5, 6, 7};\n"
                       "Plane Surface(1) = {1, 2};\n",
                   {"outside.geo:8:1: error: curve loop 2 (hole of surface 1) is not inside the outer loop 1"}});
}

const std::string kTwoHoles =
    "Point(5) = {0.1, 0.1, 0, 0.2}; Point(6) = {0.6, 0.1, 0, 0.2}; Point(7) = {0.6, 0.6, 0, 0.2};\n"
    "Point(8) = {0.1, 0.6, 0, 0.2};\n"
    "Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};\n"
    "Curve Loop(2) = {5, 6, 7, 8};\n";

TEST(BadInputLoops, HolesOverlapping) {
  expect_rejected({"overlap.geo",
                   kSquareLoop + kTwoHoles +
                       "Point(9) = {0.4, 0.4, 0, 0.2}; Point(10) = {0.9, 0.4, 0, 0.2}; Point(11) = {0.6, 0.9, 0, 0.2};\n"
                       "Line(9) = {9, 10}; Line(10) = {10, 11}; Line(11) = {11, 9};\nCurve Loop(3) = {9, 10, 11};\n"
                       "Plane Surface(1) = {1, 2, 3};\n",
                   {"overlap.geo:12:1: error: curve loops 2 and 3 (holes of surface 1) overlap: curve"}});
}

TEST(BadInputLoops, HolesNested) {
  expect_rejected({"nested.geo",
                   kSquareLoop + kTwoHoles +
                       "Point(9) = {0.3, 0.3, 0, 0.2}; Point(10) = {0.4, 0.3, 0, 0.2}; Point(11) = {0.35, 0.4, 0, 0.2};\n"
                       "Line(9) = {9, 10}; Line(10) = {10, 11}; Line(11) = {11, 9};\nCurve Loop(3) = {9, 10, 11};\n"
                       "Plane Surface(1) = {1, 2, 3};\n",
                   {"nested.geo:12:1: error: curve loops 2 and 3 (holes of surface 1) are nested: hole 3 lies inside hole 2"}});
}

TEST(BadInputIds, MissingAndDuplicate) {
  expect_rejected({"point.geo", "Point(1) = {0, 0, 0, 0.2}; Line(1) = {1, 7};\n",
                   {"point.geo:1:28: error: Line(1): point 7 does not exist"}});
  expect_rejected({"curve.geo", kSquareLoop + "Curve Loop(2) = {1, 9};\nPlane Surface(1) = {1};\n",
                   {"curve.geo:5:1: error: Curve Loop(2): curve 9 does not exist"}});
  expect_rejected({"loop.geo", kSquareLoop + "Plane Surface(1) = {1, 5};\n",
                   {"loop.geo:5:1: error: Plane Surface(1): curve loop 5 does not exist"}});
  expect_rejected({"dup.geo", "Point(1) = {0, 0, 0, 0.2}; Point(1) = {1, 0, 0, 0.2};\n",
                   {"dup.geo:1:28: error: point 1 is defined twice (first at dup.geo:1:1)"}});
}

TEST(BadInputCurves, CurveUsedTwice) {
  expect_rejected({"twice.geo",
                   kSquareLoop.substr(0, kSquareLoop.rfind("Curve Loop")) +
                       "Curve Loop(1) = {1, 2, 3, 4, 1};\nPlane Surface(1) = {1};\n",
                   {"twice.geo:4:1: error: curve loop 1 uses curve 1 twice"}});
}

TEST(BadInputCurves, ZeroLengthCurve) {
  expect_rejected({"zero.geo",
                   "Point(1) = {0, 0, 0, 0.2}; Point(2) = {1, 0, 0, 0.2}; Point(3) = {1, 1, 0, 0.2};\n"
                   "Point(5) = {0, 0, 0, 0.2};\n"
                   "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 5}; Line(4) = {5, 1};\n"
                   "Curve Loop(1) = {1, 2, 3, 4};\nPlane Surface(1) = {1};\n",
                   {"zero.geo:3:55: error: curve 4 has zero length (Line between points 5 and 1, which are both at (0, 0))"}});
}

TEST(BadInputCurves, DegenerateArcs) {
  expect_rejected({"half.geo",
                   "Point(1) = {0, 0, 0, 0.2}; Point(2) = {1, 0, 0, 0.2}; Point(3) = {2, 0, 0, 0.2};\n"
                   "Circle(1) = {1, 2, 3}; Line(2) = {3, 1};\nCurve Loop(1) = {1, 2};\nPlane Surface(1) = {1};\n",
                   {"half.geo:2:1: error: Circle 1: the arc from point 1 to point 3 around 2 is half a circle (pi), which is "
                    "ambiguous"}});
  expect_rejected({"radius.geo",
                   "Point(1) = {0, 0, 0, 0.2}; Point(2) = {1, 0, 0, 0.2}; Point(3) = {1, 2, 0, 0.2};\n"
                   "Circle(1) = {1, 2, 3}; Line(2) = {3, 1};\nCurve Loop(1) = {1, 2};\nPlane Surface(1) = {1};\n",
                   {"radius.geo:2:1: error: Circle 1: the end point 3 is not on the circle"}});
}

TEST(BadInputSyntax, SyntaxErrorAndUnsupportedStatement) {
  expect_rejected({"syntax.geo", "Point(1) = {0, 0, 0};\nLine(1) = {1, 2\n", {"syntax.geo:2:"}});
  expect_rejected({"extrude.geo", kSquareLoop + "Plane Surface(1) = {1};\nExtrude {0, 0, 1} { Surface{1}; }\n",
                   {"extrude.geo:6:1: error: 'Extrude' is not supported by frontmesh"}});
}

// Size fields: the message names the value, the field and the point where it was evaluated.
TEST(BadInputSizes, NotPositiveNaNOrInfinite) {
  const std::string at = "at (0.24503623206219205, 0); a mesh size must be positive and finite";
  expect_rejected({"negative.geo", square_with_size("x - 0.5"),
                   {"negative.geo:7:1: error: the mesh size (field 1 (MathEval \"x - 0.5\")) is -0.2549637679378", at}});
  expect_rejected({"zero.geo", square_with_size("0"), {"zero.geo:7:1: error: the mesh size (field 1 (MathEval \"0\")) is 0 ", at}});
  expect_rejected({"nan.geo", square_with_size("sqrt(x - 0.5)"), {"is NaN " + at}});
  expect_rejected({"inf.geo", square_with_size("0.1 + 1 / step(x - 0.3)"), {"is infinite " + at}});
  expect_rejected({"lc.geo", "Point(1) = {0, 0, 0, -1};\n",
                   {"lc.geo:1:1: error: Point(1) has the mesh size lc = -1; lc must be positive"}});
  // --size on the command line has no place in a file: the message starts with the program.
  expect_rejected({"cli.geo", kSquareLoop + "Plane Surface(1) = {1};\n",
                   {"frontmesh: error: the mesh size (size expression \"x - 1\") is -0.754963767937", "must be positive and finite"},
                   {"--size", "x - 1"}});
}

// The prediction (integral of dA / (sqrt(3)/4 rho^2)) is printed: 1 / (sqrt(3)/4 * 0.001^2) =
// 2.309e6 for the unit square at rho = 0.001.
TEST(BadInputLimits, MaxElementsPrintsThePrediction) {
  expect_rejected({"fine.geo", kSquareLoop + "Plane Surface(1) = {1};\n",
                   {"error: the mesh would have about 2.31e+06 triangles", "more than --max-elements 1e+05"},
                   {"--size", "0.001", "--max-elements", "1e5"}});
  // The default limit (200 million) refuses a size of 1e-4 on the unit square (2.3e8).
  expect_rejected({"default.geo", kSquareLoop + "Plane Surface(1) = {1};\n",
                   {"error: the mesh would have about 2.31e+08 triangles", "more than --max-elements 2e+08"},
                   {"--size", "1e-4"}});
}

// Point sizes of 4e-5 on the unit square (1.4e9 predicted triangles): refused from the
// prediction, which integrates the point sizes' extension on the boundary nodes' triangulation
// before the extension field (a point-location structure over those slivers, costly) is built.
TEST(BadInputLimits, TinyPointSizesAreRefusedQuickly) {
  std::string square = kSquareLoop + "Plane Surface(1) = {1};\n";
  for (std::size_t at = square.find("0.2}"); at != std::string::npos; at = square.find("0.2}")) {
    square.replace(at, 3, "4e-5");
  }
  expect_rejected({"tiny.geo", square, {"error: the mesh would have about 1.44e+09 triangles", "--max-elements"}});
}

TEST(BadInputFiles, NotText) {
  expect_rejected({"nul.geo", std::string("Point(1) = {0, 0, 0};\0\0\0", 24),
                   {"nul.geo:1:22: error: this is not a text file: it contains a NUL byte"}});
  expect_rejected({"latin1.geo", "Point(1) = {0, 0, 0, 0.2}; // caf\xe9\n",
                   {"latin1.geo:1:34: error: this is not a text file: byte 0xE9 is not valid UTF-8"}});
  expect_rejected({"utf16.geo", std::string("\xff\xfeP\0o\0", 6), {"utf16.geo:1:1: error: this is not a text file"}});
  // The head of the program itself: an ELF binary.
  std::string elf = testing::read_text(testing::cli_path()).substr(0, 4096);
  expect_rejected({"elf.geo", elf, {"elf.geo:1:", "error: this is not a text file"}});
}

TEST(BadInputFiles, UnreadableInput) {
  const std::string dir = testing::temp_dir("unreadable");
  auto missing = run_cli({dir + "/missing.geo", "-o", dir + "/m.msh"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("missing.geo"), std::string::npos) << missing.err;
  fs::create_directory(dir + "/folder.geo");
  auto folder = run_cli({dir + "/folder.geo", "-o", dir + "/f.msh"});
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_NE(folder.err.find("folder.geo: error: cannot read this file: it is a directory"), std::string::npos)
      << folder.err;
  EXPECT_EQ(entries(dir), std::vector<std::string>{"folder.geo"});
}

// The mesh is made, then cannot be written: exit 2, and neither the output nor a temporary
// file is left (outputs go to a temporary file renamed at the end).
TEST(BadInputFiles, UnwritableOutputLeavesNothing) {
  const std::string dir = testing::temp_dir("unwritable");
  write_text(dir + "/square.geo", kSquareLoop + "Plane Surface(1) = {1};\n");
  fs::create_directory(dir + "/out.msh");
  struct Target {
    std::string output, expected;
  };
  for (const Target& t : std::vector<Target>{{"out.msh", "cannot write out.msh: it is a folder"},
                                             {"square.geo/x.msh", "cannot write square.geo/x.msh: the folder square.geo"},
                                             {"none/x.msh", "cannot write none/x.msh"},
                                             {"out.msh", "cannot write out.msh"}}) {
    auto r = testing::run(testing::cli_path(), {"square.geo", "-o", t.output, "--report", "report.json"}, dir, 120);
    EXPECT_EQ(r.exit_code, 2) << t.output << ": " << r.err;
    EXPECT_NE(r.err.find(t.expected), std::string::npos) << r.err;
    std::vector<std::string> names = entries(dir);
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"out.msh", "square.geo"})) << t.output;
    EXPECT_TRUE(fs::is_empty(dir + "/out.msh"));
  }
}

}  // namespace
}  // namespace frontmesh
