// The exact self-intersection search of check_surface, for callers that know
// more about the triangles: those that are faces of one valid tet mesh meet
// only in the vertices and edges they share, so pairs of them need no test.
#pragma once

#include <array>
#include <vector>

#include "internal/bvh.h"
#include "lastresort/types.h"

namespace lastresort::internal {

// The boxes of the triangles with solid[f] in a tree (item k is triangle
// ids[k]): the first half of the search below, which a caller can build
// ahead, e.g. beside the Delaunay, before it knows which triangles are faces.
struct SurfaceBoxTree {
  std::vector<Index> ids;
  BoxTree tree;
};
SurfaceBoxTree surface_box_tree(PointsView points, const std::vector<Tri>& surface,
                                const std::vector<char>& solid);

// The pairs (s, t), s < t, sorted, of triangles with solid[s] and solid[t]
// (non-degenerate, not duplicated) that meet in more than the vertices or the
// edge they share (check_surface's intersecting_pairs). With
// `faces_of_valid_mesh`, pairs of two triangles flagged there are not tested:
// the caller vouches that they are faces of one valid tet mesh. Exact.
std::vector<std::array<Index, 2>> surface_crossings(
    PointsView points, const std::vector<Tri>& surface, const std::vector<char>& solid,
    const std::vector<char>* faces_of_valid_mesh = nullptr);
// The same search over a tree that surface_box_tree built for `solid`.
std::vector<std::array<Index, 2>> surface_crossings(
    PointsView points, const std::vector<Tri>& surface, const SurfaceBoxTree& boxes,
    const std::vector<char>* faces_of_valid_mesh = nullptr);

}  // namespace lastresort::internal
