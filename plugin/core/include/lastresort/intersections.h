// Exact intersection and containment tests built on the predicates.
// Each classifies a proper crossing apart from mere touching, so callers can
// allow shared vertices/edges (conforming contact) and reject real overlap.
// All point arguments are 3 doubles; all decisions are exact.
#pragma once

#include "lastresort/types.h"

namespace lastresort {

// Where a point lies relative to a closed tetrahedron (either orientation;
// a degenerate, zero-volume tet has no interior and gives boundary/outside).
enum class Containment { outside, boundary, interior };

Containment point_in_tet(const double* p, const double* a, const double* b, const double* c,
                         const double* d);

// Where a point lies relative to a closed triangle that it is coplanar with:
// interior (open triangle), boundary (on an edge or a vertex), outside.
// Precondition: orient3d(a,b,c,p) == 0 (not checked; for a nondegenerate triangle
// the answer is then that of p's projection along the dominant axis); degenerate
// triangles give boundary (p on their segment/point hull, checked exactly in 3D)
// or outside.
Containment point_in_coplanar_triangle(const double* p, const double* a, const double* b,
                                       const double* c);

// How two closed simplices meet.
//   disjoint: no common point.
//   touching: they share points, but only in a way a conforming mesh allows or that
//             does not enter either open interior (a common vertex, a point on an edge,
//             an edge lying along the other's boundary...). See each function.
//   crossing: the intersection contains a point of the (relative) interior of both.
enum class Contact { disjoint, touching, crossing };

// Closed segment pq against closed triangle abc.
//   crossing: the open segment meets the open triangle (transversally in one point,
//             or, when coplanar, the open segment passes through the open triangle).
//   touching: they meet, but not interior to interior (an endpoint on the triangle,
//             the segment through an edge or vertex of the triangle, ...).
// A degenerate triangle (collinear or coincident vertices) and a zero-length
// segment have empty interiors: with either, the answer is touching or disjoint.
Contact segment_triangle(const double* p, const double* q, const double* a, const double* b,
                         const double* c);

// Closed triangle abc against closed triangle def.
//   crossing: the open triangles share a point, or an open edge of one passes
//             through the open interior of the other (a real intersection that a
//             conforming surface cannot have). Identical triangles (in any vertex
//             order) and coplanar triangles folded onto each other across a shared
//             edge are crossing.
//   touching: they meet only along boundaries (shared vertices, a shared edge, a
//             vertex on an edge...), which is what neighbouring triangles of a
//             surface do when they share vertices or an edge. Collinear edges that
//             overlap only partly, and edges crossing at a single point of two
//             non-coplanar triangles, are touching too.
// Works for coplanar and non-coplanar pairs. A degenerate (collinear) triangle has
// no open interior, but its open edges count: a needle through the other
// triangle's interior is crossing.
Contact triangle_triangle(const double* a, const double* b, const double* c, const double* d,
                          const double* e, const double* f);

// True when the closed triangle abc meets the open interior of tetrahedron pqrs
// (either orientation; a flat tet has no interior and gives false). A
// degenerate triangle counts as its point set (a segment or a point), so a
// needle through the tet is true. Sharing vertices, edges or a face with the
// tet is false unless some point of the triangle is strictly inside.
bool triangle_meets_open_tet(const double* a, const double* b, const double* c, const double* p,
                             const double* q, const double* r, const double* s);

// True when two coplanar triangles have overlapping open interiors (share an
// area), as when a new tet face lies on an existing front face without being
// identical to it. Triangles that are not coplanar, or degenerate (zero area),
// give false; identical triangles (any vertex order) give true.
bool coplanar_triangles_overlap(const double* a, const double* b, const double* c, const double* d,
                                const double* e, const double* f);

}  // namespace lastresort
