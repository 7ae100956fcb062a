// Exact geometric predicates with a floating-point filter.
//
// Each predicate first evaluates its determinant of coordinate differences in
// double precision and accepts the sign when |det| exceeds Shewchuk's a-priori
// error bound (a constant times the permanent, i.e. the same expression over
// absolute values); only when the sign is not certified does it fall back to
// exact expansion arithmetic (two-sum/two-product expansions after Shewchuk
// 1997, written for this project), on the exactly represented differences,
// or to plain 64-bit-limb integers when all coordinates lie on one binary
// grid of 62 bits (grids and other regular inputs).
// The result is the exact sign of the determinant for the given doubles.
// (src/internal/predicates_inline.h has the same filters inline for hot loops.) The translation unit is compiled with
// -ffp-contract=off: a fused multiply-add would change rounding and void the
// error bounds.
//
// All point arguments are 3 doubles (x, y, z) unless said otherwise.
//
// Range of exactness: no intermediate value may overflow or underflow. This
// holds when every coordinate is 0 or has magnitude in [2^-100, 2^100]
// (then all exact intermediate quantities are multiples of 2^-760 and below
// 2^520). Outside that range the result may be wrong; NaN/inf are not allowed.
#pragma once

#include "lastresort/types.h"

namespace lastresort {

// Sign of det[b-a, c-a, d-a]: +1 when d is on the side of (a,b,c) that the
// right-hand normal (b-a)×(c-a) points to (so the tet (a,b,c,d) is positive),
// -1 on the other side, 0 when the four points are coplanar.
int orient3d(const double* a, const double* b, const double* c, const double* d);

// Sign of det[b-a, c-a] for 2D points (2 doubles each): +1 counter-clockwise.
int orient2d(const double* a, const double* b, const double* c);

// orient2d of the projections of 3D points onto the coordinate plane that
// drops `axis` (0, 1 or 2), with the orientation of the remaining axes in
// cyclic order ((y,z) for axis 0, (z,x) for 1, (x,y) for 2), so that for a
// triangle whose normal has a positive `axis` component, counter-clockwise
// seen from +axis gives +1.
int orient2d_projected(const double* a, const double* b, const double* c, int axis);

// The axis (0, 1, 2) along which the normal of triangle (a,b,c) has its
// largest absolute component, decided exactly (ties go to the lowest axis);
// for a degenerate (collinear) triangle, the lowest axis whose removal leaves
// the projected points not all coincident (so a segment projects to a
// segment); 0 when the three points are identical.
int dominant_axis(const double* a, const double* b, const double* c);

// +1 when e lies strictly inside the circumsphere of the tet (a,b,c,d),
// -1 strictly outside, 0 on it. The sign is given for a positively oriented
// tet (orient3d(a,b,c,d) > 0); for a negative tet it is flipped.
int insphere(const double* a, const double* b, const double* c, const double* d, const double* e);

// insphere with a symbolic perturbation that never returns 0 for five points
// that are not all coplanar: point k is lifted by eps^(N - id_k) in the
// paraboloid, so ties are broken consistently by the ids (e.g. input indices).
// Requires orient3d(a,b,c,d) != 0 and distinct ids.
// Rule: when insphere(a,b,c,d,e) == 0, take the points in decreasing id order;
// for the first point k whose removal leaves four non-coplanar points, the
// answer is -orient3d(others in order) if k is a, c or e, +orient3d(others)
// if k is b or d (the sign of that point's lift cofactor). The perturbed
// lifted determinant is an alternating function of the five (point, id)
// pairs, so it is a genuine lifting (a regular triangulation with
// infinitesimal weights): Delaunay built with it is unique and consistent.
// In particular, with the largest id on e, e is "outside" (-1) a positive
// tet when cospherical: points with larger ids are lifted higher.
int insphere_sos(const double* a, const double* b, const double* c, const double* d,
                 const double* e, Index id_a, Index id_b, Index id_c, Index id_d, Index id_e);

// How often the exact fallback ran since the process started (for benchmarks
// that check the filter almost never fails). Counts orient3d and insphere
// calls, including those made inside insphere_sos and the intersection tests:
// the calling thread's, plus those of the library's worker threads, which are
// added when they finish (so after any call that used several threads).
// Calls made on other threads of the program count for those threads only.
// Diagnostic only.
struct PredicateCounters {
  long long orient3d_calls, orient3d_exact, insphere_calls, insphere_exact;
};
PredicateCounters predicate_counters();

}  // namespace lastresort
