// delaunay(): input checks, duplicate removal, insertion order (BRIO over a
// Hilbert curve), then incremental construction (internal/delaunay_triangulation).
#include "lastresort/delaunay.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "internal/exact_range.h"
#include "internal/delaunay_mesh.h"
#include "internal/delaunay_predicates.h"
#include "internal/delaunay_triangulation.h"
#include "internal/spatial_sort.h"
#include "lastresort/errors.h"
#include "lastresort/predicates.h"

namespace lastresort {
namespace {

void check_finite(PointsView points) {
  std::vector<std::vector<Index>> bad;
  for (Index i = 0; i < points.count; ++i) {
    const double* p = points[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) bad.push_back({i});
  }
  if (bad.empty()) return;
  std::string message = "delaunay: " + std::to_string(bad.size()) +
                        " point(s) with NaN or infinite coordinates, first: " +
                        std::to_string(bad.front().front());
  throw Error(ErrorCode::non_finite, message, ElementKind::vertex, std::move(bad));
}

bool same_point(const double* a, const double* b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

bool lexicographic_less(const double* a, const double* b) {
  if (a[0] != b[0]) return a[0] < b[0];
  if (a[1] != b[1]) return a[1] < b[1];
  return a[2] < b[2];
}

// Keeps the first occurrence (smallest index) of each coordinate triple, in
// Hilbert order. Equal points have equal keys, so only runs of equal keys
// (usually of length 1) need comparing.
std::vector<Index> remove_duplicates(PointsView points, const std::vector<std::uint64_t>& keys,
                                     std::vector<Index> order,
                                     std::vector<std::array<Index, 2>>& duplicates) {
  std::vector<Index> distinct;
  distinct.reserve(order.size());
  const std::size_t n = order.size();
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && keys[order[j]] == keys[order[i]]) ++j;
    if (j - i > 1) {
      std::sort(order.begin() + i, order.begin() + j, [&](Index a, Index b) {
        if (lexicographic_less(points[a], points[b])) return true;
        if (lexicographic_less(points[b], points[a])) return false;
        return a < b;
      });
    }
    Index kept = order[i];
    distinct.push_back(kept);
    for (std::size_t k = i + 1; k < j; ++k) {
      if (same_point(points[order[k]], points[kept])) {
        duplicates.push_back({order[k], kept});
      } else {
        kept = order[k];
        distinct.push_back(kept);
      }
    }
    i = j;
  }
  std::sort(duplicates.begin(), duplicates.end());
  return distinct;
}

bool collinear(const double* a, const double* b, const double* c) {
  for (int axis = 0; axis < 3; ++axis)
    if (orient2d_projected(a, b, c, axis) != 0) return false;
  return true;
}

// Moves three points to positions 1..3 so that positions 0..3 span a tet.
void choose_first_tet(PointsView points, std::vector<Index>& order) {
  const std::size_t n = order.size();
  const double* p0 = points[order[0]];
  const double* p1 = points[order[1]];
  std::size_t k2 = 2;
  while (k2 < n && collinear(p0, p1, points[order[k2]])) ++k2;
  if (k2 == n)
    throw Error(ErrorCode::degenerate_input,
                "delaunay: all " + std::to_string(n) + " distinct points are collinear");
  std::swap(order[2], order[k2]);
  const double* p2 = points[order[2]];
  std::size_t k3 = 3;
  while (k3 < n && orient3d(p0, p1, p2, points[order[k3]]) == 0) ++k3;
  if (k3 == n)
    throw Error(ErrorCode::degenerate_input,
                "delaunay: all " + std::to_string(n) + " distinct points are coplanar");
  std::swap(order[3], order[k3]);
}

}  // namespace

DelaunayResult delaunay(PointsView points, const DelaunayOptions& options) {
  return internal::delaunay_with_adjacency(points, options, nullptr);
}

DelaunayResult internal::delaunay_with_adjacency(PointsView points, const DelaunayOptions& options,
                                                 std::vector<std::array<Index, 4>>* adjacency) {
  if (points.count < 4 || points.data == nullptr)
    throw Error(ErrorCode::invalid_argument,
                "delaunay: at least 4 points are needed, got " + std::to_string(points.count));
  check_finite(points);
  const internal::ExactRangePoints in_range(points, "delaunay");
  points = in_range.view();

  DelaunayResult result;
  const std::vector<std::uint64_t> keys = internal::hilbert_keys(points);
  std::vector<Index> distinct =
      remove_duplicates(points, keys, internal::sort_by_key(keys), result.duplicates);
  if (distinct.size() < 4)
    throw Error(ErrorCode::degenerate_input,
                "delaunay: only " + std::to_string(distinct.size()) + " distinct points");

  std::vector<Index> order = internal::brio_order(distinct, options.seed);
  choose_first_tet(points, order);

  internal::DelaunayTriangulation triangulation(
      points, order, internal::filters_are_safe(points.data, 3 * std::int64_t{points.count}));
  triangulation.build();
  result.tets = triangulation.finite_tets(adjacency);
  return result;
}

}  // namespace lastresort
