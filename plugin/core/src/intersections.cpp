// Exact intersection classification from orientation signs only.
//
// Two facts carry most of the reasoning:
// 1. Separation. Two convex polytopes have disjoint (relative) interiors iff
//    some plane/line separates them properly, and disjoint closures iff some
//    plane/line separates them strictly; in the plane, such a line can be taken
//    through an edge of one of them (edges of their Minkowski difference).
// 2. Side of a crossing point. If y1, y2 lie strictly on opposite sides of the
//    plane (u,v,w), the point X where segment y1y2 crosses that plane lies on
//    w's side of line uv (within the plane) with sign
//        orient3d(u,v,y1,y2) * sign of (y2 - y1) . normal(u,v,w),
//    because orient3d(u,v,y1,y2) = det[v-u, X-u, y2-y1] and only the normal
//    part of y2-y1 contributes. So points that exist only as constructions
//    (edge/plane crossings) are located without constructing them.
#include "lastresort/intersections.h"

#include "internal/predicates_inline.h"
#include "lastresort/predicates.h"

namespace lastresort {
namespace {

// orient3d with its filter inlined into these loops (same results).
inline int orient(const double* a, const double* b, const double* c, const double* d) {
  return internal::orient3d_inline(a, b, c, d);
}

bool same_point(const double* a, const double* b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

// Collinear (or coincident) in 3D: every coordinate projection is collinear.
bool collinear(const double* a, const double* b, const double* c) {
  return orient2d_projected(a, b, c, 0) == 0 && orient2d_projected(a, b, c, 1) == 0 &&
         orient2d_projected(a, b, c, 2) == 0;
}

// x on the closed segment pq (p == q allowed).
bool point_on_segment(const double* x, const double* p, const double* q) {
  if (!collinear(x, p, q)) return false;
  for (int k = 0; k < 3; ++k) {
    const double lo = p[k] < q[k] ? p[k] : q[k], hi = p[k] < q[k] ? q[k] : p[k];
    if (x[k] < lo || x[k] > hi) return false;
  }
  return true;
}

// An axis whose projection is injective on the line through the first two
// distinct points among pts (all assumed collinear); 0 when all coincide.
int line_projection_axis(const double* const* pts, int n) {
  for (int i = 1; i < n; ++i) {
    if (same_point(pts[0], pts[i])) continue;
    for (int axis = 0; axis < 3; ++axis) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      if (pts[0][u] != pts[i][u] || pts[0][v] != pts[i][v]) return axis;
    }
  }
  return 0;
}

// Lexicographic order of the projection onto the plane dropping `axis`.
bool proj_less(const double* a, const double* b, int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  return a[u] < b[u] || (a[u] == b[u] && a[v] < b[v]);
}

// Do closed segments pq and uv meet (either may have zero length)?
bool segments_meet(const double* p, const double* q, const double* u, const double* v) {
  if (same_point(p, q)) return point_on_segment(p, u, v);
  if (same_point(u, v)) return point_on_segment(u, p, q);
  if (orient(p, q, u, v) != 0) return false;
  // Coplanar: work in a projection that is injective on their common plane
  // (or line).
  int axis;
  if (!collinear(p, q, u))
    axis = dominant_axis(p, q, u);
  else if (!collinear(p, q, v))
    axis = dominant_axis(p, q, v);
  else {
    const double* pts[4] = {p, q, u, v};
    axis = line_projection_axis(pts, 4);
  }
  const int d1 = orient2d_projected(p, q, u, axis), d2 = orient2d_projected(p, q, v, axis);
  const int d3 = orient2d_projected(u, v, p, axis), d4 = orient2d_projected(u, v, q, axis);
  if (d1 * d2 > 0 || d3 * d4 > 0) return false;
  if (d1 != 0 || d2 != 0) return true;  // not collinear, and each straddles the other's line
  // All four on one line: 1D interval overlap.
  const double* lo1 = proj_less(p, q, axis) ? p : q;
  const double* hi1 = lo1 == p ? q : p;
  const double* lo2 = proj_less(u, v, axis) ? u : v;
  const double* hi2 = lo2 == u ? v : u;
  return !proj_less(hi1, lo2, axis) && !proj_less(hi2, lo1, axis);
}

// Sign of (y2 - y1) . normal(u,v,w) from the two plane sides, which must not
// both be zero and must not be strictly equal.
int crossing_direction(int side_y1, int side_y2) { return side_y2 != 0 ? side_y2 : -side_y1; }

// Closed segment pq against the nondegenerate triangle abc, all coplanar.
Contact coplanar_segment_triangle(const double* p, const double* q, const double* a,
                                  const double* b, const double* c) {
  const int axis = dominant_axis(a, b, c);
  const double* tri[3] = {a, b, c};
  bool weakly_separated = false;
  for (int e = 0; e < 3; ++e) {
    const double *u = tri[e], *v = tri[(e + 1) % 3], *w = tri[(e + 2) % 3];
    const int ow = orient2d_projected(u, v, w, axis);
    const int sp = orient2d_projected(u, v, p, axis) * ow;
    const int sq = orient2d_projected(u, v, q, axis) * ow;
    if (sp < 0 && sq < 0) return Contact::disjoint;
    if (sp <= 0 && sq <= 0) weakly_separated = true;
  }
  if (same_point(p, q)) return Contact::touching;  // a point inside the closed triangle
  const int sa = orient2d_projected(p, q, a, axis), sb = orient2d_projected(p, q, b, axis),
            sc = orient2d_projected(p, q, c, axis);
  if ((sa > 0 && sb > 0 && sc > 0) || (sa < 0 && sb < 0 && sc < 0)) return Contact::disjoint;
  if ((sa >= 0 && sb >= 0 && sc >= 0) || (sa <= 0 && sb <= 0 && sc <= 0))
    weakly_separated = true;
  return weakly_separated ? Contact::touching : Contact::crossing;
}

// Open interiors of two nondegenerate coplanar triangles overlap: no edge
// line of either one has the other on its closed outer side.
bool coplanar_interiors_overlap(const double* const* t1, const double* const* t2, int axis) {
  for (int pass = 0; pass < 2; ++pass) {
    const double* const* s = pass == 0 ? t1 : t2;
    const double* const* o = pass == 0 ? t2 : t1;
    for (int e = 0; e < 3; ++e) {
      const double *u = s[e], *v = s[(e + 1) % 3], *w = s[(e + 2) % 3];
      const int ow = orient2d_projected(u, v, w, axis);
      bool outside = true;
      for (int k = 0; k < 3 && outside; ++k)
        outside = orient2d_projected(u, v, o[k], axis) * ow <= 0;
      if (outside) return false;
    }
  }
  return true;
}

// Open interiors of two nondegenerate, non-coplanar triangles share a point.
// Each open triangle meets the other's plane in an open chord on the common
// line L (if it straddles the plane strictly); after normalizing so p1 is
// alone strictly above plane 2 and p2 alone strictly above plane 1, the chords
// [I, J] (I on p1q1, J on p1r1) and [M, K] (K on p2q2, M on p2r2) run the
// same way along L and overlap with positive length iff
// orient(p1,q1,p2,q2) < 0 and orient(p1,r1,r2,p2) < 0 (by fact 2, each
// sign places one chord end relative to the other chord's end).
bool noncoplanar_interiors_overlap(const double* a, const double* b, const double* c,
                                   const double* d, const double* e, const double* f) {
  const double* t1[3] = {a, b, c};
  int s1[3], s2[3];
  for (int k = 0; k < 3; ++k) s1[k] = orient(d, e, f, t1[k]);
  // Rotate t1 so its first vertex is strictly on one side and the others on
  // the closed other side, with at least one strictly there.
  const auto pick_alone = [](const int* s) {
    for (int k = 0; k < 3; ++k) {
      if (s[k] == 0) continue;
      const int o1 = s[(k + 1) % 3], o2 = s[(k + 2) % 3];
      if (o1 != s[k] && o2 != s[k] && (o1 == -s[k] || o2 == -s[k])) return k;
    }
    return -1;
  };
  const int k1 = pick_alone(s1);
  if (k1 < 0) return false;  // t1 does not cross plane 2 through its interior
  const double *p1 = t1[k1], *q1 = t1[(k1 + 1) % 3], *r1 = t1[(k1 + 2) % 3];
  const double *p2 = d, *q2 = e, *r2 = f;
  if (s1[k1] < 0) {  // flip plane 2 so p1 is above it
    q2 = f;
    r2 = e;
  }
  const double* t2n[3] = {p2, q2, r2};
  for (int k = 0; k < 3; ++k) s2[k] = orient(p1, q1, r1, t2n[k]);
  const int k2 = pick_alone(s2);
  if (k2 < 0) return false;
  p2 = t2n[k2];
  q2 = t2n[(k2 + 1) % 3];
  r2 = t2n[(k2 + 2) % 3];  // a rotation keeps plane 2's orientation
  if (s2[k2] < 0) {        // flip plane 1; p1 stays alone above plane 2
    const double* t = q1;
    q1 = r1;
    r1 = t;
  }
  return orient(p1, q1, p2, q2) < 0 && orient(p1, r1, r2, p2) < 0;
}

// Does the closed segment xy meet the open interior of the tet `v` (oriented
// with sign `orientation` != 0)? Along the segment each face gives an open
// bound on the parameter; the bounds are compared by locating the segment's
// crossing with one face plane relative to the edge it shares with the other.
bool segment_meets_open_tet(const double* x, const double* y, const double* const* v,
                            int orientation) {
  int gx[4], gy[4];
  for (int i = 0; i < 4; ++i) {
    const double* w[4] = {v[0], v[1], v[2], v[3]};
    w[i] = x;
    gx[i] = orientation * orient(w[0], w[1], w[2], w[3]);
    w[i] = y;
    gy[i] = orientation * orient(w[0], w[1], w[2], w[3]);
    if (gx[i] <= 0 && gy[i] <= 0) return false;
  }
  if (same_point(x, y)) return true;  // gx > 0 for all faces
  for (int i = 0; i < 4; ++i) {
    if (!(gx[i] > 0 && gy[i] <= 0)) continue;  // face i bounds t from above at X_i
    for (int j = 0; j < 4; ++j) {
      if (!(gx[j] <= 0 && gy[j] > 0)) continue;  // face j bounds t from below
      // Need X_i strictly inside face j's halfspace: within face i's plane, X_i
      // on vertex j's side of the shared edge (k, l).
      int kl[2], m = 0;
      for (int t = 0; t < 4; ++t)
        if (t != i && t != j) kl[m++] = t;
      const double *k = v[kl[0]], *l = v[kl[1]], *vj = v[j];
      const int dir = crossing_direction(orient(k, l, vj, x), orient(k, l, vj, y));
      if (orient(k, l, x, y) * dir <= 0) return false;
    }
  }
  return true;
}

}  // namespace

Containment point_in_coplanar_triangle(const double* p, const double* a, const double* b,
                                       const double* c) {
  if (collinear(a, b, c)) {
    const bool on = point_on_segment(p, a, b) || point_on_segment(p, b, c) ||
                    point_on_segment(p, c, a);
    return on ? Containment::boundary : Containment::outside;
  }
  const int axis = dominant_axis(a, b, c);
  const int o = orient2d_projected(a, b, c, axis);
  const int s1 = orient2d_projected(p, b, c, axis) * o;
  const int s2 = orient2d_projected(a, p, c, axis) * o;
  const int s3 = orient2d_projected(a, b, p, axis) * o;
  if (s1 < 0 || s2 < 0 || s3 < 0) return Containment::outside;
  if (s1 == 0 || s2 == 0 || s3 == 0) return Containment::boundary;
  return Containment::interior;
}

Containment point_in_tet(const double* p, const double* a, const double* b, const double* c,
                         const double* d) {
  const int o = orient(a, b, c, d);
  if (o == 0) {
    // Flat: the closed hull of 4 coplanar points is the union of the four
    // triangles on 3 of them (Caratheodory), all lying in the common plane.
    const double* v[4] = {a, b, c, d};
    for (int skip = 0; skip < 4; ++skip) {
      const double* t[3];
      for (int i = 0, m = 0; i < 4; ++i)
        if (i != skip) t[m++] = v[i];
      if (!collinear(t[0], t[1], t[2]) && orient(t[0], t[1], t[2], p) != 0)
        return Containment::outside;  // p is off the common plane
      if (point_in_coplanar_triangle(p, t[0], t[1], t[2]) != Containment::outside)
        return Containment::boundary;
    }
    return Containment::outside;
  }
  const int s0 = orient(p, b, c, d) * o, s1 = orient(a, p, c, d) * o,
            s2 = orient(a, b, p, d) * o, s3 = orient(a, b, c, p) * o;
  if (s0 < 0 || s1 < 0 || s2 < 0 || s3 < 0) return Containment::outside;
  if (s0 == 0 || s1 == 0 || s2 == 0 || s3 == 0) return Containment::boundary;
  return Containment::interior;
}

Contact segment_triangle(const double* p, const double* q, const double* a, const double* b,
                         const double* c) {
  if (collinear(a, b, c)) {  // no interior: at most touching
    const bool met = segments_meet(p, q, a, b) || segments_meet(p, q, b, c) ||
                     segments_meet(p, q, c, a);
    return met ? Contact::touching : Contact::disjoint;
  }
  const int op = orient(a, b, c, p), oq = orient(a, b, c, q);
  if (op * oq > 0) return Contact::disjoint;
  if (op == 0 && oq == 0) return coplanar_segment_triangle(p, q, a, b, c);
  if (op == 0 || oq == 0) {  // exactly one endpoint on the plane
    const double* on = op == 0 ? p : q;
    return point_in_coplanar_triangle(on, a, b, c) == Containment::outside ? Contact::disjoint
                                                                           : Contact::touching;
  }
  // The open segment crosses the plane at one point; locate it by the
  // orientations of line pq around the three edges.
  const int s1 = orient(p, q, a, b), s2 = orient(p, q, b, c), s3 = orient(p, q, c, a);
  if ((s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0)) return Contact::disjoint;
  return (s1 != 0 && s2 != 0 && s3 != 0) ? Contact::crossing : Contact::touching;
}

Contact triangle_triangle(const double* a, const double* b, const double* c, const double* d,
                          const double* e, const double* f) {
  const bool degenerate1 = collinear(a, b, c), degenerate2 = collinear(d, e, f);
  // Quick rejection: one triangle strictly on one side of the other's plane.
  if (!degenerate2) {
    const int sa = orient(d, e, f, a), sb = orient(d, e, f, b), sc = orient(d, e, f, c);
    if ((sa > 0 && sb > 0 && sc > 0) || (sa < 0 && sb < 0 && sc < 0)) return Contact::disjoint;
  }
  if (!degenerate1) {
    const int sd = orient(a, b, c, d), se = orient(a, b, c, e), sf = orient(a, b, c, f);
    if ((sd > 0 && se > 0 && sf > 0) || (sd < 0 && se < 0 && sf < 0)) return Contact::disjoint;
  }
  // Closed triangles meet iff an edge of one meets the other (an extreme
  // point of the convex intersection lies on the boundary of one of them).
  // An open edge through the other's open interior is a crossing.
  const double* t1[3] = {a, b, c};
  const double* t2[3] = {d, e, f};
  bool met = false;
  for (int pass = 0; pass < 2; ++pass) {
    const double* const* s = pass == 0 ? t1 : t2;
    const double* const* o = pass == 0 ? t2 : t1;
    for (int k = 0; k < 3; ++k) {
      const Contact contact = segment_triangle(s[k], s[(k + 1) % 3], o[0], o[1], o[2]);
      if (contact == Contact::crossing) return Contact::crossing;
      if (contact == Contact::touching) met = true;
    }
  }
  if (!met) return Contact::disjoint;
  if (degenerate1 || degenerate2) return Contact::touching;
  // Remaining crossing: open interiors share a point without any edge
  // entering the other's interior (identical triangles, or chords that
  // coincide between shared boundary points).
  const bool coplanar =
      orient(a, b, c, d) == 0 && orient(a, b, c, e) == 0 && orient(a, b, c, f) == 0;
  const bool overlap = coplanar ? coplanar_interiors_overlap(t1, t2, dominant_axis(a, b, c))
                                : noncoplanar_interiors_overlap(a, b, c, d, e, f);
  return overlap ? Contact::crossing : Contact::touching;
}

bool triangle_meets_open_tet(const double* a, const double* b, const double* c, const double* p,
                             const double* q, const double* r, const double* s) {
  const int orientation = orient(p, q, r, s);
  if (orientation == 0) return false;
  const double* v[4] = {p, q, r, s};
  if (collinear(a, b, c)) {
    // The closed hull is the union of the three edges.
    return segment_meets_open_tet(a, b, v, orientation) ||
           segment_meets_open_tet(b, c, v, orientation) ||
           segment_meets_open_tet(c, a, v, orientation);
  }
  // Nondegenerate: the open set (tet interior) meets the closed triangle iff
  // it meets the open triangle. Separate within the triangle's plane: by a
  // face plane of the tet, or by an edge line of the triangle.
  const double* t[3] = {a, b, c};
  for (int i = 0; i < 4; ++i) {
    const double* w[4] = {p, q, r, s};
    bool all_outside = true;
    for (int k = 0; k < 3 && all_outside; ++k) {
      w[i] = t[k];
      all_outside = orientation * orient(w[0], w[1], w[2], w[3]) <= 0;
    }
    if (all_outside) return false;
  }
  int h[4];
  bool above = false, below = false;
  for (int i = 0; i < 4; ++i) {
    h[i] = orient(a, b, c, v[i]);
    above = above || h[i] > 0;
    below = below || h[i] < 0;
  }
  if (!above || !below) return false;  // the plane does not cut the open tet
  const int axis = dominant_axis(a, b, c);
  for (int e = 0; e < 3; ++e) {
    const double *u = t[e], *w = t[(e + 1) % 3], *x = t[(e + 2) % 3];
    const int ox = orient2d_projected(u, w, x, axis);
    // Is some vertex of the tet's cross-section strictly on x's side of uw?
    bool inner = false;
    for (int i = 0; i < 4 && !inner; ++i)
      if (h[i] == 0) inner = orient2d_projected(u, w, v[i], axis) * ox > 0;
    for (int i = 0; i < 4 && !inner; ++i)
      for (int j = i + 1; j < 4 && !inner; ++j) {
        if (h[i] * h[j] >= 0) continue;  // edge does not cross the plane strictly
        // (u,w,x) is a rotation of (a,b,c): h[j] is the crossing direction.
        inner = orient(u, w, v[i], v[j]) * h[j] > 0;
      }
    if (!inner) return false;
  }
  return true;
}

bool coplanar_triangles_overlap(const double* a, const double* b, const double* c, const double* d,
                                const double* e, const double* f) {
  if (collinear(a, b, c) || collinear(d, e, f)) return false;
  if (orient(a, b, c, d) != 0 || orient(a, b, c, e) != 0 || orient(a, b, c, f) != 0)
    return false;
  const double* t1[3] = {a, b, c};
  const double* t2[3] = {d, e, f};
  return coplanar_interiors_overlap(t1, t2, dominant_axis(a, b, c));
}

}  // namespace lastresort
