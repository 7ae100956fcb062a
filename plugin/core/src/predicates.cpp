// Filtered exact predicates. Fast path: the determinant of coordinate
// differences in double precision, accepted when its magnitude exceeds the
// a-priori forward error bound of Shewchuk's paper (constant * permanent of
// the absolute values, each term computed from the same rounded values).
// Exact path: when all coordinate differences are exact doubles, the same
// determinant of differences in expansion arithmetic; otherwise the
// determinant of the homogeneous matrix of the *original* coordinates (no
// rounded differences), expanded by minors. Either gives the exact sign.
// The filters live in internal/predicates_inline.h so hot loops can inline them.
#include "lastresort/predicates.h"

#include <atomic>
#include <cmath>

#include "internal/expansion.h"
#include "internal/predicates_inline.h"

namespace lastresort {
namespace {

using internal::cross2;
using internal::diff;
using internal::Expansion;
using internal::scale;
using internal::sum;

using internal::certified_sign;
using internal::kOrient2dBound;

// ---- exact paths ---------------------------------------------------------

// Exact det[q;r;s] of three 3-vectors (rows), expanded along z from the
// 2x2 minors of (x, y): 24 components at most.
Expansion<24> det3_exact(const double* q, const double* r, const double* s) {
  const Expansion<4> rs = cross2(r[0], s[1], s[0], r[1]);
  const Expansion<4> qs = cross2(q[0], s[1], s[0], q[1]);
  const Expansion<4> qr = cross2(q[0], r[1], r[0], q[1]);
  return sum(diff(scale(rs, q[2]), scale(qs, r[2])), scale(qr, s[2]));
}

// The 2x2 (x, y) minors of n points, computed once and shared by the 3x3
// minors of the homogeneous determinants.
template <int N>
struct XyMinors {
  Expansion<4> m[N][N];  // m[i][j] for i < j
  const double* const* p;
  explicit XyMinors(const double* const* pts) : p(pts) {
    for (int i = 0; i < N; ++i)
      for (int j = i + 1; j < N; ++j) m[i][j] = cross2(p[i][0], p[j][1], p[j][0], p[i][1]);
  }
  // det[p_i; p_j; p_k] for i < j < k, expanded along z.
  Expansion<24> det3(int i, int j, int k) const {
    return sum(diff(scale(m[j][k], p[i][2]), scale(m[i][k], p[j][2])), scale(m[i][j], p[k][2]));
  }
};

// orient3d = -det[(a,1);(b,1);(c,1);(d,1)], expanded along the column of ones.
Expansion<96> orient3d_expansion(const double* a, const double* b, const double* c,
                                 const double* d) {
  const double* pts[4] = {a, b, c, d};
  const XyMinors<4> m(pts);
  return sum(diff(m.det3(1, 2, 3), m.det3(0, 2, 3)), diff(m.det3(0, 1, 3), m.det3(0, 1, 2)));
}

// p - o into out; true when all three differences are exact doubles, which
// is common for the near-degenerate inputs that reach the exact path (nearby
// points, grids): the determinant of differences is then much cheaper.
inline bool exact_difference(const double* p, const double* o, double* out) {
  bool exact = true;
  for (int k = 0; k < 3; ++k) {
    double tail;
    internal::two_diff(p[k], o[k], out[k], tail);
    exact &= tail == 0.0;
  }
  return exact;
}

}  // namespace

int internal::orient3d_exact(const double* a, const double* b, const double* c,
                             const double* d) {
  double u[3], v[3], w[3];
  const bool e1 = exact_difference(b, a, u), e2 = exact_difference(c, a, v),
             e3 = exact_difference(d, a, w);
  if (e1 && e2 && e3) return det3_exact(u, v, w).sign();
  return orient3d_expansion(a, b, c, d).sign();
}

namespace {

// orient2d = det[(a,1);(b,1);(c,1)] expanded along the column of ones.
Expansion<12> orient2d_expansion(double ax, double ay, double bx, double by, double cx,
                                 double cy) {
  return sum(diff(cross2(bx, cy, cx, by), cross2(ax, cy, cx, ay)), cross2(ax, by, bx, ay));
}

// |p|^2 * o, exactly (no rounding of the lift).
template <std::size_t N>
Expansion<12 * N> lifted(const Expansion<N>& o, const double* p) {
  return sum(sum(scale(scale(o, p[0]), p[0]), scale(scale(o, p[1]), p[1])),
             scale(scale(o, p[2]), p[2]));
}

// The 5x5 lifted determinant D = det[(p, |p|^2, 1)] for p = a..e, expanded
// along the lift column: D = sum_k (-1)^k |p_k|^2 * orient3d(others), k = 0..4.
// insphere = -sign(D) in the library's orientation convention.
int insphere_det_homogeneous(const double* a, const double* b, const double* c,
                             const double* d, const double* e) {
  // One 24-component minor per triple, each used by two of the five 4-subsets.
  const double* pts[5] = {a, b, c, d, e};
  const XyMinors<5> m(pts);
  const Expansion<24> abc = m.det3(0, 1, 2), abd = m.det3(0, 1, 3), abe = m.det3(0, 1, 4),
                      acd = m.det3(0, 2, 3), ace = m.det3(0, 2, 4), ade = m.det3(0, 3, 4),
                      bcd = m.det3(1, 2, 3), bce = m.det3(1, 2, 4), bde = m.det3(1, 3, 4),
                      cde = m.det3(2, 3, 4);
  // orient(p,q,r,s) = [qrs] - [prs] + [pqs] - [pqr]
  const Expansion<96> o_bcde = sum(diff(cde, bde), diff(bce, bcd));
  const Expansion<96> o_acde = sum(diff(cde, ade), diff(ace, acd));
  const Expansion<96> o_abde = sum(diff(bde, ade), diff(abe, abd));
  const Expansion<96> o_abce = sum(diff(bce, ace), diff(abe, abc));
  const Expansion<96> o_abcd = sum(diff(bcd, acd), diff(abd, abc));
  const auto d_ab = diff(lifted(o_bcde, a), lifted(o_acde, b));
  const auto d_cd = diff(lifted(o_abde, c), lifted(o_abce, d));
  return sum(sum(d_ab, d_cd), lifted(o_abcd, e)).sign();
}

}  // namespace

// With exact differences p - e, D is the 4x4 determinant of rows
// (p - e, |p - e|^2), = -|a'|^2 [b'c'd'] + |b'|^2 [c'd'a'] - |c'|^2 [d'a'b'] + |d'|^2 [a'b'c'].
int internal::insphere_det_exact(const double* a, const double* b, const double* c,
                                 const double* d, const double* e) {
  double ae[3], be[3], ce[3], de[3];
  const bool e1 = exact_difference(a, e, ae), e2 = exact_difference(b, e, be),
             e3 = exact_difference(c, e, ce), e4 = exact_difference(d, e, de);
  if (!(e1 && e2 && e3 && e4)) return insphere_det_homogeneous(a, b, c, d, e);
  const auto abc = det3_exact(ae, be, ce), bcd = det3_exact(be, ce, de),
             cda = det3_exact(ce, de, ae), dab = det3_exact(de, ae, be);
  return sum(diff(lifted(cda, be), lifted(bcd, ae)), diff(lifted(abc, de), lifted(dab, ce)))
      .sign();
}

namespace {

// ---- filtered paths ------------------------------------------------------

inline int orient2d_coords(double ax, double ay, double bx, double by, double cx, double cy) {
  const double left = (bx - ax) * (cy - ay);
  const double right = (by - ay) * (cx - ax);
  const double det = left - right;
  const int s = certified_sign(det, kOrient2dBound * (std::fabs(left) + std::fabs(right)));
  if (s != 0) return s;
  return orient2d_expansion(ax, ay, bx, by, cx, cy).sign();
}

}  // namespace

internal::PredicateCounter internal::g_orient3d_calls, internal::g_orient3d_exact,
    internal::g_insphere_calls, internal::g_insphere_exact;

int orient3d(const double* a, const double* b, const double* c, const double* d) {
  return internal::orient3d_inline(a, b, c, d);
}

int orient2d(const double* a, const double* b, const double* c) {
  return orient2d_coords(a[0], a[1], b[0], b[1], c[0], c[1]);
}

int orient2d_projected(const double* a, const double* b, const double* c, int axis) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  return orient2d_coords(a[i], a[j], b[i], b[j], c[i], c[j]);
}

