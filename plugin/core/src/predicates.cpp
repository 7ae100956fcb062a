// Filtered exact predicates. Fast path: the determinant of coordinate
// differences in double precision, accepted when its magnitude exceeds the
// a-priori forward error bound of Shewchuk's paper (constant * permanent of
// the absolute values, each term computed from the same rounded values).
// Exact paths, in order:
// 1. fixed point, when all coordinates lie on one binary grid of 62 bits
//    (integer or regular data, where exact degeneracies are common);
// 2. expansions on the exactly represented differences (1-2 doubles each),
//    compressed between products so lengths stay short;
// 3. for insphere, if those products outgrow their checked buffers, the
//    homogeneous 5x5 determinant of the original coordinates with static
//    worst-case sizes.
// Each gives the exact sign. The filters live in internal/predicates_inline.h
// so hot loops can inline them.
#include "lastresort/predicates.h"

#include <atomic>
#include <cmath>

#include "internal/expansion.h"
#include "internal/expansion_fixed_point.h"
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

// Coordinate differences p - o, each as an exact expansion (1 or 2 components).
struct DiffVector {
  Expansion<2> c[3];
  DiffVector(const double* p, const double* o) {
    for (int k = 0; k < 3; ++k) c[k] = internal::difference(p[k], o[k]);
  }
};

// Exact x_q y_r - x_r y_q of two difference vectors.
Expansion<16> minor_xy(const DiffVector& q, const DiffVector& r) {
  Expansion<16> m = diff(internal::mul(q.c[0], r.c[1]), internal::mul(r.c[0], q.c[1]));
  internal::compress(m);
  return m;
}

// Exact det[q;r;s] of difference vectors from their xy minors, expanded
// along z; compressed, because insphere multiplies it again. When every
// difference is a single double (the common case) all lengths stay short.
Expansion<192> det3_from_minors(const Expansion<16>& rs, const Expansion<16>& qs,
                                const Expansion<16>& qr, const DiffVector& q,
                                const DiffVector& r, const DiffVector& s) {
  Expansion<192> d = sum(diff(internal::mul(rs, q.c[2]), internal::mul(qs, r.c[2])),
                         internal::mul(qr, s.c[2]));
  internal::compress(d);
  return d;
}

Expansion<192> det3_diffs(const DiffVector& q, const DiffVector& r, const DiffVector& s) {
  return det3_from_minors(minor_xy(r, s), minor_xy(q, s), minor_xy(q, r), q, r, s);
}

// Exact |q|^2 of a difference vector.
Expansion<24> lift_diffs(const DiffVector& q) {
  Expansion<24> l = sum(sum(internal::mul(q.c[0], q.c[0]), internal::mul(q.c[1], q.c[1])),
                        internal::mul(q.c[2], q.c[2]));
  internal::compress(l);
  return l;
}

// The 2x2 (x, y) minors of n points, computed once and shared by the 3x3
// minors of the homogeneous determinant.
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

}  // namespace

// The 5x5 lifted determinant D = det[(p, |p|^2, 1)] for p = a..e, expanded
// along the lift column: D = sum_k (-1)^k |p_k|^2 * orient3d(others), k = 0..4.
// Statically bounded (no rounded differences at all), but slow and with a
// large stack frame (~140 KB): only the fallback of the fallback.
LASTRESORT_NOINLINE int internal::insphere_det_homogeneous(const double* a, const double* b,
                                                           const double* c, const double* d,
                                                           const double* e) {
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

// det[b-a, c-a, d-a] with each difference as an exact 1-2 component
// expansion: at most 192 components, usually a handful.
int internal::orient3d_expansion_exact(const double* a, const double* b, const double* c,
                                       const double* d) {
  return det3_diffs(DiffVector(b, a), DiffVector(c, a), DiffVector(d, a)).sign();
}

namespace {

using internal::Int192;

// x_p y_q - x_q y_p of grid differences: |products| < 2^126, so exact in int128.
internal::i128 minor_xy_grid(const std::int64_t* p, const std::int64_t* q) {
  return static_cast<internal::i128>(p[0]) * q[1] - static_cast<internal::i128>(q[0]) * p[1];
}

// det[p;q;r] of grid differences from their xy minors, expanded along z:
// below 3 * 2^190.
Int192 det3_grid(const std::int64_t* p, const std::int64_t* q, const std::int64_t* r,
                 internal::i128 qr, internal::i128 pr, internal::i128 pq) {
  const Int192 d =
      internal::sub(internal::mul_i64_i128(p[2], qr), internal::mul_i64_i128(q[2], pr));
  return internal::add(d, internal::mul_i64_i128(r[2], pq));
}

Int192 det3_grid(const std::int64_t* p, const std::int64_t* q, const std::int64_t* r) {
  return det3_grid(p, q, r, minor_xy_grid(q, r), minor_xy_grid(p, r), minor_xy_grid(p, q));
}

}  // namespace

bool internal::orient3d_fixed_point(const double* a, const double* b, const double* c,
                                    const double* d, int& sign) {
  const double* pts[4] = {a, b, c, d};
  std::int64_t x[4][3];
  if (!to_common_grid(pts, 4, x)) return false;
  std::int64_t u[3][3];  // |x| < 2^62: differences fit
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) u[i][k] = x[i + 1][k] - x[0][k];
  sign = internal::sign(det3_grid(u[0], u[1], u[2]));
  return true;
}

