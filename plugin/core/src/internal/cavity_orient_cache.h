// orient3d over cavity vertex ids, memoized: each (plane, point) pair is
// evaluated once per cavity, and a repeated vertex gives 0 without arithmetic
// (a filtered predicate pays its exact fallback for every exact zero).
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "internal/flat_key_map.h"
#include "lastresort/predicates.h"
#include "lastresort/types.h"

namespace lastresort::internal {

// Rows of a fixed number of bytes, carved from large blocks: stable
// addresses and one allocation per block instead of one per row.
template <class Byte>
class RowPool {
 public:
  explicit RowPool(Index row_length) : n_(static_cast<std::size_t>(row_length)) {}
  Byte* allocate() {
    if (current_ == blocks_.size() || used_ + n_ > blocks_[current_].size) {
      if (current_ < blocks_.size()) ++current_;  // the next kept block, if it is large enough
      if (current_ == blocks_.size() || blocks_[current_].size < n_) {
        // Blocks double from a few dozen rows: most cavities are tiny, and a
        // large first block per cavity cost more in page faults than the search.
        const std::size_t last = blocks_.empty() ? 0 : blocks_.back().size;
        const std::size_t size = std::max(std::min(kBlockSize, 2 * std::max(last, 32 * n_)), n_);
        blocks_.resize(current_);  // drops kept blocks too small for this row length
        blocks_.push_back({std::unique_ptr<Byte[]>(new Byte[size]), size});
      }
      used_ = 0;
    }
    Byte* row = blocks_[current_].data.get() + used_;
    used_ += n_, stored_ += n_;
    return row;
  }
  // Forgets every row (their memory is reused) for rows of a new length; keeps
  // at most a few blocks, so one large cavity does not hold memory for good.
  void reset(Index row_length) {
    n_ = static_cast<std::size_t>(row_length);
    if (blocks_.size() > kKeptBlocks) blocks_.resize(kKeptBlocks);
    current_ = 0, used_ = 0, stored_ = 0;
  }
  std::size_t stored() const { return stored_; }
  std::size_t row_length() const { return n_; }

 private:
  static constexpr std::size_t kBlockSize = std::size_t{1} << 16;
  static constexpr std::size_t kKeptBlocks = 4;
  struct Block {
    std::unique_ptr<Byte[]> data;
    std::size_t size;
  };
  std::size_t n_;
  std::vector<Block> blocks_;
  std::size_t current_ = 0, used_ = 0, stored_ = 0;
};

// Signs are stored per plane: for the sorted triangle (a, b, c), a lazily
// filled row of orient3d(a, b, c, d) over every cavity point d: a byte per
// sign, or in cavities of more than kPackedFrom points two bits (bytes made
// a 150-point cavity's search hold 30 MB, and two such searches side by side
// were a large recovery's peak memory; on small cavities the unpacking cost
// a tenth of the search's time). A query costs one table look-up of its
// plane (often the previous plane again) and one byte; callers testing many
// points against one plane fetch it once.
class OrientCache {
 public:
  OrientCache(const double* xyz, Index point_count) : xyz_(xyz), n_(point_count) {}

  // Forgets every sign, for another cavity's points (memory is kept for reuse).
  void reset(const double* xyz, Index point_count) {
    xyz_ = xyz, n_ = point_count;
    packed_ = n_ > kPackedFrom;
    rows_.clear();
    pool_.reset(row_bytes(n_));
    dense_.assign(dense_size(n_), nullptr);
    last_key_ = 0, last_row_ = nullptr;
  }

  // An oriented plane through three distinct cavity points.
  struct Plane {
    std::uint8_t* row;  // signs by point for the sorted vertex order; nullptr past the memo cap
    int parity;        // +1 when (a, b, c) is an even permutation of the sorted order
    Index a, b, c;     // sorted
  };

  Plane plane(Index a, Index b, Index c) {
    int parity = 1;
    if (a > b) std::swap(a, b), parity = -parity;
    if (b > c) std::swap(b, c), parity = -parity;
    if (a > b) std::swap(a, b), parity = -parity;
    return {plane_row(a, b, c), parity, a, b, c};
  }

  // Sign of orient3d(plane, p_d); 0 for the plane's own vertices.
  int side(const Plane& pl, Index d) {
    if (pl.row == nullptr)
      return d == pl.a || d == pl.b || d == pl.c
                 ? 0
                 : pl.parity * orient3d(p(pl.a), p(pl.b), p(pl.c), p(d));
    if (!packed_) {
      auto& s = reinterpret_cast<std::int8_t&>(pl.row[d]);
      if (s == kUnknownByte) s = static_cast<std::int8_t>(orient3d(p(pl.a), p(pl.b), p(pl.c), p(d)));
      return pl.parity * s;
    }
    std::uint8_t& byte = pl.row[d >> 2];
    const int shift = 2 * (d & 3);
    unsigned code = byte >> shift & 3u;
    if (code == kUnknown) {
      code = encode(orient3d(p(pl.a), p(pl.b), p(pl.c), p(d)));
      byte = static_cast<std::uint8_t>(byte | code << shift);
    }
    return pl.parity * decode(code);
  }