namespace {

// |n_i| compared with |n_j| exactly (n = (b-a)x(c-a)): sign of |n_i| - |n_j|.
int compare_normal_magnitudes(const double* a, const double* b, const double* c, int i,
                              int j) {
  const auto component = [&](int axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const auto e = orient2d_expansion(a[u], a[v], b[u], b[v], c[u], c[v]);
    return e.sign() < 0 ? internal::negated(e) : e;
  };
  return diff(component(i), component(j)).sign();
}

}  // namespace

int dominant_axis(const double* a, const double* b, const double* c) {
  // Floating-point normal components with their error bounds; decide by
  // disjoint intervals |n_k| +- err_k, else exactly.
  double mag[3], err[3];
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double left = (b[u] - a[u]) * (c[v] - a[v]);
    const double right = (b[v] - a[v]) * (c[u] - a[u]);
    mag[axis] = std::fabs(left - right);
    err[axis] = kOrient2dBound * (std::fabs(left) + std::fabs(right));
  }
  int best = 0;
  for (int k = 1; k < 3; ++k) {
    // Does k beat best (strictly larger; ties go to the lower axis)?
    int cmp;
    if (mag[k] - err[k] > mag[best] + err[best])
      cmp = 1;
    else if (mag[k] + err[k] < mag[best] - err[best])
      cmp = -1;
    else
      cmp = compare_normal_magnitudes(a, b, c, k, best);
    if (cmp > 0) best = k;
  }
  if (mag[best] > err[best]) return best;  // certainly a nonzero normal
  if (orient2d_projected(a, b, c, best) != 0) return best;
  // Collinear (all components zero): drop the lowest axis whose removal keeps
  // the projected points from all coinciding, so the projection stays a segment.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const bool all_equal = a[u] == b[u] && a[u] == c[u] && a[v] == b[v] && a[v] == c[v];
    if (!all_equal) return axis;
  }
  return 0;  // three identical points: any axis
}

