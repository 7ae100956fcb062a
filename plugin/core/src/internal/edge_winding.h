// Tets that wind around one of their edges more than once.
#pragma once

#include <vector>

#include "lastresort/types.h"

namespace lastresort::internal {

// For each edge, the tets around it in the order their shared faces link them
// (a ring for an inner edge, a fan for a boundary edge) must turn one way and
// at most once around it: every positively oriented mesh that does not fold
// over itself does. Decided exactly (orient3d): the fan turns back, or passes
// again through the half-plane it started from. Returns the tets where that
// happens, ascending. `skip[t]` tets are ignored and every other tet must be
// positively oriented; faces shared by more than two tets must have been
// reported (and the check not run) before.
std::vector<Index> tets_folding_around_edges(PointsView points, const std::vector<Tet>& tets,
                                             const std::vector<char>& skip);

}  // namespace lastresort::internal