int internal::orient3d_exact(const double* a, const double* b, const double* c,
                             const double* d) {
  int s;
  if (orient3d_fixed_point(a, b, c, d, s)) return s;
  return orient3d_expansion_exact(a, b, c, d);
}

// D as the 4x4 determinant of rows (p - e, |p - e|^2) on the common grid:
// lifts < 3 * 2^126, 3x3 minors < 3 * 2^190, so D < 2^322 fits in 6 limbs.
bool internal::insphere_det_fixed_point(const double* a, const double* b, const double* c,
                                        const double* d, const double* e, int& sign) {
  const double* pts[5] = {a, b, c, d, e};
  std::int64_t x[5][3];
  if (!to_common_grid(pts, 5, x)) return false;
  std::int64_t u[4][3];
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) u[i][k] = x[i][k] - x[4][k];
  internal::i128 m[4][4];  // xy minors, i < j, each shared by two 3x3 minors
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) m[i][j] = minor_xy_grid(u[i], u[j]);
  internal::Int384 acc;
  for (int skip = 0; skip < 4; ++skip) {
    int t[3], n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != skip) t[n++] = i;
    internal::u128 lift = 0;  // < 3 * 2^126
    for (int k = 0; k < 3; ++k)
      lift += static_cast<internal::u128>(static_cast<internal::i128>(u[skip][k]) * u[skip][k]);
    const Int192 minor = det3_grid(u[t[0]], u[t[1]], u[t[2]], m[t[1]][t[2]], m[t[0]][t[2]],
                                   m[t[0]][t[1]]);
    std::uint64_t minor_magnitude[3];
    internal::magnitude(minor, minor_magnitude);
    // D = -lift_a [bcd] + lift_b [cda] - lift_c [dab] + lift_d [abc]
    const bool minor_negative = internal::sign(minor) < 0;
    acc.add_product(lift, minor_magnitude, minor_negative != (skip % 2 == 0));
  }
  sign = acc.sign();
  return true;
}

// D as the 4x4 determinant of rows (p - e, |p - e|^2) with exact differences:
// D = -|a'|^2 [b'c'd'] + |b'|^2 [c'd'a'] - |c'|^2 [d'a'b'] + |d'|^2 [a'b'c'].
// The products' worst-case sizes are large, so they are checked against the
// actual lengths; on the (rare) overflow the homogeneous form decides.
int internal::insphere_det_expansion_exact(const double* a, const double* b, const double* c,
                                           const double* d, const double* e) {
  const DiffVector u[4] = {DiffVector(a, e), DiffVector(b, e), DiffVector(c, e),
                           DiffVector(d, e)};
  Expansion<16> m[4][4];  // xy minors m[i][j], i < j, shared by the 3x3 minors
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) m[i][j] = minor_xy(u[i], u[j]);
  // The 3x3 minor of the rows other than `skip` in cyclic order after it
  // (bcd, cda, dab, abc) equals that of the same rows in increasing order
  // (a cyclic shift of 3 rows keeps the determinant).
  Expansion<512> acc;
  for (int skip = 0; skip < 4; ++skip) {
    int t[3], k = 0;
    for (int i = 0; i < 4; ++i)
      if (i != skip) t[k++] = i;
    const Expansion<192> minor = det3_from_minors(m[t[1]][t[2]], m[t[0]][t[2]], m[t[0]][t[1]],
                                                  u[t[0]], u[t[1]], u[t[2]]);
    const Expansion<24> lift = lift_diffs(u[skip]);
    Expansion<256> term;
    if (!internal::mul_checked(minor, lift, term) ||
        !internal::accumulate_checked(acc, term, skip % 2 == 0 ? -1.0 : 1.0))
      return insphere_det_homogeneous(a, b, c, d, e);
  }
  return acc.sign();
}

int internal::insphere_det_exact(const double* a, const double* b, const double* c,
                                 const double* d, const double* e) {
  int s;
  if (insphere_det_fixed_point(a, b, c, d, e, s)) return s;
  return insphere_det_expansion_exact(a, b, c, d, e);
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

namespace {
// Totals of the threads that finished (flushed), relaxed: diagnostics only.
std::atomic<long long> g_finished_counts[4];
}  // namespace

void internal::flush_predicate_counts() {
  PredicateCounts& c = t_predicate_counts;
  const long long values[4] = {c.orient3d_calls, c.orient3d_exact, c.insphere_calls,
                               c.insphere_exact};
  for (int k = 0; k < 4; ++k) g_finished_counts[k].fetch_add(values[k], std::memory_order_relaxed);
  c = {0, 0, 0, 0};
}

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
  const internal::PredicateCounts& c = internal::t_predicate_counts;
  auto total = [](int k) { return g_finished_counts[k].load(std::memory_order_relaxed); };
  return {total(0) + c.orient3d_calls, total(1) + c.orient3d_exact, total(2) + c.insphere_calls,
          total(3) + c.insphere_exact};
}

}  // namespace lastresort