  // Sign of orient3d(p_a, p_b, p_c, p_d).
  int operator()(Index a, Index b, Index c, Index d) {
    if (a == b || a == c || a == d || b == c || b == d || c == d) return 0;
    return side(plane(a, b, c), d);
  }

 private:
  // A byte holds the sign itself, or kUnknownByte. Two-bit codes: 0 unknown
  // (so a zeroed row knows nothing), 1 positive, 2 negative, 3 zero.
  static constexpr std::int8_t kUnknownByte = 2;
  static constexpr unsigned kUnknown = 0;
  static unsigned encode(int sign) { return sign > 0 ? 1u : sign < 0 ? 2u : 3u; }
  static int decode(unsigned code) { return code == 1u ? 1 : code == 2u ? -1 : 0; }
  // Rows of more points pack their signs.
  static constexpr Index kPackedFrom = 96;
  std::size_t row_bytes(Index n) const {
    return packed_ ? (static_cast<std::size_t>(n) + 3) / 4 : static_cast<std::size_t>(n);
  }
  // Beyond this many stored signs, new planes are evaluated without memo.
  static constexpr std::size_t kMaxSigns = std::size_t{1} << 26;

  // The row of the sorted triangle a < b < c; stable while this object lives.
  std::uint8_t* plane_row(Index a, Index b, Index c) {
    if (!dense_.empty()) {
      // Combinatorial index of the sorted triple: no hashing on small cavities.
      const std::size_t ua = a, ub = b, uc = c;
      std::uint8_t*& row = dense_[uc * (uc - 1) * (uc - 2) / 6 + ub * (ub - 1) / 2 + ua];
      if (row == nullptr) row = new_row(a, b, c);
      return row;
    }
    // a < b < c, so the key is never 0 (the empty-slot marker).
    const std::uint64_t key = static_cast<std::uint64_t>(a) << 42 |
                              static_cast<std::uint64_t>(b) << 21 | static_cast<std::uint64_t>(c);
    if (key == last_key_) return last_row_;
    std::uint8_t* row;
    if (std::uint8_t* const* found = rows_.find(key)) {
      row = *found;
    } else {
      row = new_row(a, b, c);
      if (row == nullptr) return nullptr;
      rows_.insert(key, row);
    }
    last_key_ = key, last_row_ = row;
    return row;
  }

  std::uint8_t* new_row(Index a, Index b, Index c) {
    const std::size_t bytes = pool_.row_length();
    if ((packed_ ? 4 : 1) * (pool_.stored() + bytes) > kMaxSigns) return nullptr;
    std::uint8_t* row = pool_.allocate();
    if (!packed_) {
      std::fill(row, row + bytes, static_cast<std::uint8_t>(kUnknownByte));
      row[a] = row[b] = row[c] = 0;  // exact zeros, known without arithmetic
      return row;
    }
    std::fill(row, row + bytes, std::uint8_t{0});
    for (Index v : {a, b, c})
      row[v >> 2] = static_cast<std::uint8_t>(row[v >> 2] | encode(0) << 2 * (v & 3));
    return row;
  }

  // Entries of the direct table of planes: one per sorted triple, or none
  // (then planes are hashed) when there are too many.
  static std::size_t dense_size(Index n) {
    const std::size_t un = n > 0 ? static_cast<std::size_t>(n) : 0;
    const std::size_t triples = un >= 3 ? un * (un - 1) * (un - 2) / 6 : 0;
    return triples <= kMaxDenseTriples ? triples : 0;
  }
  // Cavities up to 117 points index their planes directly (C(117, 3) < 2^18;
  // 2 MB of row pointers, cleared per cavity). The larger cavities of
  // recovery at 320k triangles (100-200 points) spent a tenth of their time
  // hashing planes at 2^16; their searches were 5% faster at 2^18, and only
  // 1% more at 2^20 (8 MB).
  static constexpr std::size_t kMaxDenseTriples = std::size_t{1} << 18;

  const double* p(Index i) const { return xyz_ + 3 * static_cast<std::size_t>(i); }
  const double* xyz_;
  Index n_;
  bool packed_ = n_ > kPackedFrom;
  FlatKeyMap<std::uint8_t*> rows_{8};
  RowPool<std::uint8_t> pool_{static_cast<Index>(row_bytes(n_))};
  // By sorted triple, when small.
  std::vector<std::uint8_t*> dense_ = std::vector<std::uint8_t*>(dense_size(n_), nullptr);
  std::uint64_t last_key_ = 0;
  std::uint8_t* last_row_ = nullptr;
};

}  // namespace lastresort::internal
