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

// two_product with b already split (b == b_hi + b_lo), for scaling by one b.
inline void two_product_presplit(double a, double b, double b_hi, double b_lo, double& x,
                                 double& y) {
  x = a * b;
  double a_hi, a_lo;
  split(a, a_hi, a_lo);
  const double err1 = x - a_hi * b_hi;
  const double err2 = err1 - a_lo * b_hi;
  const double err3 = err2 - a_hi * b_lo;
  y = a_lo * b_lo - err3;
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

// ---- cores on raw arrays (lengths at run time) ----------------------------

// h = e + sign*f exactly (Fast-Expansion-Sum with zero elimination, Theorem
// 13 of the paper): take the components of both in increasing magnitude and
// sweep them into one running sum, emitting each nonzero roundoff tail.
// h needs room for ne + nf components and must not alias e or f; returns the
// length of h. sign is +1 or -1 (multiplying by it is exact).
inline int sum_into(const double* e, int ne, const double* f, int nf, double sign, double* h) {
  if (nf == 0) {
    for (int i = 0; i < ne; ++i) h[i] = e[i];
    return ne;
  }
  if (ne == 0) {
    for (int i = 0; i < nf; ++i) h[i] = sign * f[i];
    return nf;
  }
  int ie = 0, jf = 0, nh = 0;
  double ev = e[0], fv = sign * f[0];
  // Next component in increasing magnitude (ties: e first).
  const auto next = [&]() {
    double g;
    if (jf >= nf || (ie < ne && ((fv > ev) == (fv > -ev)))) {
      g = ev;
      if (++ie < ne) ev = e[ie];
    } else {
      g = fv;
      if (++jf < nf) fv = sign * f[jf];
    }
    return g;
  };
  const int total = ne + nf;
  double q = next();
  double q_new, tail;
  fast_two_sum(next(), q, q_new, tail);
  q = q_new;
  if (tail != 0.0) h[nh++] = tail;
  for (int k = 2; k < total; ++k) {
    two_sum(q, next(), q_new, tail);
    q = q_new;
    if (tail != 0.0) h[nh++] = tail;
  }
  if (q != 0.0) h[nh++] = q;
  return nh;
}

// h = e * b exactly (Scale-Expansion with zero elimination, Theorem 19).
// h needs room for 2 * ne components and must not alias e.
inline int scale_into(const double* e, int ne, double b, double* h) {
  if (ne == 0 || b == 0.0) return 0;
  double b_hi, b_lo;
  split(b, b_hi, b_lo);
  int nh = 0;
  double q, tail;
  two_product_presplit(e[0], b, b_hi, b_lo, q, tail);
  if (tail != 0.0) h[nh++] = tail;
  for (int i = 1; i < ne; ++i) {
    double p_hi, p_lo;
    two_product_presplit(e[i], b, b_hi, b_lo, p_hi, p_lo);
    double s, t;
    two_sum(q, p_lo, s, t);
    if (t != 0.0) h[nh++] = t;
    fast_two_sum(p_hi, s, q, t);
    if (t != 0.0) h[nh++] = t;
  }
  if (q != 0.0) h[nh++] = q;
  return nh;
}

// Rewrites e (length ne) in place as an equal expansion with as few
// components as the paper's Compress gives (nonadjacent, typically 2-4
// components for our determinants), so that later products stay short.
// A top-down sweep merges runs of components whose sum is exact; a bottom-up
// sweep then renormalizes. Returns the new length.
inline int compress(double* e, int ne) {
  if (ne <= 1) return ne;
  double q_big = e[ne - 1];
  int bottom = ne - 1;
  for (int i = ne - 2; i >= 0; --i) {
    double sum, tail;
    fast_two_sum(q_big, e[i], sum, tail);
    if (tail != 0.0) {
      e[bottom--] = sum;  // settled: larger than everything below
      q_big = tail;
    } else {
      q_big = sum;
    }
  }
  int top = 0;
  double q = q_big;
  for (int i = bottom + 1; i < ne; ++i) {
    double sum, tail;
    fast_two_sum(e[i], q, sum, tail);
    if (tail != 0.0) e[top++] = tail;
    q = sum;
  }
  if (q != 0.0) e[top++] = q;
  return top;
}

template <std::size_t N>
void compress(Expansion<N>& e) {
  e.n = compress(e.v, e.n);
}

// ---- fixed-capacity wrappers (worst-case sizes at compile time) -----------

template <int Sign, std::size_t M, std::size_t K>
Expansion<M + K> signed_sum(const Expansion<M>& e, const Expansion<K>& f) {
  static_assert(Sign == 1 || Sign == -1, "sign");
  Expansion<M + K> h;
  h.n = sum_into(e.v, e.n, f.v, f.n, Sign, h.v);
  return h;
}

template <std::size_t M, std::size_t K>
Expansion<M + K> sum(const Expansion<M>& e, const Expansion<K>& f) {
  return signed_sum<1>(e, f);
}

template <std::size_t M, std::size_t K>
Expansion<M + K> diff(const Expansion<M>& e, const Expansion<K>& f) {
  return signed_sum<-1>(e, f);
}

template <std::size_t N>
Expansion<2 * N> scale(const Expansion<N>& e, double b) {
  Expansion<2 * N> h;
  h.n = scale_into(e.v, e.n, b, h.v);
  return h;
}

// out = e * f (out has room for 2 * ne * nf components): the sum of e scaled
// by each component of f, accumulated in two alternating buffers.
template <std::size_t ScratchSize>
int mul_into(const double* e, int ne, const double* f, int nf, double* out) {
  if (nf == 0 || ne == 0) return 0;
  if (nf == 1) return scale_into(e, ne, f[0], out);
  double piece[ScratchSize], other[ScratchSize];
  int n = scale_into(e, ne, f[0], out);
  double* acc = out;
  double* spare = other;
  for (int j = 1; j < nf; ++j) {
    const int np = scale_into(e, ne, f[j], piece);
    n = sum_into(acc, n, piece, np, 1.0, spare);
    double* t = acc;
    acc = spare;
    spare = t;
  }
  if (acc != out)
    for (int i = 0; i < n; ++i) out[i] = acc[i];
  return n;
}

// Exact e * f for small expansions.
template <std::size_t M, std::size_t K>
Expansion<2 * M * K> mul(const Expansion<M>& e, const Expansion<K>& f) {
  Expansion<2 * M * K> h;
  h.n = mul_into<2 * M * K>(e.v, e.n, f.v, f.n, h.v);
  return h;
}

// out = e * f when the worst case for the actual lengths fits out's capacity
// C; false (out unspecified) otherwise, so callers can take a path with
// static bounds instead.
template <std::size_t C, std::size_t M, std::size_t K>
bool mul_checked(const Expansion<M>& e, const Expansion<K>& f, Expansion<C>& out) {
  if (2 * static_cast<std::size_t>(e.n) * static_cast<std::size_t>(f.n) > C) return false;
  out.n = mul_into<C>(e.v, e.n, f.v, f.n, out.v);
  return true;
}

// acc += sign * f when the result's worst case fits; false otherwise.
template <std::size_t C, std::size_t K>
bool accumulate_checked(Expansion<C>& acc, const Expansion<K>& f, double sign) {
  if (static_cast<std::size_t>(acc.n) + static_cast<std::size_t>(f.n) > C) return false;
  double tmp[C];
  const int nt = sum_into(acc.v, acc.n, f.v, f.n, sign, tmp);
  for (int i = 0; i < nt; ++i) acc.v[i] = tmp[i];
  acc.n = nt;
  return true;
}

// The exact difference a - b as an expansion of at most 2 components.
inline Expansion<2> difference(double a, double b) {
  Expansion<2> e;
  double x, y;
  two_diff(a, b, x, y);
  if (y != 0.0) e.v[e.n++] = y;
  if (x != 0.0) e.v[e.n++] = x;
  return e;
}

// Exact a*d - b*c as an expansion of at most 4 components.
inline Expansion<4> cross2(double a, double d, double b, double c) {
  return diff(product(a, d), product(b, c));
}

}  // namespace lastresort::internal
