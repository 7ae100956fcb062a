// improve_quality after its input checks, for a caller that has just
// validated the mesh itself: the recovery improves its own output with it.
#pragma once

#include <array>
#include <vector>

#include "internal/input_mesh.h"
#include "lastresort/improve.h"

namespace lastresort::internal {

// improve_quality(caller_points, tets, surface, materials, options) for a
// valid mesh: `points` are the caller's in the predicates' exact range
// (ExactRangePoints), `adjacency` is the mesh's face adjacency as
// validate_with_adjacency gives it, and `boundary` the mesh boundary with its
// crossings (the result keeps that boundary, so they serve its validation).
// The statistics use `caller_points`. `seconds` is this call's time.
ImproveResult improve_checked(PointsView points, PointsView caller_points,
                              TetsView tets,
                              std::vector<std::array<Index, 4>> adjacency,
                              const KnownCrossings& boundary, const std::vector<Tri>& surface,
                              const std::vector<Index>& materials, const ImproveOptions& options);

}  // namespace lastresort::internal
