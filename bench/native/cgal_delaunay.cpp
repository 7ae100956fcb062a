// CGAL's 3D Delaunay triangulation on the points of a raw file (n x 3
// float64, as numpy's tofile writes them), for bench/delaunay.py: the
// reference implementation compiled natively, so that its figure does not
// include a binding's per-point overhead.
//
//   cgal_delaunay POINTS.f64 REPEAT
//
// Prints one JSON line: the best wall time of REPEAT constructions (range
// insertion, which sorts the points spatially itself; reading the file and
// building the Point_3 objects are not timed) and the finite cell count.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangulation = CGAL::Delaunay_triangulation_3<Kernel>;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s POINTS.f64 REPEAT\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary | std::ios::ate);
  const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : -1;
  if (size < 0 || size % (3 * sizeof(double)) != 0) {
    std::fprintf(stderr, "%s: not a readable file of n x 3 doubles\n", argv[1]);
    return 1;
  }
  std::vector<double> xyz(static_cast<std::size_t>(size) / sizeof(double));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(xyz.data()), size)) {
    std::fprintf(stderr, "%s: read failed\n", argv[1]);
    return 1;
  }
  std::vector<Kernel::Point_3> points;
  points.reserve(xyz.size() / 3);
  for (std::size_t i = 0; i < xyz.size(); i += 3) points.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);

  const int repeat = std::max(1, std::atoi(argv[2]));
  double best = 0;
  std::size_t cells = 0;
  for (int r = 0; r < repeat; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const Triangulation triangulation(points.begin(), points.end());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r == 0 || seconds < best) best = seconds;
    cells = triangulation.number_of_finite_cells();
  }
  std::printf("{\"seconds\": %.9g, \"cells\": %zu}\n", best, cells);
  return 0;
}
