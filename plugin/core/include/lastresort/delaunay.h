// Delaunay tetrahedralization of a point set.
#pragma once

#include <vector>

#include "lastresort/types.h"

namespace lastresort {

struct DelaunayOptions {
  // Randomized insertion order (BRIO over a Hilbert curve) uses this seed; the
  // output depends only on the points and the seed, never on timing or threads.
  unsigned seed = 0;
};

struct DelaunayResult {
  std::vector<Tet> tets;                 // #T×4, positively oriented, covering the convex hull
  // Input points whose coordinates repeat an earlier point's: pairs (duplicate, kept).
  // Duplicates are not used as vertices.
  std::vector<std::array<Index, 2>> duplicates;
};

// Delaunay tetrahedralization of points (#P×3). Every distinct point is a
// vertex. Degenerate inputs (cospherical, coplanar subsets) are resolved by a
// symbolic perturbation (insphere_sos), so the result is a valid Delaunay
// triangulation for every input in general or special position.
// Throws Error(non_finite) naming the points with NaN/inf coordinates, and
// Error(degenerate_input) when all points are coplanar (fewer than 4 affinely
// independent points).
// Also throws Error(invalid_argument) for fewer than 4 points, and when the
// nonzero coordinate magnitudes span more than 2^200 (naming the points with
// the smallest and the largest one): inputs are scaled internally by a power
// of two (exact) into the range where the predicates are exact.
// The symbolic perturbation depends on the point indices only, so the
// triangulation (as a set of tets) does not depend on options.seed; the seed
// only changes the insertion order and hence the order of the output tets.
DelaunayResult delaunay(PointsView points, const DelaunayOptions& options = {});

}  // namespace lastresort
