// fill_cavity for the library's own cavities, cut from a valid tet mesh.
#pragma once

#include <vector>

#include "lastresort/cavity_search.h"

namespace lastresort::internal {

// fill_cavity(points, shell, constraints, free_points, options) for a shell
// that is the boundary of tets of a valid mesh with no edge in more than two
// of its faces (Cavity::closed_manifold) and constraints that are other faces
// of the mesh or triangles that are not faces of it: closed, edge-manifold,
// consistently oriented, no triangle twice. Those checks (two sorts per
// search; a tenth of the improvement's time) are skipped; indices and
// coordinates are still checked.
CavityResult fill_mesh_cavity(PointsView points, const std::vector<Tri>& shell,
                              const std::vector<Tri>& constraints,
                              const std::vector<Index>& free_points,
                              const CavityOptions& options);

}  // namespace lastresort::internal
