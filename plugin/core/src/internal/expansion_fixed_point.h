// Exact determinants in fixed point: when a predicate's input coordinates
// are all integer multiples of one power of two 2^E with a small enough
// span (|x| / 2^E < 2^62), they are exact int64 values on that grid, the
// coordinate differences are exact int64, and the determinants are exact in
// a few 64-bit limbs. That is much cheaper than expansion arithmetic and
// covers the inputs that reach the exact path most often (grids, meshes with
// regular structure: exactly coplanar/cospherical points). Other inputs
// return "not applicable" and use the expansions.
#pragma once

#include <cstdint>
#include <cstring>

namespace lastresort::internal {

// Signed integer of N 64-bit limbs, two's complement, least significant first.
template <int N>
struct WideInt {
  std::uint64_t limb[N];

  static WideInt from_i128(__int128 v) {
    WideInt r;
    r.limb[0] = static_cast<std::uint64_t>(v);
    if (N > 1) r.limb[1] = static_cast<std::uint64_t>(static_cast<unsigned __int128>(v) >> 64);
    const std::uint64_t fill = v < 0 ? ~std::uint64_t{0} : 0;
    for (int i = 2; i < N; ++i) r.limb[i] = fill;
    return r;
  }
  bool negative() const { return (limb[N - 1] >> 63) != 0; }
  int sign() const {
    if (negative()) return -1;
    for (int i = 0; i < N; ++i)
      if (limb[i] != 0) return 1;
    return 0;
  }
  WideInt negated() const {
    WideInt r;
    unsigned __int128 carry = 1;
    for (int i = 0; i < N; ++i) {
      carry += static_cast<std::uint64_t>(~limb[i]);
      r.limb[i] = static_cast<std::uint64_t>(carry);
      carry >>= 64;
    }
    return r;
  }
};

// a + sign*b (sign = +1 or -1); the caller guarantees no overflow.
template <int N>
WideInt<N> add(const WideInt<N>& a, const WideInt<N>& b, int sign = 1) {
  const WideInt<N> c = sign > 0 ? b : b.negated();
  WideInt<N> r;
  unsigned __int128 carry = 0;
  for (int i = 0; i < N; ++i) {
    carry += static_cast<unsigned __int128>(a.limb[i]) + c.limb[i];
    r.limb[i] = static_cast<std::uint64_t>(carry);
    carry >>= 64;
  }
  return r;
}

// Magnitude (as unsigned limbs, least significant first) times an unsigned
// 128-bit factor, into `out` (na + 2 limbs).
inline void mul_magnitude(const std::uint64_t* a, int na, unsigned __int128 f,
                          std::uint64_t* out) {
  const std::uint64_t f_lo = static_cast<std::uint64_t>(f), f_hi = static_cast<std::uint64_t>(f >> 64);
  for (int i = 0; i < na + 2; ++i) out[i] = 0;
  for (int part = 0; part < 2; ++part) {
    const std::uint64_t g = part == 0 ? f_lo : f_hi;
    if (g == 0) continue;
    unsigned __int128 carry = 0;
    for (int i = 0; i < na; ++i) {
      carry += static_cast<unsigned __int128>(a[i]) * g + out[i + part];
      out[i + part] = static_cast<std::uint64_t>(carry);
      carry >>= 64;
    }
    for (int i = na + part; carry != 0 && i < na + 2; ++i) {
      carry += out[i];
      out[i] = static_cast<std::uint64_t>(carry);
      carry >>= 64;
    }
  }
}

// a * b exactly (|a| < 2^63, |b| < 2^127: the product is below 2^190).
inline WideInt<4> mul_i64_i128(std::int64_t a, __int128 b) {
  const bool flip = (a < 0) != (b < 0);
  const std::uint64_t a_mag = a < 0 ? 0 - static_cast<std::uint64_t>(a) : static_cast<std::uint64_t>(a);
  const unsigned __int128 b_mag =
      b < 0 ? 0 - static_cast<unsigned __int128>(b) : static_cast<unsigned __int128>(b);
  WideInt<4> r;
  mul_magnitude(&a_mag, 1, b_mag, r.limb);  // 3 limbs
  r.limb[3] = 0;
  return flip ? r.negated() : r;
}

// f * b exactly for unsigned f < 2^128 and |b| < 2^192 (product below 2^320).
inline WideInt<6> mul_u128_wide(unsigned __int128 f, const WideInt<4>& b) {
  const bool flip = b.negative();
  const WideInt<4> b_mag = flip ? b.negated() : b;
  WideInt<6> r;
  mul_magnitude(b_mag.limb, 3, f, r.limb);  // |b| < 2^192: 3 limbs; product 5 limbs
  r.limb[5] = 0;
  return flip ? r.negated() : r;
}

// Sign-extends a 4-limb value to 6 limbs.
inline WideInt<6> widen(const WideInt<4>& v) {
  WideInt<6> r;
  for (int i = 0; i < 4; ++i) r.limb[i] = v.limb[i];
  r.limb[4] = r.limb[5] = v.negative() ? ~std::uint64_t{0} : 0;
  return r;
}

// Puts the coordinates of n <= 5 points on a common grid: out[i][k] * 2^E ==
// pts[i][k] exactly, with every |out[i][k]| < 2^62 (so differences fit in
// int64). The grid is the coarsest that keeps the largest magnitude below
// 2^62: scaling by 2^-E is exact, and every coordinate must then be an
// integer. False when that fails (a span of magnitudes over 62 bits, inf/NaN,
// or magnitudes so small the scale is not representable). Branch-free.
inline bool to_common_grid(const double* const* pts, int n, std::int64_t (*out)[3]) {
  double max_abs = 0.0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const double a = pts[i][k] < 0 ? -pts[i][k] : pts[i][k];
      max_abs = a > max_abs ? a : max_abs;
    }
  std::uint64_t bits;
  std::memcpy(&bits, &max_abs, sizeof bits);
  const int biased = static_cast<int>(bits >> 52);  // max_abs < 2^(biased - 1022)
  if (max_abs == 0.0) {
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) out[i][k] = 0;
    return true;
  }
  const int scale_exponent = 1084 - biased;  // |x| * 2^scale_exponent < 2^62
  if (biased == 0x7ff || scale_exponent < -1022 || scale_exponent > 1023) return false;
  const std::uint64_t scale_bits = static_cast<std::uint64_t>(scale_exponent + 1023) << 52;
  double scale;
  std::memcpy(&scale, &scale_bits, sizeof scale);
  bool ok = true;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const double x = pts[i][k];
      const double scaled = x * scale;  // exact unless it underflows (then not an integer)
      const auto t = static_cast<std::int64_t>(scaled);
      ok &= static_cast<double>(t) == scaled;
      ok &= (scaled == 0.0) == (x == 0.0);  // underflow to 0 would lose a value
      out[i][k] = t;
    }
  return ok;
}

}  // namespace lastresort::internal
