// The predicates of the Delaunay inner loop: the inline floating-point filters
// of predicates_inline.h, then the exact predicates of predicates.h (the
// symbolic perturbation for insphere) when the filter cannot certify a sign.
// Filtered = false uses the exact predicates directly.
#pragma once

#include <cmath>
#include <cstdint>

#include "internal/predicates_inline.h"
#include "lastresort/predicates.h"

namespace lastresort::internal {

// The filters' error bounds assume no underflow or overflow, and the exact
// predicates are exact when every coordinate is 0 or of magnitude in
// [2^-100, 2^100] (predicates.h). Inside that range the filters are used;
// outside it the exact predicates decide every test.
inline bool filters_are_safe(const double* coords, std::int64_t count) {
  const double lo = std::ldexp(1.0, -100), hi = std::ldexp(1.0, 100);
  for (std::int64_t i = 0; i < count; ++i) {
    const double a = std::fabs(coords[i]);
    if (a != 0 && !(a >= lo && a <= hi)) return false;
  }
  return true;
}

// orient3d of predicates.h (sign of det[b-a, c-a, d-a]).
template <bool Filtered>
inline int orient3d_filtered(const double* a, const double* b, const double* c, const double* d) {
  if constexpr (Filtered) {
    const int s = orient3d_filter(a, b, c, d);
    if (__builtin_expect(s != 0, 1)) return s;
  }
  return orient3d(a, b, c, d);
}

// Sign of insphere(a,b,c,d,e) of predicates.h (+1: e inside the circumsphere
// of the positive tet (a,b,c,d)) when the filter certifies it, else 0.
inline int insphere_filter(const double* a, const double* b, const double* c, const double* d,
                           const double* e) {
  return -insphere_det_filter(a, b, c, d, e);
}

// insphere_sos of predicates.h, filtered.
template <bool Filtered>
inline int insphere_sos_filtered(const double* a, const double* b, const double* c,
                                 const double* d, const double* e, Index ia, Index ib, Index ic,
                                 Index id, Index ie) {
  if constexpr (Filtered) {
    const int s = insphere_filter(a, b, c, d, e);
    if (__builtin_expect(s != 0, 1)) return s;
  }
  return insphere_sos(a, b, c, d, e, ia, ib, ic, id, ie);
}

}  // namespace lastresort::internal
