#include "internal/winding.h"

#include <algorithm>
#include <cmath>

#include "lastresort/intersections.h"
#include "lastresort/predicates.h"

namespace lastresort::internal {

std::vector<int> tet_windings(PointsView points, TetsView tets,
                              const std::vector<Tri>& surface) {
  std::vector<int> winding(tets.size(), kUndecidedWinding);
  if (points.count == 0) return winding;
  if (surface.empty()) {
    std::fill(winding.begin(), winding.end(), 0);
    return winding;
  }
  // The box of the triangles and the tets only: callers pass a few tets and one
  // shell of a large mesh, and a scan of every point per call added up.
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) lo[a] = hi[a] = points[surface[0][0]][a];
  auto grow = [&](Index v) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], points[v][a]);
      hi[a] = std::max(hi[a], points[v][a]);
    }
  };
  for (const Tri& t : surface)
    for (Index v : t) grow(v);
  for (const Tet& t : tets)
    for (Index v : t) grow(v);
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1.0});
  const double far_x = hi[0] + extent;

  // A grid over (y, z) of the triangles' boxes: an axis ray (+x) meets only the
  // triangles of its cell.
  const Index F = static_cast<Index>(surface.size());
  const int G = std::max(1, std::min(256, static_cast<int>(std::sqrt(F / 2.0))));
  const double cy = (hi[1] - lo[1]) / G, cz = (hi[2] - lo[2]) / G;
  auto cell = [&](double v, double base, double size) {
    if (!(size > 0)) return 0;
    int c = static_cast<int>((v - base) / size);
    return std::clamp(c, 0, G - 1);
  };
  // Stored compactly (cells' triangle lists back to back, each ascending): the
  // grid of a large shell holds millions of entries. For a few tets (the
  // callers' usual case: a handful of samples against a whole shell) one scan
  // of the triangles per ray is cheaper than building it; both test the
  // triangles whose closed (y, z) box holds the ray, the only ones it can meet.
  const bool use_grid = tets.size() > 8;
  std::vector<double> tri_xmax(use_grid ? F : 0);
  auto cell_range = [&](Index f, int range[4]) {
    double ylo = 1e300, yhi = -1e300, zlo = 1e300, zhi = -1e300;
    for (Index v : surface[f]) {
      ylo = std::min(ylo, points[v][1]);
      yhi = std::max(yhi, points[v][1]);
      zlo = std::min(zlo, points[v][2]);
      zhi = std::max(zhi, points[v][2]);
    }
    // Widen by one cell either side so that rounding in `cell` never loses a triangle.
    range[0] = std::max(0, cell(ylo, lo[1], cy) - 1), range[1] = std::min(G - 1, cell(yhi, lo[1], cy) + 1);
    range[2] = std::max(0, cell(zlo, lo[2], cz) - 1), range[3] = std::min(G - 1, cell(zhi, lo[2], cz) + 1);
  };
  std::vector<std::size_t> cell_start;
  std::vector<Index> cell_faces;
  if (use_grid) {
    cell_start.assign(static_cast<std::size_t>(G) * G + 1, 0);
    for (Index f = 0; f < F; ++f) {
      int r[4];
      cell_range(f, r);
      for (int y = r[0]; y <= r[1]; ++y)
        for (int z = r[2]; z <= r[3]; ++z) ++cell_start[static_cast<std::size_t>(y) * G + z + 1];
      double xmax = -1e300;
      for (Index v : surface[f]) xmax = std::max(xmax, points[v][0]);
      tri_xmax[f] = xmax;
    }
    for (std::size_t c = 1; c < cell_start.size(); ++c) cell_start[c] += cell_start[c - 1];
    cell_faces.resize(cell_start.back());
    std::vector<std::size_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (Index f = 0; f < F; ++f) {
      int r[4];
      cell_range(f, r);
      for (int y = r[0]; y <= r[1]; ++y)
        for (int z = r[2]; z <= r[3]; ++z) cell_faces[fill[static_cast<std::size_t>(y) * G + z]++] = f;
    }
  }

  // Adds triangle f's signed crossing of p→q to sum; false when the segment
  // touches it degenerately (then the ray is replaced).
  auto add_crossing = [&](const double* p, const double* q, Index f, int& sum) {
    const Tri& t = surface[f];
    const Contact c = segment_triangle(p, q, points[t[0]], points[t[1]], points[t[2]]);
    if (c == Contact::touching) return false;
    if (c == Contact::crossing) sum += orient3d(points[t[0]], points[t[1]], points[t[2]], q) > 0 ? 1 : -1;
    return true;
  };
  // The axis ray p→q (q = (far_x, p_y, p_z)): only the triangles whose closed
  // (y, z) box holds (p_y, p_z) and which reach x >= p_x can meet it, found
  // through the grid or by a scan.
  auto cast_axis = [&](const double* p, const double* q, int& sum) {
    sum = 0;
    if (use_grid) {
      const std::size_t c =
          static_cast<std::size_t>(cell(p[1], lo[1], cy)) * G + cell(p[2], lo[2], cz);
      for (std::size_t k = cell_start[c]; k < cell_start[c + 1]; ++k)
        if (tri_xmax[cell_faces[k]] >= p[0] && !add_crossing(p, q, cell_faces[k], sum)) return false;
      return true;
    }
    for (Index f = 0; f < F; ++f) {
      const double *u = points[surface[f][0]], *v = points[surface[f][1]], *w = points[surface[f][2]];
      if (std::max({u[0], v[0], w[0]}) < p[0]) continue;
      if (std::min({u[1], v[1], w[1]}) > p[1] || std::max({u[1], v[1], w[1]}) < p[1]) continue;
      if (std::min({u[2], v[2], w[2]}) > p[2] || std::max({u[2], v[2], w[2]}) < p[2]) continue;
      if (!add_crossing(p, q, f, sum)) return false;
    }
    return true;
  };
  // A tilted ray: every triangle.
  auto cast_all = [&](const double* p, const double* q, int& sum) {
    sum = 0;
    for (Index f = 0; f < F; ++f)
      if (!add_crossing(p, q, f, sum)) return false;
    return true;
  };

  static const double kWeights[5][4] = {
      {1, 1, 1, 1}, {2, 1, 1, 1}, {1, 2, 1, 1}, {1, 1, 2, 1}, {1, 1, 1, 2}};
  static const double kTilt[3][2] = {{0.3131, 0.1737}, {-0.2719, 0.4123}, {0.1171, -0.3607}};
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const Tet& tt = tets[t];
    for (int w = 0; w < 5 && winding[t] == kUndecidedWinding; ++w) {
      double p[3];
      const double total = kWeights[w][0] + kWeights[w][1] + kWeights[w][2] + kWeights[w][3];
      for (int a = 0; a < 3; ++a)
        p[a] = (kWeights[w][0] * points[tt[0]][a] + kWeights[w][1] * points[tt[1]][a] +
                kWeights[w][2] * points[tt[2]][a] + kWeights[w][3] * points[tt[3]][a]) /
               total;
      if (point_in_tet(p, points[tt[0]], points[tt[1]], points[tt[2]], points[tt[3]]) !=
          Containment::interior)
        continue;
      int sum = 0;
      double q[3] = {far_x, p[1], p[2]};
      bool ok = cast_axis(p, q, sum);
      for (int d = 0; d < 3 && !ok; ++d) {
        double q2[3] = {far_x, p[1] + kTilt[d][0] * extent, p[2] + kTilt[d][1] * extent};
        ok = cast_all(p, q2, sum);
      }
      if (!ok) continue;
      winding[t] = sum;
    }
  }
  return winding;
}

}  // namespace lastresort::internal
