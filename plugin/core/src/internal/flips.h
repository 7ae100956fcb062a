// The smallest cavity refills, found without the search. The two tets sharing
// a face (a bipyramid) and the three tets around an edge whose link is a
// triangle each have exactly two tetrahedralizations: the 2-3 and 3-2 flips
// swap one for the other. They are the cavity search's answer for those
// cavities whenever the search has one, so callers that know a cavity is one
// of them take the fill from here and insert it like any other fill
// (replace_cavity). Every decision is an exact orientation.
#pragma once

#include <array>

#include "internal/carving.h"
#include "lastresort/quality.h"

namespace lastresort::internal {

// A flip as a cavity (its tets, ascending) and the fill that replaces them.
struct Flip {
  std::array<Index, 3> old_tets{};
  int old_count = 0;
  std::array<Tet, 3> new_tets{};
  int new_count = 0;
};

// 2-3: tet t and the tet across its face opposite local vertex i become the
// three tets around the edge joining their apices. False when there is no tet
// across, or when a new tet would not be strictly positive (the segment
// between the apices must cross the shared face's open interior).
bool flip23(const WorkMesh& mesh, Index t, int i, Flip& flip);

// The 2-3 flip that creates edge ab: a tet of a's star whose face opposite a
// is shared with a tet whose fourth vertex is b. False when there is none or
// flip23 refuses it.
bool flip23_for_edge(const WorkMesh& mesh, Index a, Index b, Flip& flip);

// 3-2: the tets around edge xy, when there are exactly three, become the two
// tets on the triangle of their other vertices. False otherwise, or when the
// edge does not cross that triangle's open interior (a new tet would not be
// strictly positive, or the two would not cover the three).
bool flip32(const WorkMesh& mesh, Index x, Index y, Flip& flip);

// The worst quality of the fill's tets, counted as the cavity search counts
// them (fill_quality, cavity_geometry.h).
double worst_fill_quality(const WorkMesh& mesh, const Flip& flip, QualityMeasure measure);

// The flip's tets as a cavity: with the fill (new_tets), what replace_cavity
// inserts, as for any cavity refill.
Cavity flip_cavity(CavityBuilder& builder, const Flip& flip);

}  // namespace lastresort::internal
