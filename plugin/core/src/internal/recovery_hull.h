// The hull path's preparation: is Γ's boundary its convex hull, and the ghost
// pyramids that make Θ triangles lying on flat hull facets interior faces.
#pragma once

#include "internal/carving.h"

namespace lastresort::internal {

// True when the boundary of the mesh is one connected closed surface that is
// locally convex at every edge (exact orient3d). A connected, closed, embedded,
// locally convex surface bounds a convex body, so the mesh then covers the convex
// hull of its vertices.
bool boundary_is_convex(const WorkMesh& mesh);

// For every flat facet of the boundary made of two or more coplanar boundary
// faces, appends one ghost point just outside the facet and cones the facet's
// faces to it (each cone tet checked positive exactly). The cones of distinct
// facets of a convex body lie in disjoint normal prisms. Ghost tets are
// temporary: the caller drops every tet with a vertex >= the first ghost index.
// Returns the number of ghost points added.
Index add_hull_pyramids(WorkMesh& mesh);

}  // namespace lastresort::internal
