#include "point_matching.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>

#include "lastresort/errors.h"

namespace lastresort::meshlab {
namespace {

// A hash grid of cell size 2·tol: the points within tol of a query lie in the
// 27 cells around it. Only lookups are done, so the map's order never shows.
struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.y) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.z) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

std::string first_few(const std::vector<std::vector<Index>>& elements) {
  std::string s;
  for (std::size_t i = 0; i < elements.size() && i < 5; ++i) s += (i ? ", " : "") + std::to_string(elements[i][0]);
  return s + (elements.size() > 5 ? ", ..." : "");
}

}  // namespace

std::vector<Index> match_vertices(const std::vector<FloatPoint>& vertices,
                                  const std::vector<Point>& points) {
  std::vector<std::vector<Index>> non_finite;
  for (std::size_t v = 0; v < vertices.size(); ++v)
    if (!std::all_of(vertices[v].begin(), vertices[v].end(), [](float c) { return std::isfinite(c); }))
      non_finite.push_back({static_cast<Index>(v)});
  if (!non_finite.empty()) {
    const std::string message = std::to_string(non_finite.size()) +
                                " surface vertices have NaN or infinite coordinates (vertices " +
                                first_few(non_finite) + ")";
    throw Error(ErrorCode::non_finite, message, ElementKind::vertex, std::move(non_finite));
  }
  double max_abs = 0;
  for (const Point& p : points)
    for (double c : p) max_abs = std::max(max_abs, std::abs(c));
  for (const FloatPoint& v : vertices)
    for (float c : v) max_abs = std::max(max_abs, std::abs(static_cast<double>(c)));
  const float top = static_cast<float>(max_abs);
  // One float ulp at the largest magnitude (at least the smallest normal's).
  const double tol = std::max(static_cast<double>(std::nextafter(top, std::numeric_limits<float>::infinity()) - top),
                              static_cast<double>(std::numeric_limits<float>::min()));
  const double cell = 2 * tol;
  auto key = [cell](const double* p) {
    return CellKey{static_cast<std::int64_t>(std::floor(p[0] / cell)),
                   static_cast<std::int64_t>(std::floor(p[1] / cell)),
                   static_cast<std::int64_t>(std::floor(p[2] / cell))};
  };
  std::unordered_map<CellKey, std::vector<Index>, CellHash> grid;
  grid.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) grid[key(points[i].data())].push_back(static_cast<Index>(i));

  std::vector<Index> match(vertices.size(), -1);
  std::vector<std::vector<Index>> unmatched;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const double q[3] = {vertices[v][0], vertices[v][1], vertices[v][2]};
    const CellKey c = key(q);
    double best = std::numeric_limits<double>::infinity();
    Index best_point = -1;
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({c.x + dx, c.y + dy, c.z + dz});
          if (it == grid.end()) continue;
          for (Index i : it->second) {
            const Point& p = points[i];
            double d2 = 0;
            bool close = true;
            for (int k = 0; k < 3; ++k) {
              const double d = p[k] - q[k];
              close = close && std::abs(d) <= tol;
              d2 += d * d;
            }
            // Ties go to the smaller index, independent of the cell order.
            if (close && (d2 < best || (d2 == best && i < best_point))) {
              best = d2;
              best_point = i;
            }
          }
        }
    if (best_point < 0) unmatched.push_back({static_cast<Index>(v)});
    match[v] = best_point;
  }
  if (!unmatched.empty()) {
    const std::string message = std::to_string(unmatched.size()) + " of " + std::to_string(vertices.size()) +
                                " surface vertices have no tet point within float rounding (vertices " +
                                first_few(unmatched) + "): the tet mesh was not made from this surface";
    throw Error(ErrorCode::unmatched_vertex, message, ElementKind::vertex, std::move(unmatched));
  }

  // Two vertices on one point: the layer has duplicated vertices (MeshLab's
  // "Remove Duplicate Vertices" merges them).
  std::vector<std::pair<Index, Index>> by_point;  // (point, vertex)
  by_point.reserve(match.size());
  for (std::size_t v = 0; v < match.size(); ++v) by_point.push_back({match[v], static_cast<Index>(v)});
  std::sort(by_point.begin(), by_point.end());
  std::vector<std::vector<Index>> shared;
  for (std::size_t i = 1; i < by_point.size(); ++i)
    if (by_point[i].first == by_point[i - 1].first) {
      if (shared.empty() || shared.back()[0] != by_point[i - 1].second) shared.push_back({by_point[i - 1].second});
      shared.push_back({by_point[i].second});
    }
  if (!shared.empty()) {
    std::sort(shared.begin(), shared.end());
    const std::string message = std::to_string(shared.size()) +
                                " surface vertices share a tet point with another vertex (vertices " +
                                first_few(shared) + "): remove duplicated vertices first";
    throw Error(ErrorCode::unmatched_vertex, message, ElementKind::vertex, std::move(shared));
  }
  return match;
}

}  // namespace lastresort::meshlab
