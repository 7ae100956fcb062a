// Winding numbers of triangle sets at points inside tets, decided exactly.
#pragma once

#include <climits>
#include <vector>

#include "lastresort/types.h"

namespace lastresort::internal {

inline constexpr int kUndecidedWinding = INT_MIN;

// For each tet: the signed number of `surface` triangles crossed by a ray from
// a representable point strictly inside the tet (checked with point_in_tet) to
// a point beyond the bounding box; +1 per triangle whose positive (outward)
// side the ray leaves toward. For closed outward shells that is the number of
// shells around the point. A ray touching an edge or vertex of a triangle is
// replaced by another one; kUndecidedWinding when no representable interior
// point or clean ray was found (an extreme sliver).
std::vector<int> tet_windings(PointsView points, TetsView tets,
                              const std::vector<Tri>& surface);

}  // namespace lastresort::internal
