// The part of a cavity on one side of the surface triangles inside it. Every
// fill of a cavity keeps those triangles as faces (they are constraints), so
// a fill is a fill of each part that they wall off, side by side: a missing
// triangle can be recovered in the cavity exactly when it can in the part it
// lies in, whose search is far smaller. (On a folded surface, a grown cavity
// often spans several sheets of it.)
#pragma once

#include <cstddef>
#include <vector>

#include "internal/carving.h"
#include "internal/face_index.h"

namespace lastresort::internal {

// The tets of `cavity` (sorted, as in Cavity::tets) reached from `seeds`
// through faces shared by two cavity tets that are not triangles of `walls`,
// ascending, in `reached`. Returns false, leaving `reached` unspecified, when
// they are every tet of the cavity (or none: no seed is in it).
bool walled_part(const WorkMesh& mesh, const Cavity& cavity, const FaceIndex& walls,
                 const Index* seeds, std::size_t seed_count, std::vector<Index>& reached);

}  // namespace lastresort::internal
