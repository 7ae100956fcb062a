// The predicates of the Delaunay inner loop: the inline floating-point filters
// of predicates_inline.h, then the exact predicates of predicates.h (the
// symbolic perturbation for insphere) when the filter cannot certify a sign.
// Filtered = false uses the exact predicates directly.
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

#if defined(__SSE2__)
// insphere_det_filter of predicates_inline.h evaluated two lanes at a time:
// the same expression tree for D (Shewchuk's insphere, e as the origin), each
// lane an IEEE double operation (no FMA), so the same a-priori bound
// |error| <= kInsphereBound * permanent applies, here with a cheaper upper
// bound of the permanent (below). Lanes pair the points as (a, c) and (b, d).
// Returns the certified sign of D, or 0.
inline int insphere_det_filter_sse2(const double* a, const double* b, const double* c,
                                    const double* d, const double* e) {
  const __m128d exy = _mm_loadu_pd(e);
  const __m128d ez = _mm_set1_pd(e[2]);
  const __m128d axy = _mm_sub_pd(_mm_loadu_pd(a), exy);  // (aex, aey)
  const __m128d bxy = _mm_sub_pd(_mm_loadu_pd(b), exy);
  const __m128d cxy = _mm_sub_pd(_mm_loadu_pd(c), exy);
  const __m128d dxy = _mm_sub_pd(_mm_loadu_pd(d), exy);
  const __m128d z_ac = _mm_sub_pd(_mm_setr_pd(a[2], c[2]), ez);  // (aez, cez)
  const __m128d z_bd = _mm_sub_pd(_mm_setr_pd(b[2], d[2]), ez);  // (bez, dez)
  auto swap = [](__m128d v) { return _mm_shuffle_pd(v, v, 1); };
  const __m128d sign_mask = _mm_set1_pd(-0.0);
  auto abs = [&](__m128d v) { return _mm_andnot_pd(sign_mask, v); };
  const __m128d neg_lo = _mm_setr_pd(-0.0, 0.0);  // xor: negate lane 0 only

  // Products of the 2x2 minors: (p.x * q.y, p.y * q.x).
  const __m128d m_ab = _mm_mul_pd(axy, swap(bxy)), m_cd = _mm_mul_pd(cxy, swap(dxy));
  const __m128d m_bc = _mm_mul_pd(bxy, swap(cxy)), m_da = _mm_mul_pd(dxy, swap(axy));
  const __m128d m_ac = _mm_mul_pd(axy, swap(cxy)), m_bd = _mm_mul_pd(bxy, swap(dxy));
  const __m128d ab_cd = _mm_sub_pd(_mm_unpacklo_pd(m_ab, m_cd), _mm_unpackhi_pd(m_ab, m_cd));
  const __m128d bc_da = _mm_sub_pd(_mm_unpacklo_pd(m_bc, m_da), _mm_unpackhi_pd(m_bc, m_da));
  const __m128d ac_bd = _mm_sub_pd(_mm_unpacklo_pd(m_ac, m_bd), _mm_unpackhi_pd(m_ac, m_bd));
  const __m128d ac_ac = _mm_unpacklo_pd(ac_bd, ac_bd), bd_bd = _mm_unpackhi_pd(ac_bd, ac_bd);

  // (abc, cda) = (aez bc - bez ac + cez ab, cez da + dez ac + aez cd)
  const __m128d abc_cda =
      _mm_add_pd(_mm_add_pd(_mm_mul_pd(z_ac, bc_da), _mm_mul_pd(_mm_xor_pd(z_bd, neg_lo), ac_ac)),
                 _mm_mul_pd(swap(z_ac), ab_cd));
  // (bcd, dab) = (bez cd - cez bd + dez bc, dez ab + aez bd + bez da)
  const __m128d bcd_dab = _mm_add_pd(
      _mm_add_pd(_mm_mul_pd(z_bd, swap(ab_cd)), _mm_mul_pd(_mm_xor_pd(swap(z_ac), neg_lo), bd_bd)),
      _mm_mul_pd(swap(z_bd), bc_da));

  // Lifts (x^2 + y^2) + z^2: (alift, clift) and (blift, dlift).
  const __m128d sa = _mm_mul_pd(axy, axy), sb = _mm_mul_pd(bxy, bxy);
  const __m128d sc = _mm_mul_pd(cxy, cxy), sd = _mm_mul_pd(dxy, dxy);
  const __m128d lift_ac = _mm_add_pd(_mm_add_pd(_mm_unpacklo_pd(sa, sc), _mm_unpackhi_pd(sa, sc)),
                                     _mm_mul_pd(z_ac, z_ac));
  const __m128d lift_bd = _mm_add_pd(_mm_add_pd(_mm_unpacklo_pd(sb, sd), _mm_unpackhi_pd(sb, sd)),
                                     _mm_mul_pd(z_bd, z_bd));

  // D = (dlift abc - clift dab) + (blift cda - alift bcd)
  const __m128d halves = _mm_sub_pd(_mm_mul_pd(swap(lift_bd), abc_cda),
                                    _mm_mul_pd(swap(lift_ac), swap(bcd_dab)));
  const double det = _mm_cvtsd_f64(_mm_add_sd(halves, _mm_unpackhi_pd(halves, halves)));

  // Bound on the permanent P (the tree of D on absolute values, which
  // Shewchuk's bound multiplies): with Mx, My, Mz the largest absolute x, y, z
  // differences and L = Mx^2 + My^2 + Mz^2, every lift is <= L and every 3x3
  // term is <= 6 Mx My Mz, so P <= 24 L Mx My Mz in exact arithmetic. The
  // factor 1.0001 covers the rounding of P's and of this bound's evaluation
  // (each at most a (1 + 2^-53) factor per operation, a dozen operations).
  const __m128d m_xy = _mm_max_pd(_mm_max_pd(abs(axy), abs(bxy)), _mm_max_pd(abs(cxy), abs(dxy)));
  const __m128d m_zz = _mm_max_pd(abs(z_ac), abs(z_bd));
  const double mx = _mm_cvtsd_f64(m_xy), my = _mm_cvtsd_f64(_mm_unpackhi_pd(m_xy, m_xy));
  const double mz = _mm_cvtsd_f64(_mm_max_sd(m_zz, _mm_unpackhi_pd(m_zz, m_zz)));
  const double permanent = 24.0 * 1.0001 * ((mx * mx + my * my + mz * mz) * (mx * my * mz));
  return certified_sign(det, kInsphereBound * permanent);
}
#endif

// Sign of insphere(a,b,c,d,e) of predicates.h (+1: e inside the circumsphere
// of the positive tet (a,b,c,d)) when the filter certifies it, else 0.
inline int insphere_filter(const double* a, const double* b, const double* c, const double* d,
                           const double* e) {
#if defined(__SSE2__)
  return -insphere_det_filter_sse2(a, b, c, d, e);
#else
  return -insphere_det_filter(a, b, c, d, e);
#endif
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
