// Exact oracles for the fuzz targets, independent of the core's predicates:
// GMP rationals represent every finite double exactly, so these signs are
// right for any finite input, including values outside the predicates' range.
#pragma once

#include <gmpxx.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "lastresort/errors.h"

// A failed property is a finding: print it and abort so libFuzzer keeps the input.
#define FUZZ_CHECK(cond, ...)                                          \
  do {                                                                 \
    if (!(cond)) {                                                     \
      std::fprintf(stderr, "FUZZ_CHECK failed at %s:%d: %s\n  ", __FILE__, __LINE__, #cond); \
      std::fprintf(stderr, __VA_ARGS__);                               \
      std::fprintf(stderr, "\n");                                      \
      std::abort();                                                    \
    }                                                                  \
  } while (0)

namespace fuzz {

inline int sign(const mpq_class& x) { return sgn(x); }

inline mpq_class det3(const mpq_class m[3][3]) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// A double-precision pre-check, written independently of the core's filters:
// the sign of det when |det| exceeds a bound far above the rounding error
// (Shewchuk's bounds are below 1e-14 · permanent), else 0 (ask GMP). Tiny or
// non-finite permanents also go to GMP (underflow/overflow voids the bound).
inline int safe_sign(double det, double permanent, double relative_bound) {
  if (!(permanent < 1e280) || !(permanent > 1e-280)) return 0;
  const double bound = relative_bound * permanent;
  return det > bound ? 1 : det < -bound ? -1 : 0;
}

inline int orient3d_double(const double* a, const double* b, const double* c, const double* d) {
  double m[3][3];
  const double* rows[3] = {b, c, d};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) m[i][k] = rows[i][k] - a[k];
  const double m0 = m[1][1] * m[2][2] - m[1][2] * m[2][1], m1 = m[1][0] * m[2][2] - m[1][2] * m[2][0],
               m2 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
  const double det = m[0][0] * m0 - m[0][1] * m1 + m[0][2] * m2;
  const double permanent =
      std::fabs(m[0][0]) * (std::fabs(m[1][1] * m[2][2]) + std::fabs(m[1][2] * m[2][1])) +
      std::fabs(m[0][1]) * (std::fabs(m[1][0] * m[2][2]) + std::fabs(m[1][2] * m[2][0])) +
      std::fabs(m[0][2]) * (std::fabs(m[1][0] * m[2][1]) + std::fabs(m[1][1] * m[2][0]));
  return safe_sign(det, permanent, 1e-12);
}

// Sign of det[b-a, c-a, d-a] (predicates.h convention).
inline int exact_orient3d(const double* a, const double* b, const double* c, const double* d) {
  if (const int s = orient3d_double(a, b, c, d)) return s;
  mpq_class m[3][3];
  const double* rows[3] = {b, c, d};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) m[i][k] = mpq_class(rows[i][k]) - mpq_class(a[k]);
  return sign(det3(m));
}

// Sign of the lifted determinant det[a-e, b-e, c-e, d-e | lift] in double, or 0.
inline int insphere_det_double(const double* a, const double* b, const double* c, const double* d,
                               const double* e) {
  double m[4][4], am[4][4];
  const double* rows[4] = {a, b, c, d};
  for (int i = 0; i < 4; ++i) {
    m[i][3] = 0;
    for (int k = 0; k < 3; ++k) {
      m[i][k] = rows[i][k] - e[k];
      m[i][3] += m[i][k] * m[i][k];
    }
    for (int k = 0; k < 4; ++k) am[i][k] = std::fabs(m[i][k]);
  }
  // Cofactor expansion along the lift column, with the same over absolute values.
  const auto det3 = [](const double x[3][3], bool absolute) {
    const auto t = [&](double u, double v) { return absolute ? std::fabs(u) + std::fabs(v) : u - v; };
    const double s0 = t(x[1][1] * x[2][2], x[1][2] * x[2][1]), s1 = t(x[1][0] * x[2][2], x[1][2] * x[2][0]),
                 s2 = t(x[1][0] * x[2][1], x[1][1] * x[2][0]);
    return absolute ? std::fabs(x[0][0]) * s0 + std::fabs(x[0][1]) * s1 + std::fabs(x[0][2]) * s2
                    : x[0][0] * s0 - x[0][1] * s1 + x[0][2] * s2;
  };
  double det = 0, permanent = 0;
  for (int r = 0; r < 4; ++r) {
    double minor[3][3];
    for (int i = 0, mi = 0; i < 4; ++i) {
      if (i == r) continue;
      for (int k = 0; k < 3; ++k) minor[mi][k] = m[i][k];
      ++mi;
    }
    const double term = m[r][3] * det3(minor, false);
    det += (r % 2 == 1) ? term : -term;
    permanent += am[r][3] * det3(minor, true);
  }
  return safe_sign(det, permanent, 1e-10);
}

// +1 when e is strictly inside the circumsphere of the positive tet (a,b,c,d).
inline int exact_insphere(const double* a, const double* b, const double* c, const double* d,
                          const double* e) {
  if (const int s = insphere_det_double(a, b, c, d, e)) return -s;
  mpq_class m[4][4];
  const double* rows[4] = {a, b, c, d};
  for (int i = 0; i < 4; ++i) {
    m[i][3] = 0;
    for (int k = 0; k < 3; ++k) {
      m[i][k] = mpq_class(rows[i][k]) - mpq_class(e[k]);
      m[i][3] += m[i][k] * m[i][k];
    }
  }
  // 4x4 determinant by cofactors along the lift column.
  mpq_class det = 0;
  for (int r = 0; r < 4; ++r) {
    mpq_class minor[3][3];
    for (int i = 0, mi = 0; i < 4; ++i) {
      if (i == r) continue;
      for (int k = 0; k < 3; ++k) minor[mi][k] = m[i][k];
      ++mi;
    }
    const mpq_class term = m[r][3] * det3(minor);
    if ((r + 3) % 2 == 0) det += term; else det -= term;
  }
  // det[a-e, b-e, c-e, d-e | lift] is negative when e is inside a positive tet's sphere.
  return -sign(det);
}

// Errors that may be thrown on bad input; `internal` is a broken invariant: a bug.
inline void check_error(const lastresort::Error& e, const char* where) {
  FUZZ_CHECK(e.code() != lastresort::ErrorCode::internal, "%s: internal error: %s", where, e.what());
}

}  // namespace fuzz
