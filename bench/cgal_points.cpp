// Peer figure for bench/compare.py: CGAL's Delaunay_triangulation_2 (exact predicates, inexact
// constructions; the range insert sorts the points spatially first) on the points of a Triangle
// .node file, such as the one `frontmesh case.geo -o case.node` writes. Reading the file is not
// timed.
//
//   cgal_points FILE.node [REPEATS]   prints: points, best seconds, median seconds (wall clock)
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel>;
using Point = Kernel::Point_2;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE.node [REPEATS]\n", argv[0]);
    return 2;
  }
  int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", argv[1]);
    return 2;
  }
  // Header: <#points> <dimension> <#attributes> <#markers>; then: index x y [attributes] [marker].
  std::string line;
  std::size_t count = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream header(line);
    header >> count;
    break;
  }
  std::vector<Point> points;
  points.reserve(count);
  while (points.size() < count && std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    long index;
    double x, y;
    row >> index >> x >> y;
    points.emplace_back(x, y);
  }
  std::vector<double> times;
  std::size_t faces = 0;
  for (int r = 0; r < repeats; ++r) {
    auto start = std::chrono::steady_clock::now();
    Delaunay dt(points.begin(), points.end());
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    faces = dt.number_of_faces();
  }
  std::sort(times.begin(), times.end());
  std::printf("%zu %.6f %.6f %zu\n", points.size(), times.front(), times[times.size() / 2], faces);
  return 0;
}
