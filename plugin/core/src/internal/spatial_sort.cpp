#include "internal/spatial_sort.h"

#include "internal/mix64.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace lastresort::internal {
namespace {

// Spreads the low 21 bits of x so that bit i moves to bit 3i.
std::uint64_t spread_bits_by_3(std::uint64_t x) {
  x &= 0x1fffffULL;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

int count_trailing_zeros(std::uint64_t x) {  // x != 0
  int n = 0;
  while (!(x & 1)) {
    x >>= 1;
    ++n;
  }
  return n;
}

}  // namespace

std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits) {
  std::uint32_t X[3] = {x, y, z};
  const std::uint32_t top = 1u << (bits - 1);
  // Undo the excess work of the Gray code: at each level, reflect or swap the
  // lower bits so that every sub-cube is traversed in its own frame.
  for (std::uint32_t q = top; q > 1; q >>= 1) {
    const std::uint32_t p = q - 1;
    for (int i = 0; i < 3; ++i) {
      // Branch-free form of: if (X[i] & q) invert the low bits of X[0], else
      // exchange the low bits of X[0] and X[i] (a no-op for i == 0).
      const std::uint32_t set = 0u - ((X[i] & q) != 0);
      const std::uint32_t t = (X[0] ^ X[i]) & p & ~set;
      X[0] ^= (p & set) | t;
      X[i] ^= t;
    }
  }
  // Gray encode.
  X[1] ^= X[0];
  X[2] ^= X[1];
  std::uint32_t t = 0;
  for (std::uint32_t q = top; q > 1; q >>= 1)
    if (X[2] & q) t ^= q - 1;
  for (auto& c : X) c ^= t;
  return spread_bits_by_3(X[0]) << 2 | spread_bits_by_3(X[1]) << 1 | spread_bits_by_3(X[2]);
}

std::vector<std::uint64_t> hilbert_keys(PointsView points) {
  std::vector<std::uint64_t> keys(points.count);
  if (points.count == 0) return keys;
  std::array<double, 3> lo, hi;
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = points[0][k];
  for (Index i = 1; i < points.count; ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], points[i][k]);
      hi[k] = std::max(hi[k], points[i][k]);
    }
  // Halved coordinates cannot overflow when subtracted. Quantization only
  // affects locality, never correctness, so rounding here is harmless.
  double extent = 0;
  for (int k = 0; k < 3; ++k) extent = std::max(extent, 0.5 * hi[k] - 0.5 * lo[k]);
  int bits = 5;
  while (bits < kHilbertBits && (std::int64_t{1} << (3 * (bits - 5))) < points.count) ++bits;
  const double cells = static_cast<double>(1u << bits);
  const double scale = extent > 0 ? cells / extent : 0.0;
  const double max_cell = cells - 1;
  for (Index i = 0; i < points.count; ++i) {
    std::uint32_t c[3];
    for (int k = 0; k < 3; ++k) {
      double t = (0.5 * points[i][k] - 0.5 * lo[k]) * scale;
      if (!(t >= 0)) t = 0;
      if (t > max_cell) t = max_cell;
      c[k] = static_cast<std::uint32_t>(t);
    }
    keys[i] = hilbert_index(c[0], c[1], c[2], bits);
  }
  return keys;
}

std::vector<Index> sort_by_key(const std::vector<std::uint64_t>& keys) {
  // LSD radix sort of (key, index) pairs, 12 bits per pass; stable.
  struct Item {
    std::uint64_t key;
    Index index;
  };
  const std::size_t n = keys.size();
  std::vector<Item> a(n), b(n);
  std::uint64_t all_or = 0;
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = {keys[i], static_cast<Index>(i)};
    all_or |= keys[i];
  }
  constexpr int kDigitBits = 12;
  constexpr std::size_t kBuckets = std::size_t{1} << kDigitBits;
  std::vector<std::size_t> count(kBuckets);
  for (int shift = 0; shift < 64 && (all_or >> shift) != 0; shift += kDigitBits) {
    std::fill(count.begin(), count.end(), 0);
    for (const Item& it : a) ++count[(it.key >> shift) & (kBuckets - 1)];
    if (std::count(count.begin(), count.end(), n) == 1) continue;  // one bucket: no-op pass
    std::size_t sum = 0;
    for (auto& c : count) {
      const std::size_t c0 = c;
      c = sum;
      sum += c0;
    }
    for (const Item& it : a) b[count[(it.key >> shift) & (kBuckets - 1)]++] = it;
    a.swap(b);
  }
  std::vector<Index> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = a[i].index;
  return order;
}

std::vector<Index> brio_order(const std::vector<Index>& ordered, unsigned seed,
                              Index first_round) {
  const Index n = static_cast<Index>(ordered.size());
  int rounds = 1;
  while (rounds < 60 && (static_cast<std::int64_t>(first_round) << rounds) <= n) ++rounds;
  // Round of a point: the last with probability 1/2, the one before with 1/4, ...
  std::vector<std::uint8_t> round(n);
  std::vector<Index> start(rounds + 1, 0);
  const std::uint64_t salt = mix64(static_cast<std::uint64_t>(seed) + 0x5eedULL);
  for (Index i = 0; i < n; ++i) {
    const std::uint64_t h = mix64(salt ^ static_cast<std::uint64_t>(ordered[i]));
    const int level = std::min(count_trailing_zeros(h | (1ULL << 63)), rounds - 1);
    round[i] = static_cast<std::uint8_t>(rounds - 1 - level);
    ++start[round[i] + 1];
  }
  for (int r = 0; r < rounds; ++r) start[r + 1] += start[r];
  std::vector<Index> result(n);
  for (Index i = 0; i < n; ++i) result[start[round[i]]++] = ordered[i];
  return result;
}

}  // namespace lastresort::internal
