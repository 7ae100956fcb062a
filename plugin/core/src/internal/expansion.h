// Exact floating-point expansion arithmetic (Shewchuk 1997, "Adaptive
// precision floating-point arithmetic and fast robust geometric predicates").
//
// An expansion is a sum of doubles, nonoverlapping, stored in increasing order
// of magnitude, with zero components removed; its value is exact. Sizes are
// compile-time capacities (worst case), so nothing is heap allocated; the
// length in use is `n`. The algorithms assume IEEE-754 binary64 arithmetic
// with round-to-nearest-even and no FMA contraction (-ffp-contract=off), and
// are exact as long as no intermediate value overflows or underflows.
#pragma once

#include <cstddef>

namespace lastresort::internal {

// x + y == a + b exactly, with x = fl(a + b); requires |a| >= |b| (or a == 0).
inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  y = b - b_virtual;
}

// x + y == a + b exactly, with x = fl(a + b); no precondition on magnitudes.
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  const double a_virtual = x - b_virtual;
  const double b_roundoff = b - b_virtual;
  const double a_roundoff = a - a_virtual;
  y = a_roundoff + b_roundoff;
}

// x + y == a - b exactly, with x = fl(a - b).
inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double b_virtual = a - x;
  const double a_virtual = x + b_virtual;
  const double b_roundoff = b_virtual - b;
  const double a_roundoff = a - a_virtual;
  y = a_roundoff + b_roundoff;
}

// Dekker's split: a == hi + lo, each with at most 26 significant bits.
inline void split(double a, double& hi, double& lo) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double c = kSplitter * a;
  const double a_big = c - a;
  hi = c - a_big;
  lo = a - hi;
}

// x + y == a * b exactly, with x = fl(a * b) (Dekker/Veltkamp, no FMA).
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  double a_hi, a_lo, b_hi, b_lo;
  split(a, a_hi, a_lo);
  split(b, b_hi, b_lo);
  const double err1 = x - a_hi * b_hi;
  const double err2 = err1 - a_lo * b_hi;
  const double err3 = err2 - a_hi * b_lo;
  y = a_lo * b_lo - err3;
}

template <std::size_t N>
struct Expansion {
  double v[N];  // left uninitialized on purpose: only v[0..n) is meaningful
  int n = 0;

  // Sign of the exact value: the largest component dominates the rest.
  int sign() const { return n == 0 ? 0 : (v[n - 1] > 0.0 ? 1 : -1); }
  // Floating-point approximation (diagnostic / ordering only).
  double estimate() const {
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += v[i];
    return s;
  }
};

// The exact product a*b as a 2-component expansion.
inline Expansion<2> product(double a, double b) {
  Expansion<2> e;
  double x, y;
  two_product(a, b, x, y);
  if (y != 0.0) e.v[e.n++] = y;
  if (x != 0.0) e.v[e.n++] = x;
  return e;
}

template <std::size_t N>
Expansion<N> negated(const Expansion<N>& e) {
  Expansion<N> r;
  r.n = e.n;
  for (int i = 0; i < e.n; ++i) r.v[i] = -e.v[i];
  return r;
}

// Exact e + f (Fast-Expansion-Sum with zero elimination, Theorem 13 of the
// paper): merge the components by magnitude, then sweep them into one
// running sum, emitting each roundoff tail that is nonzero.
template <std::size_t M, std::size_t K>
Expansion<M + K> sum(const Expansion<M>& e, const Expansion<K>& f) {
  Expansion<M + K> h;
  if (e.n == 0) {
    h.n = f.n;
    for (int i = 0; i < f.n; ++i) h.v[i] = f.v[i];
    return h;
  }
  if (f.n == 0) {
    h.n = e.n;
    for (int i = 0; i < e.n; ++i) h.v[i] = e.v[i];
    return h;
  }
  // Merge into h.v (temporarily) in increasing magnitude.
  double g[M + K];
  int ie = 0, jf = 0, ng = 0;
  while (ie < e.n && jf < f.n) {
    const double ev = e.v[ie], fv = f.v[jf];
    if ((fv > ev) == (fv > -ev)) {  // |ev| < |fv|, or equal magnitudes
      g[ng++] = ev;
      ++ie;
    } else {
      g[ng++] = fv;
      ++jf;
    }
  }
  while (ie < e.n) g[ng++] = e.v[ie++];
  while (jf < f.n) g[ng++] = f.v[jf++];

  double q = g[0];
  double q_new, tail;
  int k = 1;
  if (ng > 1) {
    fast_two_sum(g[1], q, q_new, tail);
    q = q_new;
    if (tail != 0.0) h.v[h.n++] = tail;
    k = 2;
  }
  for (; k < ng; ++k) {
    two_sum(q, g[k], q_new, tail);
    q = q_new;
    if (tail != 0.0) h.v[h.n++] = tail;
  }
  if (q != 0.0 || h.n == 0) h.v[h.n++] = q;
  if (h.n == 1 && h.v[0] == 0.0) h.n = 0;
  return h;
}

template <std::size_t M, std::size_t K>
Expansion<M + K> diff(const Expansion<M>& e, const Expansion<K>& f) {
  return sum(e, negated(f));
}

// Exact e * b (Scale-Expansion with zero elimination, Theorem 19).
template <std::size_t N>
Expansion<2 * N> scale(const Expansion<N>& e, double b) {
  Expansion<2 * N> h;
  if (e.n == 0 || b == 0.0) return h;
  double q, tail;
  two_product(e.v[0], b, q, tail);
  if (tail != 0.0) h.v[h.n++] = tail;
  for (int i = 1; i < e.n; ++i) {
    double p_hi, p_lo;
    two_product(e.v[i], b, p_hi, p_lo);
    double s, t;
    two_sum(q, p_lo, s, t);
    if (t != 0.0) h.v[h.n++] = t;
    fast_two_sum(p_hi, s, q, t);
    if (t != 0.0) h.v[h.n++] = t;
  }
  if (q != 0.0 || h.n == 0) h.v[h.n++] = q;
  if (h.n == 1 && h.v[0] == 0.0) h.n = 0;
  return h;
}

// Exact a*d - b*c as an expansion of at most 4 components.
inline Expansion<4> cross2(double a, double d, double b, double c) {
  return diff(product(a, d), product(b, c));
}

}  // namespace lastresort::internal
