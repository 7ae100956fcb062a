// The cavity of fill_cavity, checked and renumbered into local vertex ids.
#pragma once

#include <array>
#include <vector>

#include "lastresort/types.h"

namespace lastresort::internal {

// Local vertex ids are positions in `global`, which is sorted, so local order
// equals global order and everything derived from it is deterministic.
struct CavityProblem {
  std::vector<Index> global;  // local id → caller's point index, ascending
  std::vector<double> xyz;    // 3 coordinates per local id, scaled by one power of two
                              // into the exact range (exact_range.h) when needed
  // The initial front: oriented faces (local ids) with the unfilled region on
  // the positive side of their right-hand normal. Shell triangles reversed,
  // every constraint triangle in both orientations.
  std::vector<std::array<Index, 3>> faces;
  std::vector<Index> free_points;  // local ids of free points not on shell or constraints

  Index size() const { return static_cast<Index>(global.size()); }
  const double* point(Index i) const { return xyz.data() + 3 * static_cast<std::size_t>(i); }
};

// Checks indices, degenerate and duplicate triangles, and that the shell is a
// closed, edge-manifold, consistently oriented surface; throws
// Error(invalid_argument) naming the offending faces or edges otherwise.
// `shell_of_mesh`: the caller vouches for the last two (a cavity cut from a
// valid mesh, Cavity::closed_manifold), whose checks are skipped.
// Fills `problem` in place (its vectors keep their memory: one per thread serves
// every search).
void make_cavity_problem(PointsView points, const std::vector<Tri>& shell,
                         const std::vector<Tri>& constraints,
                         const std::vector<Index>& free_points, CavityProblem& problem,
                         bool shell_of_mesh = false);

}  // namespace lastresort::internal
