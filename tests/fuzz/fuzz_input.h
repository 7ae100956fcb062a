// Decoding fuzzer bytes into geometry: a byte cursor that never reads past the
// end (missing bytes read as 0), and coordinates that favour the hard cases
// (small-integer lattices, duplicates, NaN/inf, huge, tiny, subnormal values).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "lastresort/types.h"

namespace fuzz {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  std::size_t remaining() const { return empty() ? 0 : size_ - pos_; }
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t{byte()} << (8 * i);
    return v;
  }
  double raw_double() {
    const std::uint64_t bits = u64();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

// Values at and beyond the edges of the predicates' documented range
// ([2^-100, 2^100], predicates.h) and the special doubles.
inline double special_value(std::uint8_t k) {
  static const double table[] = {
      0.0,        -0.0,        1.0,         -1.0,       0.5,
      1e30,       -1e30,       1e-30,       -1e-30,     std::ldexp(1.0, 100),
      std::ldexp(1.0, -100),   std::ldexp(1.0, 101),    std::ldexp(1.0, -101),
      1e300,      1e-300,      std::numeric_limits<double>::max(),
      std::numeric_limits<double>::min(),   std::numeric_limits<double>::denorm_min(),
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::quiet_NaN(), 0.1, 1.0 + std::ldexp(1.0, -52), 3.0,
  };
  return table[k % (sizeof table / sizeof table[0])];
}

// Which finite coordinates a target gets: the full double range (huge, tiny,
// subnormal), or only 0 and magnitudes in the predicates' exact range
// [2^-100, 2^100] (predicates.h) for entry points that document nothing
// outside it; there the exponent of an outside value is clamped into the range.
// NaN and inf always stay: every entry point has a documented answer for them.
// `moderate` keeps every magnitude within 2^±20 of the set's scale (itself
// moved into the predicates' range), for
// targets whose floating-point quality measures lose all accuracy on needles
// spanning 2^100 (see the robustness report: tet_quality is vertex-order
// dependent there and can exceed 1).
enum class Range { full, predicates, moderate };

inline double into_range(double c, Range range, double scale) {
  if (range == Range::full || c == 0 || !std::isfinite(c)) return c;
  int e, es;
  const double m = std::frexp(c, &e);  // |m| in [0.5, 1)
  if (range == Range::predicates) return std::ldexp(m, std::clamp(e, -99, 100));
  std::frexp(scale, &es);
  es = std::clamp(es, -79, 80);  // so that es ± 20 stays inside the predicates' range
  return std::ldexp(m, std::clamp(e, es - 20, es + 20));
}

// One coordinate: mostly small integers (degenerate lattices), sometimes
// perturbed by an ulp-sized step, a special value or 8 raw bytes.
inline double coordinate(Bytes& in, double scale, Range range) {
  const std::uint8_t mode = in.byte();
  const double lattice = static_cast<double>(static_cast<int>(in.byte() % 9) - 4);
  double c;
  switch (mode % 8) {
    case 0: case 1: case 2: case 3: c = lattice * scale; break;
    case 4: c = (lattice + std::ldexp(static_cast<double>(in.byte() % 16) - 8.0, -50)) * scale; break;
    case 5: c = special_value(in.byte()); break;
    case 6: c = in.raw_double(); break;
    default: c = (lattice + static_cast<double>(in.byte()) / 256.0) * scale; break;
  }
  return into_range(c, range, scale);
}

// The global scale of a point set: exercises the whole predicate range.
inline double scale_of(std::uint8_t k) {
  static const double scales[] = {1.0, 1.0, 1.0, 1.0, 1e30 / 4, 1e-30, std::ldexp(1.0, 98),
                                  std::ldexp(1.0, -98), 1e-3, 1e6, 1e250, 1e-250};
  return scales[k % (sizeof scales / sizeof scales[0])];
}

// Up to max_points points; a point may repeat an earlier one (duplicates).
// With `finite_only`, non-finite coordinates are replaced by lattice values.
inline std::vector<lastresort::Point> points(Bytes& in, int min_points, int max_points, Range range,
                                             bool finite_only = false) {
  const double scale = scale_of(in.byte());
  const int n = min_points + in.byte() % (max_points - min_points + 1);
  std::vector<lastresort::Point> p;
  p.reserve(n);
  for (int i = 0; i < n; ++i) {
    const std::uint8_t kind = in.byte();
    if (i > 0 && kind < 24) {
      p.push_back(p[kind % i]);
      continue;
    }
    lastresort::Point q;
    for (double& c : q) {
      c = coordinate(in, scale, range);
      if (finite_only && !std::isfinite(c)) c = static_cast<double>(i % 5);
    }
    p.push_back(q);
  }
  return p;
}

// With FUZZ_PRINT set in the environment, prints the decoded points (exact
// hex floats) to stderr: for turning a finding into a unit test.
inline void maybe_print(const std::vector<lastresort::Point>& p) {
  static const bool print = std::getenv("FUZZ_PRINT") != nullptr;
  if (!print) return;
  for (std::size_t i = 0; i < p.size(); ++i)
    std::fprintf(stderr, "  {%a, %a, %a},  // %zu: %.17g %.17g %.17g\n", p[i][0], p[i][1], p[i][2], i,
                 p[i][0], p[i][1], p[i][2]);
}

// Whether every coordinate is 0 or of magnitude in [2^-100, 2^100], where the
// predicates are documented to be exact (predicates.h).
inline bool in_predicate_range(const std::vector<lastresort::Point>& p) {
  const double lo = std::ldexp(1.0, -100), hi = std::ldexp(1.0, 100);
  for (const auto& q : p)
    for (double c : q)
      if (c != 0 && !(std::fabs(c) >= lo && std::fabs(c) <= hi)) return false;
  return true;
}

}  // namespace fuzz
