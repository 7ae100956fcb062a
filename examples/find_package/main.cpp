// Tetrahedralizes the eight corners of a cube plus its centre, checks the result
// with the exact validator against the cube's surface, and prints a line.
#include <cstdio>
#include <vector>

#include <lastresort/delaunay.h>
#include <lastresort/validate.h>

int main() {
  using namespace lastresort;
  std::vector<Point> points;
  for (int i = 0; i < 8; ++i) points.push_back({double(i & 1), double((i >> 1) & 1), double(i >> 2)});
  points.push_back({0.5, 0.5, 0.5});
  const DelaunayResult result = delaunay(view(points));
  const ValidationReport report = validate(view(points), result.tets, {});
  std::printf("%zu tets, %s\n", result.tets.size(), report.summary().c_str());
  return report.valid() ? 0 : 1;
}
