// Filtered exact predicates. Fast path: the determinant of coordinate
// differences in double precision, accepted when its magnitude exceeds the
// a-priori forward error bound of Shewchuk's paper (constant * permanent of
// the absolute values, each term computed from the same rounded values).
// Exact path: the determinant of the homogeneous matrix of the *original*
// coordinates (no rounded differences), expanded by minors with expansion
// arithmetic; its sign is the exact sign.
#include "lastresort/predicates.h"

#include <atomic>
#include <cmath>

#include "internal/expansion.h"

namespace lastresort {
namespace {

using internal::cross2;
using internal::diff;
using internal::Expansion;
using internal::scale;
using internal::sum;

constexpr double kEps = 1.1102230246251565e-16;  // 2^-53, half an ulp of 1
constexpr double kOrient2dBound = (3.0 + 16.0 * kEps) * kEps;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEps) * kEps;
constexpr double kInsphereBound = (16.0 + 224.0 * kEps) * kEps;

// Relaxed load+store instead of fetch_add: a plain increment (no locked
// instruction) that is race-free; concurrent increments may be lost, which a
// diagnostic counter tolerates.
struct Counter {
  std::atomic<long long> value{0};
  void bump() { value.store(value.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed); }
  long long get() const { return value.load(std::memory_order_relaxed); }
};
Counter g_orient3d_calls, g_orient3d_exact, g_insphere_calls, g_insphere_exact;

inline int sign_of(double x) { return (x > 0.0) - (x < 0.0); }

// ---- exact paths ---------------------------------------------------------

// Exact det[q;r;s] of three 3-vectors (rows), expanded along z from the
// 2x2 minors of (x, y): 24 components at most.
Expansion<24> det3_exact(const double* q, const double* r, const double* s) {
  const Expansion<4> rs = cross2(r[0], s[1], s[0], r[1]);
  const Expansion<4> qs = cross2(q[0], s[1], s[0], q[1]);
  const Expansion<4> qr = cross2(q[0], r[1], r[0], q[1]);
  return sum(diff(scale(rs, q[2]), scale(qs, r[2])), scale(qr, s[2]));
}

// orient3d = -det[(a,1);(b,1);(c,1);(d,1)], expanded along the column of ones.
Expansion<96> orient3d_expansion(const double* a, const double* b, const double* c,
                                 const double* d) {
  return sum(diff(det3_exact(b, c, d), det3_exact(a, c, d)),
             diff(det3_exact(a, b, d), det3_exact(a, b, c)));
}

int orient3d_exact(const double* a, const double* b, const double* c, const double* d) {
  return orient3d_expansion(a, b, c, d).sign();
}

// orient2d = det[(a,1);(b,1);(c,1)] expanded along the column of ones.
Expansion<12> orient2d_expansion(double ax, double ay, double bx, double by, double cx,
                                 double cy) {
  return sum(diff(cross2(bx, cy, cx, by), cross2(ax, cy, cx, ay)), cross2(ax, by, bx, ay));
}

// w * O where w = |p|^2, exactly (no rounding of the lift).
Expansion<1152> lifted(const Expansion<96>& o, const double* p) {
  return sum(sum(scale(scale(o, p[0]), p[0]), scale(scale(o, p[1]), p[1])),
             scale(scale(o, p[2]), p[2]));
}

// The 5x5 lifted determinant D = det[(p, |p|^2, 1)] for p = a..e, expanded
// along the lift column: D = sum_k (-1)^k |p_k|^2 * orient3d(others), k = 0..4.
// insphere = -sign(D) in the library's orientation convention.
int insphere_det_exact(const double* a, const double* b, const double* c, const double* d,
                       const double* e) {
  // One 24-component minor per triple, each used by two of the five 4-subsets.
  const Expansion<24> abc = det3_exact(a, b, c), abd = det3_exact(a, b, d),
                      abe = det3_exact(a, b, e), acd = det3_exact(a, c, d),
                      ace = det3_exact(a, c, e), ade = det3_exact(a, d, e),
                      bcd = det3_exact(b, c, d), bce = det3_exact(b, c, e),
                      bde = det3_exact(b, d, e), cde = det3_exact(c, d, e);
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

// ---- filtered paths ------------------------------------------------------

// Sign of the floating-point value if certified by the bound, else 2.
inline int certified_sign(double det, double bound) {
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return 2;
}

inline int orient3d_filtered(const double* a, const double* b, const double* c,
                             const double* d) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
  const double vywz = vy * wz, vzwy = vz * wy;
  const double vzwx = vz * wx, vxwz = vx * wz;
  const double vxwy = vx * wy, vywx = vy * wx;
  const double det = ux * (vywz - vzwy) + uy * (vzwx - vxwz) + uz * (vxwy - vywx);
  const double permanent = std::fabs(ux) * (std::fabs(vywz) + std::fabs(vzwy)) +
                           std::fabs(uy) * (std::fabs(vzwx) + std::fabs(vxwz)) +
                           std::fabs(uz) * (std::fabs(vxwy) + std::fabs(vywx));
  return certified_sign(det, kOrient3dBound * permanent);
}

inline int orient2d_coords(double ax, double ay, double bx, double by, double cx, double cy) {
  const double left = (bx - ax) * (cy - ay);
  const double right = (by - ay) * (cx - ax);
  const double det = left - right;
  const int s = certified_sign(det, kOrient2dBound * (std::fabs(left) + std::fabs(right)));
  if (s != 2) return s;
  return orient2d_expansion(ax, ay, bx, by, cx, cy).sign();
}

// Returns the sign of D (the 5x5 lifted determinant, see above) if certified, else 2.
inline int insphere_det_filtered(const double* a, const double* b, const double* c,
                                 const double* d, const double* e) {
  const double aex = a[0] - e[0], aey = a[1] - e[1], aez = a[2] - e[2];
  const double bex = b[0] - e[0], bey = b[1] - e[1], bez = b[2] - e[2];
  const double cex = c[0] - e[0], cey = c[1] - e[1], cez = c[2] - e[2];
  const double dex = d[0] - e[0], dey = d[1] - e[1], dez = d[2] - e[2];

  const double aexbey = aex * bey, bexaey = bex * aey;
  const double bexcey = bex * cey, cexbey = cex * bey;
  const double cexdey = cex * dey, dexcey = dex * cey;
  const double dexaey = dex * aey, aexdey = aex * dey;
  const double aexcey = aex * cey, cexaey = cex * aey;
  const double bexdey = bex * dey, dexbey = dex * bey;
  const double ab = aexbey - bexaey, bc = bexcey - cexbey, cd = cexdey - dexcey;
  const double da = dexaey - aexdey, ac = aexcey - cexaey, bd = bexdey - dexbey;

  // 3x3 minors of the (x,y,z) rows: bcd = det[b;c;d], cda = det[c;d;a], ...
  const double abc = aez * bc - bez * ac + cez * ab;
  const double bcd = bez * cd - cez * bd + dez * bc;
  const double cda = cez * da + dez * ac + aez * cd;
  const double dab = dez * ab + aez * bd + bez * da;

  const double alift = aex * aex + aey * aey + aez * aez;
  const double blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez;
  const double dlift = dex * dex + dey * dey + dez * dez;

  const double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);