int insphere(const double* a, const double* b, const double* c, const double* d,
             const double* e) {
  return internal::insphere_inline(a, b, c, d, e);
}

int insphere_sos(const double* a, const double* b, const double* c, const double* d,
                 const double* e, Index id_a, Index id_b, Index id_c, Index id_d, Index id_e) {
  const int s = insphere(a, b, c, d, e);
  if (s != 0) return s;
  // Exactly cospherical (or coplanar). Perturbed lift |p_k|^2 + eps^(N - id_k):
  // D gains sum_k (-1)^k eps^(N - id_k) orient3d(points other than k), so the
  // term of the largest id dominates; the first nonzero one, in decreasing id
  // order, gives the sign of D, and insphere = -sign(D).
  const double* pts[5] = {a, b, c, d, e};
  const Index ids[5] = {id_a, id_b, id_c, id_d, id_e};
  int order[5] = {0, 1, 2, 3, 4};
  for (int i = 1; i < 5; ++i)  // insertion sort by decreasing id
    for (int j = i; j > 0 && ids[order[j]] > ids[order[j - 1]]; --j) {
      const int t = order[j];
      order[j] = order[j - 1];
      order[j - 1] = t;
    }
  for (int r = 0; r < 5; ++r) {
    const int k = order[r];
    const double* o[4];
    int m = 0;
    for (int i = 0; i < 5; ++i)
      if (i != k) o[m++] = pts[i];
    const int cofactor = orient3d(o[0], o[1], o[2], o[3]);
    if (cofactor != 0) return (k % 2 == 0) ? -cofactor : cofactor;
  }
  return 0;  // all five coplanar: outside the precondition
}

PredicateCounters predicate_counters() {
  return {internal::g_orient3d_calls.get(), internal::g_orient3d_exact.get(),
          internal::g_insphere_calls.get(), internal::g_insphere_exact.get()};
}

}  // namespace lastresort
