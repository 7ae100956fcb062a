// Matching MeshLab's float32 vertices to a tet mesh's double points.
//
// MeshLab 2020.09 stores coordinates as float (MESHLAB_SCALAR=float), so a
// surface loaded there is the tet file's points rounded to float. Each vertex
// is matched to the tet point nearest to it among those within float rounding
// of it; the caller then works with the tet file's exact doubles.
#pragma once

#include <array>
#include <vector>

#include "lastresort/types.h"

namespace lastresort::meshlab {

using FloatPoint = std::array<float, 3>;

// For each vertex, the index of its tet point. A point p is within float
// rounding of v when |p_k - v_k| <= ulp(max |coordinate|) on every axis (twice
// the rounding error of a double → float conversion, allowing for a decimal
// text that was parsed straight to float). Throws Error(unmatched_vertex) naming
// the vertices with no such point, and the vertices that share one point.
std::vector<Index> match_vertices(const std::vector<FloatPoint>& vertices,
                                  const std::vector<Point>& points);

}  // namespace lastresort::meshlab
