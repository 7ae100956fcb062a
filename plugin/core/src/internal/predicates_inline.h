// Inline filtered predicates, for hot loops in the core (Delaunay insertion,
// cavity search) that want the fast path inlined: orient3d_inline and
// insphere_inline give exactly the results of orient3d / insphere (and count
// in the same predicate_counters), with only the rare exact fallback out of line.
#pragma once

#include <cmath>

// The error bounds assume IEEE rounding of every operation as written.
#if defined(__FAST_MATH__)
#error "lastresort predicates must not be compiled with -ffast-math"
#endif

#if defined(__GNUC__) || defined(__clang__)
#define LASTRESORT_LIKELY(x) __builtin_expect(!!(x), 1)
#define LASTRESORT_NOINLINE __attribute__((noinline))
#else
#define LASTRESORT_LIKELY(x) (x)
#define LASTRESORT_NOINLINE
#endif

namespace lastresort::internal {

inline constexpr double kEps = 1.1102230246251565e-16;  // 2^-53, half an ulp of 1
// A-priori forward error bounds of the double-precision determinants of
// rounded coordinate differences (Shewchuk 1997, "errboundA"), relative to the
// permanent (same expression with absolute values).
inline constexpr double kOrient2dBound = (3.0 + 16.0 * kEps) * kEps;
inline constexpr double kOrient3dBound = (7.0 + 56.0 * kEps) * kEps;
inline constexpr double kInsphereBound = (16.0 + 224.0 * kEps) * kEps;

// Per-thread counts of predicate calls and exact fallbacks (diagnostics). A
// counter shared by threads costs a cache-line transfer between cores on every
// call (it was most of orient3d's time in two-thread runs); these are plain
// thread-local increments. A trivial type with the initial-exec model: no
// guard and no lookup call on access. The library's worker threads add theirs
// to the process totals when they finish (flush_predicate_counts).
struct PredicateCounts {
  long long orient3d_calls, orient3d_exact, insphere_calls, insphere_exact;
};
// Defined here (an inline variable, constant-initialized): every file then
// knows it needs no dynamic initialization and accesses it directly, with no
// per-access wrapper call.
inline thread_local PredicateCounts t_predicate_counts
    __attribute__((tls_model("initial-exec"))) = {0, 0, 0, 0};
// Adds this thread's counts to the process totals and clears them.
void flush_predicate_counts();

// Exact signs (out of line, slow): orient3d, and D = the 5x5 lifted
// determinant det[(p, |p|^2, 1)] for p = a..e (insphere = -sign(D)).
int orient3d_exact(const double* a, const double* b, const double* c, const double* d);
int insphere_det_exact(const double* a, const double* b, const double* c, const double* d,
                       const double* e);
// The exact methods behind those two, exposed so tests can check each one:
// fixed point (true and the sign when all coordinates fit one binary grid of
// 62 bits), expansions on exact differences (always applicable), and the
// statically bounded homogeneous form that the latter falls back to when its
// products would not fit its buffers.
bool orient3d_fixed_point(const double* a, const double* b, const double* c, const double* d,
                          int& sign);
int orient3d_expansion_exact(const double* a, const double* b, const double* c,
                             const double* d);
bool insphere_det_fixed_point(const double* a, const double* b, const double* c,
                              const double* d, const double* e, int& sign);
int insphere_det_expansion_exact(const double* a, const double* b, const double* c,
                                 const double* d, const double* e);
int insphere_det_homogeneous(const double* a, const double* b, const double* c,
                             const double* d, const double* e);

// Sign of det if |det| > bound, else 0 ("not certified": det may be 0 only
// when the exact value could be anything within the bound).
inline int certified_sign(double det, double bound) { return (det > bound) - (det < -bound); }

// Filtered orient3d: the sign, or 0 when the filter cannot certify it.
inline int orient3d_filter(const double* a, const double* b, const double* c, const double* d) {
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

// Filtered sign of D (see insphere_det_exact), or 0 when not certified.
inline int insphere_det_filter(const double* a, const double* b, const double* c,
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

inline int orient3d_inline(const double* a, const double* b, const double* c, const double* d) {
  ++t_predicate_counts.orient3d_calls;
  const int s = orient3d_filter(a, b, c, d);
  if (LASTRESORT_LIKELY(s != 0)) return s;
  ++t_predicate_counts.orient3d_exact;
  return orient3d_exact(a, b, c, d);
}

inline int insphere_inline(const double* a, const double* b, const double* c, const double* d,
                           const double* e) {
  ++t_predicate_counts.insphere_calls;
  const int s = insphere_det_filter(a, b, c, d, e);
  if (LASTRESORT_LIKELY(s != 0)) return -s;
  ++t_predicate_counts.insphere_exact;
  return -insphere_det_exact(a, b, c, d, e);
}

}  // namespace lastresort::internal