  const double f_ab = std::fabs(aexbey) + std::fabs(bexaey);
  const double f_bc = std::fabs(bexcey) + std::fabs(cexbey);
  const double f_cd = std::fabs(cexdey) + std::fabs(dexcey);
  const double f_da = std::fabs(dexaey) + std::fabs(aexdey);
  const double f_ac = std::fabs(aexcey) + std::fabs(cexaey);
  const double f_bd = std::fabs(bexdey) + std::fabs(dexbey);
  const double aezp = std::fabs(aez), bezp = std::fabs(bez), cezp = std::fabs(cez),
               dezp = std::fabs(dez);
  const double permanent = (aezp * f_bc + bezp * f_ac + cezp * f_ab) * dlift +
                           (dezp * f_ab + aezp * f_bd + bezp * f_da) * clift +
                           (cezp * f_da + dezp * f_ac + aezp * f_cd) * blift +
                           (bezp * f_cd + cezp * f_bd + dezp * f_bc) * alift;
  return certified_sign(det, kInsphereBound * permanent);
}

}  // namespace

int orient3d(const double* a, const double* b, const double* c, const double* d) {
  g_orient3d_calls.bump();
  const int s = orient3d_filtered(a, b, c, d);
  if (s != 2) return s;
  g_orient3d_exact.bump();
  return orient3d_exact(a, b, c, d);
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
  g_insphere_calls.bump();
  const int s = insphere_det_filtered(a, b, c, d, e);
  if (s != 2) return -s;
  g_insphere_exact.bump();
  return -insphere_det_exact(a, b, c, d, e);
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
  return {g_orient3d_calls.get(), g_orient3d_exact.get(), g_insphere_calls.get(),
          g_insphere_exact.get()};
}

}  // namespace lastresort
