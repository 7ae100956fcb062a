#include "internal/input_mesh.h"

#include <algorithm>
#include <string>

#include "internal/huge_pages.h"
#include "internal/carving.h"
#include "lastresort/errors.h"
#include "lastresort/tet_mesh.h"
#include "lastresort/validate.h"

namespace lastresort::internal {

namespace {

std::vector<std::vector<Index>> as_elements(const std::vector<Index>& ids) {
  std::vector<std::vector<Index>> out;
  for (Index i : ids) out.push_back({i});
  return out;
}

// The tets with one of `faces` (sorted vertex triples) as a face, ascending.
std::vector<Index> tets_with_faces(TetsView tets, std::vector<Tri> faces) {
  for (Tri& f : faces) f = sorted_face(f);
  std::sort(faces.begin(), faces.end());
  std::vector<Index> out;
  for (Index t = 0; t < static_cast<Index>(tets.size()); ++t)
    for (int i = 0; i < 4; ++i) {
      const Tri f = sorted_face({tets[t][kTetFaces[i][0]], tets[t][kTetFaces[i][1]],
                                 tets[t][kTetFaces[i][2]]});
      if (std::binary_search(faces.begin(), faces.end(), f)) {
        out.push_back(t);
        break;
      }
    }
  return out;
}

}  // namespace

void require_conforming_mesh(PointsView points, TetsView tets, const char* who,
                             std::vector<std::array<Index, 4>>* adjacency,
                             KnownCrossings* boundary) {
  if (adjacency) reserve_huge(*adjacency, work_mesh_capacity(tets.size()), tets.size());
  const ValidationReport r = validate_with_adjacency(points, tets, {}, {}, adjacency, nullptr, boundary);
  const std::string prefix = std::string(who) + ": ";
  if (!r.non_positive_tets.empty())
    throw Error(ErrorCode::invalid_mesh,
                prefix + std::to_string(r.non_positive_tets.size()) +
                    " input tet(s) are not positively oriented (inverted or flat), first: tet " +
                    std::to_string(r.non_positive_tets.front()),
                ElementKind::tet, as_elements(r.non_positive_tets));
  if (!r.overshared_faces.empty() || !r.misoriented_faces.empty()) {
    std::vector<Tri> faces = r.overshared_faces;
    faces.insert(faces.end(), r.misoriented_faces.begin(), r.misoriented_faces.end());
    const std::vector<Index> bad = tets_with_faces(tets, faces);
    throw Error(ErrorCode::invalid_mesh,
                prefix + "the tets do not conform: " + std::to_string(r.overshared_faces.size()) +
                    " face(s) in more than two tets, " +
                    std::to_string(r.misoriented_faces.size()) +
                    " shared by two tets on the same side; first tet " + std::to_string(bad.front()),
                ElementKind::tet, as_elements(bad));
  }
  if (!r.overlapping_tets.empty())
    throw Error(ErrorCode::invalid_mesh,
                prefix + "parts of the tet mesh overlap (the mesh boundary winds twice around tet " +
                    std::to_string(r.overlapping_tets.front()) + ")",
                ElementKind::tet, as_elements(r.overlapping_tets));
}

}  // namespace lastresort::internal
