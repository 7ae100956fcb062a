// Basic types shared by every part of the core.
//
// Conventions, stated once for the whole library:
// - Points are #P×3 double arrays, row-major; a point index is an `Index`.
// - A tetrahedron (a,b,c,d) is *positively oriented* when
//       det[b-a, c-a, d-a] > 0,
//   i.e. d lies on the side of triangle (a,b,c) that its right-hand normal
//   (b-a)×(c-a) points to. Every tet the core returns is positively oriented.
// - The four faces of a positive tet, oriented outward (counter-clockwise seen
//   from outside), are kTetFaces[i] = face opposite local vertex i.
// - A closed surface triangle (i,j,k) is oriented outward: counter-clockwise
//   seen from outside, so its right-hand normal points out of the enclosed volume.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace lastresort {

using Index = std::int32_t;
using Point = std::array<double, 3>;
using Tri = std::array<Index, 3>;
using Tet = std::array<Index, 4>;
using Edge = std::array<Index, 2>;

// Local vertex indices of the outward-oriented face opposite vertex i of a positive tet.
inline constexpr std::array<std::array<int, 3>, 4> kTetFaces = {{
    {1, 2, 3},
    {0, 3, 2},
    {0, 1, 3},
    {0, 2, 1},
}};

// A read-only view of #P×3 row-major doubles, as numpy and std::vector<Point> both provide.
struct PointsView {
  const double* data = nullptr;
  Index count = 0;
  const double* operator[](Index i) const { return data + 3 * static_cast<std::int64_t>(i); }
};

inline PointsView view(const std::vector<Point>& points) {
  return {points.empty() ? nullptr : points.front().data(), static_cast<Index>(points.size())};
}

}  // namespace lastresort
