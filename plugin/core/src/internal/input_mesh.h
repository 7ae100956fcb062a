// The checks every entry point taking a tet mesh makes on it first.
#pragma once

#include <array>
#include <vector>

#include "lastresort/types.h"
#include "lastresort/validate.h"

namespace lastresort::internal {

// Triangles with their intersecting pairs found exactly (check_surface's
// intersecting_pairs, indices into `triangles`). A mesh whose boundary faces
// are all among these triangles has its boundary's crossings among these pairs
// (the same exact test on the same triangles), so the validator takes them
// from here instead of searching again.
struct KnownCrossings {
  std::vector<Tri> triangles;
  std::vector<std::array<Index, 2>> pairs;
};

// Throws Error(invalid_mesh) naming the tets, prefixed by `who`: tets not
// positively oriented (inverted or flat), tets with a face that more than two
// tets share or that two tets share on the same side, and tets that another
// part of the mesh overlaps (validate.h). Indices must be in range already.
// `adjacency`, when not null, receives the face adjacency found on the way
// (across the face opposite local vertex i: the neighbour tet, or -1 on the
// boundary), with room reserved for a WorkMesh to grow into (work_mesh_capacity).
// `boundary`, when not null, receives the mesh boundary and its crossings (for
// validating a result with the same boundary).
void require_conforming_mesh(PointsView points, TetsView tets, const char* who,
                             std::vector<std::array<Index, 4>>* adjacency = nullptr,
                             KnownCrossings* boundary = nullptr);

// validate() that also fills `adjacency` (when not null) as above: faces used by
// two tets from opposite sides link them, every other slot is -1. One face table
// serves both.
// `known`, when not null, are triangles without duplicates whose crossings are
// known: used when every mesh boundary face is one of them. `boundary`, when not
// null, receives the mesh boundary (outward faces) and its crossings, when the
// overlap test ran (a mesh without bad tets or faces); else it is left empty.
ValidationReport validate_with_adjacency(
    PointsView points, TetsView tets, const std::vector<Tri>& surface,
    const std::vector<Index>& materials, std::vector<std::array<Index, 4>>* adjacency,
    const KnownCrossings* known = nullptr, KnownCrossings* boundary = nullptr);

}  // namespace lastresort::internal
