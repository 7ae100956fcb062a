// A multi-material surface is often given as each material's own closed
// surface: every interface triangle then comes twice, once from each side, in
// opposite orientations. The recovery takes each such pair as one interface
// triangle of Θ and reports in the caller's triangle numbering.
#pragma once

#include <vector>

#include "lastresort/errors.h"
#include "lastresort/types.h"

namespace lastresort::internal {

struct SurfaceTwins {
  std::vector<Tri> merged;          // the input with the second copy of each pair left out
  std::vector<Index> kept;          // merged face → its input index (the first copy)
  std::vector<Index> twin;          // merged face → the other copy's input index, or -1

  bool any() const { return pairs > 0; }
  Index copies(Index merged_face) const { return twin[merged_face] >= 0 ? 2 : 1; }
  // The input triangles of these merged faces (both copies of a pair), ascending.
  std::vector<Index> to_input(const std::vector<Index>& merged_faces) const;
  // `e` with its triangle indices (ElementKind::face) in the input numbering;
  // other errors unchanged.
  Error to_input(const Error& e) const;

  Index pairs = 0;  // pairs taken as one
};

// Pairs of triangles with the same three distinct vertices in opposite
// orientations, each pair appearing nowhere else, become one triangle (the
// first copy, with its orientation); the order of the rest is kept, so a
// surface without pairs is returned unchanged. Other repeats stay, for the
// surface check to refuse as duplicates.
SurfaceTwins merge_surface_twins(const std::vector<Tri>& surface);

}  // namespace lastresort::internal
