// Spatial ordering of points for incremental construction: a 3D Hilbert curve
// order (consecutive points are close, so point location walks are short) and
// BRIO rounds on top of it (a random sample first, then denser and denser
// rounds, each in Hilbert order), which keeps the expected cost of randomized
// incremental construction while preserving locality.
#pragma once

#include <cstdint>
#include <vector>

#include "lastresort/types.h"

namespace lastresort::internal {

// Most bits per axis of the keys returned by hilbert_keys (keys have 3x as many bits).
inline constexpr int kHilbertBits = 16;

// Position of the integer cell (x, y, z), each coordinate < 2^bits, along the
// 3D Hilbert curve of order `bits` (Skilling's transpose formulation). Cells
// with consecutive indices share a face; the result has 3*bits bits.
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits);

// Hilbert keys of the points, quantized over the bounding cube of all points
// with about 2^5 cells per point along each axis (at most kHilbertBits bits per
// axis): fine enough that equal keys are rare for distinct points. Coordinates
// must be finite.
std::vector<std::uint64_t> hilbert_keys(PointsView points);

// Indices 0..#keys-1 sorted by key (stable: equal keys keep index order).
std::vector<Index> sort_by_key(const std::vector<std::uint64_t>& keys);

// BRIO: distributes `ordered` (e.g. Hilbert-sorted indices) over rounds of
// geometrically growing size (each point goes to the last round with
// probability 1/2, the one before with 1/4, ...; the first round has about
// `first_round` points), keeping the order of `ordered` inside each round.
// The assignment is a pure function of (seed, index), hence deterministic.
std::vector<Index> brio_order(const std::vector<Index>& ordered, unsigned seed,
                              Index first_round = 64);

}  // namespace lastresort::internal
