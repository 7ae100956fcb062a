// What a tet mesh lacks of a surface: missing triangles and edges.
#pragma once

#include <vector>

#include "lastresort/types.h"

namespace lastresort {

// Indices into `surface` of the triangles that are not faces of `tets`
// (compared by vertex triple, orientation ignored), ascending.
std::vector<Index> missing_faces(TetsView tets, const std::vector<Tri>& surface);

// Edges of `surface` (sorted pairs, each once, ascending) that are not edges of `tets`.
std::vector<Edge> missing_edges(TetsView tets, const std::vector<Tri>& surface);

}  // namespace lastresort
