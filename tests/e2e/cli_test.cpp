// The command line: exit codes, messages, outputs (DESIGN.md section 5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "support/paths.h"
#include "support/run.h"

namespace frontmesh {
namespace {

using testing::read_text;
using testing::run_cli;
using testing::write_text;
namespace fs = std::filesystem;

const char* kSquare = R"(Point(1) = {0, 0, 0, 0.2}; Point(2) = {1, 0, 0, 0.2};
Point(3) = {1, 1, 0, 0.2}; Point(4) = {0, 1, 0, 0.2};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
)";

TEST(Cli, VersionAndHelp) {
  auto version = run_cli({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("frontmesh "), std::string::npos);
  auto help = run_cli({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option : {"--output", "--strategy", "--smooth", "--size-factor", "--boundary-only"}) {
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  }
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run_cli({}).exit_code, 2);
  EXPECT_EQ(run_cli({"a.geo", "--no-such-option"}).exit_code, 2);
  EXPECT_EQ(run_cli({"a.geo", "--strategy", "largest"}).exit_code, 2);
  EXPECT_EQ(run_cli({"a.geo", "--smooth", "-3"}).exit_code, 2);
}

TEST(Cli, MeshesAndSummarises) {
  std::string dir = testing::temp_dir("cli");
  write_text(dir + "/square.geo", kSquare);
  auto r = run_cli({dir + "/square.geo", "-o", dir + "/square.msh"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("tri="), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("alpha min/mean"), std::string::npos) << r.err;
  std::string msh = read_text(dir + "/square.msh");
  EXPECT_EQ(msh.rfind("$MeshFormat\n4.1 0 8\n", 0), 0u);
  // Quiet: nothing at all on success.
  auto quiet = run_cli({dir + "/square.geo", "-o", dir + "/quiet.msh", "-q"});
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.err, "");
  // Deterministic: the same bytes twice.
  EXPECT_EQ(read_text(dir + "/quiet.msh"), msh);
  // No temporary files left beside the output.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 3);
}

TEST(Cli, BadInputExitsWithTwoAndWritesNothing) {
  std::string dir = testing::temp_dir("cli-bad");
  struct Case {
    const char* name;
    std::string text;
    std::string expect;  // in stderr
  };
  std::vector<Case> cases = {
      {"syntax.geo", "Point(1) = {0, 0, 0};\nLine(1) = {1, 2\n", "syntax.geo:2:"},
      {"open.geo",
       "Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Point(3) = {1,1,0,0.1};\n"
       "Line(1) = {1,2}; Line(2) = {2,3};\nCurve Loop(1) = {1,2};\nPlane Surface(1) = {1};\n",
       "open.geo:3:1: error: curve loop 1 is not closed"},
      {"negative.geo",
       std::string(kSquare) + "Field[1] = MathEval; Field[1].F = \"x - 0.5\"; Background Field = 1;\n",
       "must be positive"},
      {"binary.geo", std::string("Point(1) = {0, 0, 0};\0\0\0", 24), "binary.geo"},
  };
  for (const Case& c : cases) {
    std::string input = dir + "/" + c.name, output = dir + "/" + c.name + ".msh";
    write_text(input, c.text);
    auto r = run_cli({input, "-o", output});
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(output)) << c.name;
  }
  auto missing = run_cli({dir + "/missing.geo"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("missing.geo"), std::string::npos) << missing.err;
}

TEST(Cli, UnwritableOutputExitsWithTwo) {
  std::string dir = testing::temp_dir("cli-out");
  write_text(dir + "/square.geo", kSquare);
  auto r = run_cli({dir + "/square.geo", "-o", dir + "/no/such/folder/out.msh"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
  auto ext = run_cli({dir + "/square.geo", "-o", dir + "/out.xyz"});
  EXPECT_EQ(ext.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir + "/out.xyz"));
}

TEST(Cli, BoundaryOnlyWritesTheCurves) {
  std::string dir = testing::temp_dir("cli-1d");
  auto r = run_cli({testing::shared_case("naca0012_f5.geo"), "--boundary-only", "-o", dir + "/b.msh"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string msh = read_text(dir + "/b.msh");
  EXPECT_NE(msh.find("$Entities"), std::string::npos);
  EXPECT_EQ(msh.find("\n2 1 2 "), std::string::npos);  // no triangle block
}

}  // namespace
}  // namespace frontmesh

namespace frontmesh {
namespace {

TEST(CliLimits, MaxElementsIsCheckedBeforeMeshing) {
  std::string dir = testing::temp_dir("cli-max");
  auto r = run_cli({testing::shared_case("naca0012_f5.geo"), "--max-elements", "500", "-o", dir + "/m.msh"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("the mesh would have about"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--max-elements"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/m.msh"));
  // The prediction is close to the count: 1000 is enough for this case.
  EXPECT_EQ(run_cli({testing::shared_case("naca0012_f5.geo"), "--max-elements", "1100", "-q"}).exit_code, 0);
}

TEST(CliLimits, TimeLimitStopsCleanlyWithExitOne) {
  std::string dir = testing::temp_dir("cli-time");
  auto r = run_cli({testing::shared_case("naca0012_f6.geo"), "--size-factor", "0.03", "--time-limit", "0.3", "-o",
                    dir + "/m.msh"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the time limit of 0.3 s was reached"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/m.msh"));
}

}  // namespace
}  // namespace frontmesh

namespace frontmesh {
namespace {

TEST(CliProgress, OnlyOnATerminalAndOnlyForLongRuns) {
  std::string dir = testing::temp_dir("cli-progress");
  // Not a terminal: the summary line alone.
  auto plain = run_cli({testing::shared_case("naca0012_f5.geo"), "--size-factor", "0.2", "-o", dir + "/a.msh"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.err.find("frontmesh: "), std::string::npos) << plain.err;
  EXPECT_EQ(std::count(plain.err.begin(), plain.err.end(), '\n'), 1) << plain.err;
  // A terminal (util-linux's script gives the program a pseudo-terminal): progress lines, then
  // the summary; -q: nothing.
  if (!fs::exists("/usr/bin/script")) GTEST_SKIP() << "util-linux script is not installed";
  std::string command = testing::cli_path() + " " + testing::shared_case("naca0012_f5.geo") +
                        " --size-factor 0.06 -o " + dir + "/b.msh";
  auto tty = testing::run("/usr/bin/script", {"-qec", command, "/dev/null"});
  ASSERT_EQ(tty.exit_code, 0) << tty.out << tty.err;
  // (About 270,000 triangles, a few seconds under the sanitizers: progress shows only after the
  // first second, and 0.08 (150,000 triangles) sometimes finished before it. Which stages last
  // past that second depends on the machine, so any stage's line will do.)
  EXPECT_NE(tty.out.find("\033[Kfrontmesh: "), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find("tri="), std::string::npos) << tty.out;
  auto quiet = testing::run("/usr/bin/script", {"-qec", command + " -q", "/dev/null"});
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.out, "") << quiet.out;
}

}  // namespace
}  // namespace frontmesh

namespace frontmesh {
namespace {

// A mesh predicted to need more memory than allowed is refused before any work: exit 2, the
// figures in the message, no output.
TEST(CliLimits, MemoryRefusedBeforeTheStart) {
  std::string dir = testing::temp_dir("cli-memory");
  auto r = run_cli({testing::shared_case("naca0012_f5.geo"), "--max-memory", "0.0001", "-o", dir + "/m.msh"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("GiB of memory"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--max-memory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/m.msh"));
  // 0.0001 GiB is about 700 triangles at 150 bytes: the f5 case (about 1000) needs more, and a
  // coarser one fits.
  EXPECT_EQ(run_cli({testing::shared_case("naca0012_f5.geo"), "--max-memory", "0.0001", "--size-factor", "2", "-q",
                     "-o", dir + "/coarse.msh"})
                .exit_code,
            0);
  // The machine's own memory: 1e9 triangles (about 150 GB) cannot fit on the test machines.
  auto huge = run_cli({testing::shared_case("naca0012_f5.geo"), "--size-factor", "0.001", "--max-elements", "1e12",
                       "-o", dir + "/huge.msh"});
  EXPECT_EQ(huge.exit_code, 2) << huge.err;
  EXPECT_NE(huge.err.find("available on this machine"), std::string::npos) << huge.err;
}

// --threads: the same bytes with any number of workers.
TEST(Cli, ThreadsGiveTheSameBytes) {
  std::string dir = testing::temp_dir("cli-threads");
  std::string input = testing::source_path("examples/three_surfaces.geo");
  ASSERT_EQ(run_cli({input, "--threads", "1", "-q", "--binary", "-o", dir + "/one.msh"}).exit_code, 0);
  ASSERT_EQ(run_cli({input, "--threads", "2", "-q", "--binary", "-o", dir + "/two.msh"}).exit_code, 0);
  EXPECT_EQ(read_text(dir + "/one.msh"), read_text(dir + "/two.msh"));
  EXPECT_EQ(run_cli({input, "--threads", "-1"}).exit_code, 2);
  // One surface of about 8,000 vertices: two blocks of the smoothing, which run on the threads.
  std::string naca = testing::shared_case("naca0012_f5.geo");
  for (const char* n : {"1", "3"}) {
    ASSERT_EQ(run_cli({naca, "--size-factor", "0.25", "--threads", n, "-q", "--binary", "-o", dir + "/naca" + n + ".msh"})
                  .exit_code,
              0);
  }
  EXPECT_EQ(read_text(dir + "/naca1.msh"), read_text(dir + "/naca3.msh"));
}

// Stage 2 in pieces (--piece-triangles): the report counts them, and the bytes are the same on any
// number of threads; a negative count is a usage error.
TEST(Cli, PiecesGiveTheSameBytesWhateverTheThreads) {
  std::string dir = testing::temp_dir("cli-pieces");
  std::string naca = testing::shared_case("naca0012_f5.geo");
  for (const char* n : {"1", "2"}) {
    ASSERT_EQ(run_cli({naca, "--size-factor", "0.5", "--piece-triangles", "500", "--threads", n, "-q", "--binary",
                       "--report", dir + "/r" + n + ".json", "-o", dir + "/p" + n + ".msh"})
                  .exit_code,
              0);
  }
  EXPECT_EQ(read_text(dir + "/p1.msh"), read_text(dir + "/p2.msh"));
  // About 3,900 triangles: pieces of at least 500 make four.
  EXPECT_NE(read_text(dir + "/r1.json").find("\"front_pieces\": 4,"), std::string::npos) << read_text(dir + "/r1.json");
  auto bad = run_cli({naca, "--piece-triangles", "-1", "-o", dir + "/bad.msh"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--piece-triangles"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/bad.msh"));
}

// The size expression as machine code (the default on x86-64) and interpreted
// (FRONTMESH_NATIVE_EXPRESSIONS=0): the same bytes.
TEST(Cli, NativeExpressionsGiveTheSameBytes) {
  std::string dir = testing::temp_dir("cli-native");
  for (const char* name : {"naca0012_f5.geo", "naca0012_f6.geo"}) {
    const std::string input = testing::shared_case(name);
    ASSERT_EQ(run_cli({input, "-q", "--binary", "-o", dir + "/native.msh"}).exit_code, 0);
    ::setenv("FRONTMESH_NATIVE_EXPRESSIONS", "0", 1);
    const auto interpreted = run_cli({input, "-q", "--binary", "-o", dir + "/interpreted.msh"});
    ::unsetenv("FRONTMESH_NATIVE_EXPRESSIONS");
    ASSERT_EQ(interpreted.exit_code, 0);
    EXPECT_EQ(read_text(dir + "/native.msh"), read_text(dir + "/interpreted.msh")) << name;
  }
}

}  // namespace
}  // namespace frontmesh
