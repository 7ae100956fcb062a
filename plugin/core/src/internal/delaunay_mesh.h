// delaunay() with the mesh's adjacency, for callers inside the library that
// go on to work on the mesh (recover_delaunay): the triangulation knows every
// tet's neighbours, which a caller would otherwise rebuild from the tets.
#pragma once

#include <array>
#include <vector>

#include "lastresort/delaunay.h"

namespace lastresort::internal {

// delaunay(points, options); with `adjacency`, also each output tet's
// neighbours: entry i is the tet across the face opposite vertex i
// (kTetFaces[i]), or -1 on the convex hull.
DelaunayResult delaunay_with_adjacency(PointsView points, const DelaunayOptions& options,
                                       std::vector<std::array<Index, 4>>* adjacency);

}  // namespace lastresort::internal
