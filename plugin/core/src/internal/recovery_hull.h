// The hull path's preparation: is Γ's boundary its convex hull, and the ghost
// pyramids that make Θ triangles lying on flat hull facets interior faces.
#pragma once

#include "internal/carving.h"

namespace lastresort::internal {

// The boundary faces of a mesh and their edge adjacency.
struct BoundaryTopology {
  std::vector<Tri> faces;     // outward
  std::vector<FaceRef> refs;  // the tet face of each
  // For each face and each of its edges k (f[k], f[k+1]), the face across, or -1.
  std::vector<std::array<Index, 3>> across;
  bool closed_two_manifold = true;
};
BoundaryTopology boundary_topology(const WorkMesh& mesh);

// True when the boundary of the mesh is one connected closed surface that is
// locally convex at every edge (exact orient3d). A connected, closed, embedded,
// locally convex surface bounds a convex body, so the mesh then covers the convex
// hull of its vertices.
bool boundary_is_convex(const WorkMesh& mesh, const BoundaryTopology& boundary);
inline bool boundary_is_convex(const WorkMesh& mesh) {
  return boundary_is_convex(mesh, boundary_topology(mesh));
}

// For every flat facet of the boundary made of two or more coplanar boundary
// faces, appends one ghost point just outside the facet and cones the facet's
// faces to it (each cone tet checked positive exactly). The cones of distinct
// facets of a convex body lie in disjoint normal prisms. Ghost tets are
// temporary: the caller drops every tet with a vertex >= the first ghost index.
// Returns the number of ghost points added.
// `boundary` must be boundary_topology(mesh) of the mesh as it is now.
Index add_hull_pyramids(WorkMesh& mesh, const BoundaryTopology& boundary);
inline Index add_hull_pyramids(WorkMesh& mesh) {
  return add_hull_pyramids(mesh, boundary_topology(mesh));
}

}  // namespace lastresort::internal
