// A multi-material surface is often given as each material's own closed
// surface: every interface triangle then comes twice, once from each side, in
// opposite orientations. The recovery takes each such pair as one interface
// triangle of Θ and reports in the caller's triangle numbering.
#pragma once

#include <array>
#include <vector>

#include "lastresort/errors.h"
#include "lastresort/types.h"

namespace lastresort::internal {

struct SurfaceTwins {
  // Θ: the input, or, when it has pairs, the input without the second copy of each.
  const std::vector<Tri>& triangles() const { return pairs > 0 ? merged : *input; }
  // Θ face f's input index (the first copy), and the other copy's, or -1.
  Index kept(Index f) const { return pairs > 0 ? merged_kept[f] : f; }
  Index twin(Index f) const { return pairs > 0 ? merged_twin[f] : -1; }
  Index copies(Index f) const { return twin(f) >= 0 ? 2 : 1; }
  bool any() const { return pairs > 0; }
  // The input triangles of these Θ faces (both copies of a pair), ascending.
  std::vector<Index> to_input(const std::vector<Index>& faces) const;
  // `e` with its triangle indices (ElementKind::face) in the input numbering;
  // other errors unchanged.
  Error to_input(const Error& e) const;

  const std::vector<Tri>* input = nullptr;
  Index pairs = 0;
  // Only with pairs (else Θ is the input itself, not copied):
  std::vector<Tri> merged;
  std::vector<Index> merged_kept, merged_twin;
};

// Triangles repeating a vertex triple, among those with `usable` set (each with
// three distinct vertices). With `twins_allowed`, a triple given exactly twice
// in opposite orientations is a twin pair, not a duplicate.
struct SurfaceRepeats {
  std::vector<Index> duplicates;              // every copy after the first, ascending
  std::vector<std::array<Index, 2>> twins;    // (first copy, second copy), by first copy
};
SurfaceRepeats find_repeats(const std::vector<Tri>& surface, const std::vector<char>& usable,
                            bool twins_allowed);

// Pairs of triangles with the same three distinct vertices in opposite
// orientations, each pair appearing nowhere else, become one triangle (the
// first copy, with its orientation); the order of the rest is kept, and a
// surface without pairs is Θ as it is. Other repeats stay, for the surface
// check to refuse as duplicates. `surface` must outlive the result.
SurfaceTwins merge_surface_twins(const std::vector<Tri>& surface);

}  // namespace lastresort::internal
