// Inline floating-point filters in front of the exact predicates, for the
// Delaunay inner loop (a call into predicates.cpp per test costs too much there).
//
// Each filter evaluates the determinant of coordinate differences in double
// precision with Shewchuk's expression trees and accepts the sign only when
// |det| > bound * permanent, where permanent is the same tree evaluated on
// absolute values and bound is Shewchuk's a-priori constant for that tree
// ("Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
// Predicates", 1997: (7 + 56 eps) eps for orient3d, (16 + 224 eps) eps for
// insphere, eps = 2^-53). Otherwise the exact predicate decides.
//
// The bounds assume no underflow or overflow. filters_are_safe() checks once
// per point set that every coordinate is 0 or has magnitude in
// [2^-150, 2^150]: then every value in the trees (at most degree 5 in
// coordinate differences) is an integer multiple of 2^-1010 (all coordinates
// are multiples of 2^-202, and rounding to nearest keeps multiples of a unit
// the exact value is a multiple of), so a nonzero value is never subnormal,
// and no value exceeds 2^800. When the check fails, the caller uses the exact
// predicates directly (Filtered = false).
// A NaN or infinite intermediate compares false and also falls to the exact path.
#pragma once

#include <cmath>

#include "lastresort/predicates.h"

namespace lastresort::internal {

inline bool filters_are_safe(const double* coords, std::int64_t count) {
  const double lo = std::ldexp(1.0, -150), hi = std::ldexp(1.0, 150);
  for (std::int64_t i = 0; i < count; ++i) {
    const double a = std::fabs(coords[i]);
    if (a != 0 && !(a >= lo && a <= hi)) return false;
  }
  return true;
}

inline constexpr double kFilterEps = 1.1102230246251565e-16;  // 2^-53
inline constexpr double kOrient3dFilter = (7.0 + 56.0 * kFilterEps) * kFilterEps;
inline constexpr double kInsphereFilter = (16.0 + 224.0 * kFilterEps) * kFilterEps;

// Sign of orient3d(a,b,c,d) of predicates.h (det[b-a, c-a, d-a]) when the
// filter certifies it, 0 when it does not (then only the exact predicate knows).
inline int orient3d_filter(const double* a, const double* b, const double* c, const double* d) {
  {
    // det[u;v;w] with u = b-a, v = c-a, w = d-a, as Shewchuk's
    // uz (vx wy - wx vy) + vz (wx uy - ux wy) + wz (ux vy - vx uy).
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
    const double vxwy = vx * wy, wxvy = wx * vy;
    const double wxuy = wx * uy, uxwy = ux * wy;
    const double uxvy = ux * vy, vxuy = vx * uy;
    const double det = uz * (vxwy - wxvy) + vz * (wxuy - uxwy) + wz * (uxvy - vxuy);
    const double permanent = (std::fabs(vxwy) + std::fabs(wxvy)) * std::fabs(uz) +
                             (std::fabs(wxuy) + std::fabs(uxwy)) * std::fabs(vz) +
                             (std::fabs(uxvy) + std::fabs(vxuy)) * std::fabs(wz);
    const double bound = kOrient3dFilter * permanent;
    return (det > bound) - (-det > bound);
  }
}

template <bool Filtered>
inline int orient3d_filtered(const double* a, const double* b, const double* c, const double* d) {
  if constexpr (Filtered) {
    const int s = orient3d_filter(a, b, c, d);
    if (s != 0) return s;
  }
  return orient3d(a, b, c, d);
}

// Sign of insphere(a,b,c,d,e) of predicates.h (+1: e inside the circumsphere
// of the positive tet (a,b,c,d)) when certified, 0 otherwise.
inline int insphere_filter(const double* a, const double* b, const double* c, const double* d,
                           const double* e) {
  {
    // D = det[(p - e, |p - e|^2)] for p = a, b, c, d (rows); e is inside the
    // sphere of a positive tet exactly when D < 0.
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
    const double abc = aez * bc - bez * ac + cez * ab;
    const double bcd = bez * cd - cez * bd + dez * bc;
    const double cda = cez * da + dez * ac + aez * cd;
    const double dab = dez * ab + aez * bd + bez * da;
    const double alift = aex * aex + aey * aey + aez * aez;
    const double blift = bex * bex + bey * bey + bez * bez;
    const double clift = cex * cex + cey * cey + cez * cez;
    const double dlift = dex * dex + dey * dey + dez * dez;
    const double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
    const double aezp = std::fabs(aez), bezp = std::fabs(bez);
    const double cezp = std::fabs(cez), dezp = std::fabs(dez);
    const double abp = std::fabs(aexbey) + std::fabs(bexaey);
    const double bcp = std::fabs(bexcey) + std::fabs(cexbey);
    const double cdp = std::fabs(cexdey) + std::fabs(dexcey);
    const double dap = std::fabs(dexaey) + std::fabs(aexdey);
    const double acp = std::fabs(aexcey) + std::fabs(cexaey);
    const double bdp = std::fabs(bexdey) + std::fabs(dexbey);
    const double permanent = (dlift * (aezp * bcp + bezp * acp + cezp * abp) +
                              clift * (dezp * abp + aezp * bdp + bezp * dap)) +
                             (blift * (cezp * dap + dezp * acp + aezp * cdp) +
                              alift * (bezp * cdp + cezp * bdp + dezp * bcp));
    const double bound = kInsphereFilter * permanent;
    return (-det > bound) - (det > bound);
  }
}

// insphere_sos of predicates.h, filtered.
template <bool Filtered>
inline int insphere_sos_filtered(const double* a, const double* b, const double* c,
                                 const double* d, const double* e, Index ia, Index ib, Index ic,
                                 Index id, Index ie) {
  if constexpr (Filtered) {
    const int s = insphere_filter(a, b, c, d, e);
    if (s != 0) return s;
  }
  return insphere_sos(a, b, c, d, e, ia, ib, ic, id, ie);
}

}  // namespace lastresort::internal
