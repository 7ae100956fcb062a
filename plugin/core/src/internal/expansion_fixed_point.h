// Exact determinants in fixed point: when a predicate's input coordinates
// are all integer multiples of one power of two 2^E with a small enough
// span (|x| / 2^E < 2^62), they are exact int64 values on that grid, the
// coordinate differences are exact int64, and the determinants are exact in
// a few 64-bit limbs (GCC/Clang 128-bit integers). That is much cheaper than expansion arithmetic and
// covers the inputs that reach the exact path most often (grids, meshes with
// regular structure: exactly coplanar/cospherical points). Other inputs
// return "not applicable" and use the expansions.
#pragma once

#include <cstdint>
#include <cstring>

namespace lastresort::internal {

using i128 = __int128;
using u128 = unsigned __int128;

// A signed 192-bit integer hi * 2^64 + lo (hi signed, lo unsigned): the
// 3x3 determinants of int64 differences (below 3 * 2^190) fit.
struct Int192 {
  i128 hi;
  std::uint64_t lo;
};

// z * m exactly, for |z| < 2^63 and |m| < 2^127.
inline Int192 mul_i64_i128(std::int64_t z, i128 m) {
  const std::uint64_t m_lo = static_cast<std::uint64_t>(m);
  const auto m_hi = static_cast<std::int64_t>(m >> 64);  // m = m_hi * 2^64 + m_lo
  const i128 p_lo = static_cast<i128>(z) * static_cast<i128>(m_lo);  // |p_lo| < 2^127
  const i128 p_hi = static_cast<i128>(z) * m_hi;                     // |p_hi| < 2^126
  return {p_hi + (p_lo >> 64), static_cast<std::uint64_t>(p_lo)};  // >> floors: exact split
}

inline Int192 add(const Int192& a, const Int192& b) {
  const std::uint64_t lo = a.lo + b.lo;
  return {a.hi + b.hi + (lo < a.lo ? 1 : 0), lo};
}

inline Int192 sub(const Int192& a, const Int192& b) {
  const std::uint64_t lo = a.lo - b.lo;
  return {a.hi - b.hi - (a.lo < b.lo ? 1 : 0), lo};
}

inline int sign(const Int192& a) { return a.hi < 0 ? -1 : (a.hi > 0 || a.lo != 0 ? 1 : 0); }

// Unsigned magnitude of a (at most 191 bits) as 3 limbs.
inline void magnitude(const Int192& a, std::uint64_t* limbs) {
  Int192 m = a;
  if (a.hi < 0) m = sub(Int192{0, 0}, a);
  limbs[0] = m.lo;
  limbs[1] = static_cast<std::uint64_t>(m.hi);
  limbs[2] = static_cast<std::uint64_t>(static_cast<u128>(m.hi) >> 64);
}

// A signed 384-bit accumulator, two's complement in 6 limbs, for sums of a
// few products below 2^320.
struct Int384 {
  std::uint64_t limb[6] = {0, 0, 0, 0, 0, 0};

  // this += sign * (f * g) for an unsigned f < 2^128 and a 3-limb magnitude g.
  void add_product(u128 f, const std::uint64_t* g, bool negative) {
    std::uint64_t p[5] = {0, 0, 0, 0, 0};  // f * g < 2^320
    const std::uint64_t f_part[2] = {static_cast<std::uint64_t>(f),
                                     static_cast<std::uint64_t>(f >> 64)};
    for (int i = 0; i < 2; ++i) {
      u128 carry = 0;
      for (int j = 0; j < 3; ++j) {
        carry += static_cast<u128>(f_part[i]) * g[j] + p[i + j];
        p[i + j] = static_cast<std::uint64_t>(carry);
        carry >>= 64;
      }
      p[i + 3] = static_cast<std::uint64_t>(carry);  // p[i + 3] is untouched so far
    }
    u128 acc = 0;
    if (!negative) {
      for (int k = 0; k < 6; ++k) {
        acc += static_cast<u128>(limb[k]) + (k < 5 ? p[k] : 0);
        limb[k] = static_cast<std::uint64_t>(acc);
        acc >>= 64;
      }
    } else {
      std::uint64_t borrow = 0;
      for (int k = 0; k < 6; ++k) {
        const std::uint64_t sub_k = k < 5 ? p[k] : 0;
        const std::uint64_t d = limb[k] - sub_k - borrow;
        borrow = (limb[k] < sub_k || (limb[k] == sub_k && borrow)) ? 1 : 0;
        limb[k] = d;
      }
    }
  }
  int sign() const {
    if (limb[5] >> 63) return -1;
    for (int k = 0; k < 6; ++k)
      if (limb[k] != 0) return 1;
    return 0;
  }
};

// Puts the coordinates of n <= 5 points on a common grid: out[i][k] * 2^E ==
// pts[i][k] exactly, with every |out[i][k]| < 2^62 (so differences fit in
// int64). The grid is the coarsest that keeps the largest magnitude below
// 2^62: scaling by 2^-E is exact, and every coordinate must then be an
// integer. False when that fails (a span of magnitudes over 62 bits, inf/NaN,
// or magnitudes so small the scale is not representable). Branch-free.
inline bool to_common_grid(const double* const* pts, int n, std::int64_t (*out)[3]) {
  double max_abs = 0.0;
  bool finite = true;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const double x = pts[i][k];
      const double a = x < 0 ? -x : x;
      finite &= a <= 1.7976931348623157e308;  // false for inf and NaN
      max_abs = a > max_abs ? a : max_abs;
    }
  if (!finite) return false;
  if (max_abs == 0.0) {
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) out[i][k] = 0;
    return true;
  }
  std::uint64_t bits;
  std::memcpy(&bits, &max_abs, sizeof bits);
  const int biased = static_cast<int>(bits >> 52);  // max_abs < 2^(biased - 1022)
  const int scale_exponent = 1084 - biased;         // |x| * 2^scale_exponent < 2^62
  if (scale_exponent < -1022 || scale_exponent > 1023) return false;
  const std::uint64_t scale_bits = static_cast<std::uint64_t>(scale_exponent + 1023) << 52;
  double scale;
  std::memcpy(&scale, &scale_bits, sizeof scale);
  bool ok = true;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const double x = pts[i][k];
      const double scaled = x * scale;  // exact unless it underflows (then not an integer)
      const auto t = static_cast<std::int64_t>(scaled);  // |scaled| < 2^62: defined
      ok &= static_cast<double>(t) == scaled;
      ok &= (scaled == 0.0) == (x == 0.0);  // underflow to 0 would lose a value
      out[i][k] = t;
    }
  return ok;
}

}  // namespace lastresort::internal
