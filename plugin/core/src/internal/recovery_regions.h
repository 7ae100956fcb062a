// Regions of a mesh separated by Θ, and which side of Θ a tet is on.
#pragma once

#include <vector>

#include "internal/carving.h"

namespace lastresort::internal {

struct Regions {
  std::vector<Index> of_slot;   // region id per tet slot (-1 for dead slots)
  std::vector<char> exterior;   // per region: outside Θ (to be dropped)
  // Per region: it has tets inside a Θ triangle *and* reaches the exterior, so
  // Θ leaks (unrecovered triangles): its tets need classifying one by one.
  std::vector<char> leaky;
  Index count = 0;
};

// Flood fill over face adjacency across faces that are not Θ triangles. A region
// is exterior when it has no tet on the inner side of an (outward) Θ triangle,
// when (`boundary_is_exterior`) it reaches a mesh boundary face that is not on Θ, or when one of its tets
// uses a point index >= `first_ghost` (temporary hull-path points). Region ids
// follow the smallest tet slot (deterministic).
Regions flood_regions(const WorkMesh& mesh, const std::vector<Tri>& surface, Index first_ghost,
                      bool boundary_is_exterior);

// For each tet: is it inside Θ? Decided exactly by a ray from a representable
// point strictly inside the tet (checked with point_in_tet) to a point beyond the
// bounding box, summing the signed crossings of Θ's outward triangles (inside iff
// the sum is positive, which handles nested shells and interface triangles given
// once). A ray that touches an edge or vertex of Θ is replaced by another one. A
// tet with no representable interior point found (an extreme sliver) takes the
// answer of a face neighbour across a non-Θ face, or outside.
std::vector<char> inside_by_rays(PointsView points, TetsView tets,
                                 const std::vector<Tri>& surface);

}  // namespace lastresort::internal
