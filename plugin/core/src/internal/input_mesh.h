// The checks every entry point taking a tet mesh makes on it first.
#pragma once

#include <array>
#include <vector>

#include "lastresort/types.h"
#include "lastresort/validate.h"

namespace lastresort::internal {

// Throws Error(invalid_mesh) naming the tets, prefixed by `who`: tets not
// positively oriented (inverted or flat), tets with a face that more than two
// tets share or that two tets share on the same side, and tets that another
// part of the mesh overlaps (validate.h). Indices must be in range already.
// `adjacency`, when not null, receives the face adjacency found on the way
// (across the face opposite local vertex i: the neighbour tet, or -1 on the
// boundary), with room reserved for a WorkMesh to grow into (work_mesh_capacity).
void require_conforming_mesh(PointsView points, const std::vector<Tet>& tets, const char* who,
                             std::vector<std::array<Index, 4>>* adjacency = nullptr);

// validate() that also fills `adjacency` (when not null) as above: faces used by
// two tets from opposite sides link them, every other slot is -1. One face table
// serves both.
// `surface_crossings`, when not null, are the intersecting pairs of `surface`
// (indices into it) as check_surface finds them on a surface without duplicate
// triangles. When every mesh boundary face is a surface triangle, the
// boundary's crossings are exactly those among its triangles (the same exact
// test on the same triangles), so they are taken from there instead of being
// searched again.
ValidationReport validate_with_adjacency(
    PointsView points, const std::vector<Tet>& tets, const std::vector<Tri>& surface,
    const std::vector<Index>& materials, std::vector<std::array<Index, 4>>* adjacency,
    const std::vector<std::array<Index, 2>>* surface_crossings = nullptr);

}  // namespace lastresort::internal
