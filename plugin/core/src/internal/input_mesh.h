// The checks every entry point taking a tet mesh makes on it first.
#pragma once

#include <vector>

#include "lastresort/types.h"

namespace lastresort::internal {

// Throws Error(invalid_mesh) naming the tets, prefixed by `who`: tets not
// positively oriented (inverted or flat), tets with a face that more than two
// tets share or that two tets share on the same side, and tets that another
// part of the mesh overlaps (validate.h). Indices must be in range already.
void require_conforming_mesh(PointsView points, const std::vector<Tet>& tets, const char* who);

}  // namespace lastresort::internal
