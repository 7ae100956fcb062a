// orient3d over cavity vertex ids, memoized: each 4-set of vertices is
// evaluated once per cavity, and a repeated vertex gives 0 without arithmetic
// (a filtered predicate pays its exact fallback for every exact zero).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "lastresort/predicates.h"
#include "lastresort/types.h"

namespace lastresort::internal {

// Open addressing map from a nonzero 64-bit key to a small value; keys are
// never removed. Probing order depends only on the keys: deterministic.
template <class Value>
class FlatKeyMap {
 public:
  explicit FlatKeyMap(std::size_t capacity_log2 = 10)
      : keys_(std::size_t{1} << capacity_log2, 0), values_(keys_.size()) {}

  // Pointer to the stored value, or nullptr.
  const Value* find(std::uint64_t key) const {
    for (std::size_t i = slot(key);; i = (i + 1) & (keys_.size() - 1)) {
      if (keys_[i] == key) return &values_[i];
      if (keys_[i] == 0) return nullptr;
    }
  }

  void insert(std::uint64_t key, Value value) {
    if (2 * (size_ + 1) > keys_.size()) grow();
    place(key, value);
  }

  std::size_t size() const { return size_; }

 private:
  std::size_t slot(std::uint64_t key) const {
    key ^= key >> 29;
    key *= 0xbf58476d1ce4e5b9ULL;
    key ^= key >> 32;
    return static_cast<std::size_t>(key) & (keys_.size() - 1);
  }
  void place(std::uint64_t key, Value value) {
    std::size_t i = slot(key);
    while (keys_[i] != 0 && keys_[i] != key) i = (i + 1) & (keys_.size() - 1);
    if (keys_[i] == 0) ++size_;
    keys_[i] = key;
    values_[i] = value;
  }
  void grow() {
    std::vector<std::uint64_t> keys(keys_.size() * 2, 0);
    std::vector<Value> values(keys.size());
    std::swap(keys, keys_);
    std::swap(values, values_);
    size_ = 0;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] != 0) place(keys[i], values[i]);
  }

  std::vector<std::uint64_t> keys_;
  std::vector<Value> values_;
  std::size_t size_ = 0;
};

class OrientCache {
 public:
  explicit OrientCache(const double* xyz) : xyz_(xyz) {}

  // Sign of orient3d(p_a, p_b, p_c, p_d).
  int operator()(Index a, Index b, Index c, Index d) {
    if (a == b || a == c || a == d || b == c || b == d || c == d) return 0;
    // Sort ascending, tracking the permutation parity.
    int parity = 1;
    if (a > b) std::swap(a, b), parity = -parity;
    if (c > d) std::swap(c, d), parity = -parity;
    if (a > c) std::swap(a, c), parity = -parity;
    if (b > d) std::swap(b, d), parity = -parity;
    if (b > c) std::swap(b, c), parity = -parity;
    const std::uint64_t key = static_cast<std::uint64_t>(a) << 48 |
                              static_cast<std::uint64_t>(b) << 32 |
                              static_cast<std::uint64_t>(c) << 16 | static_cast<std::uint64_t>(d);
    if (const std::int8_t* s = signs_.find(key)) return parity * *s;
    const std::int8_t s = static_cast<std::int8_t>(orient3d(p(a), p(b), p(c), p(d)));
    signs_.insert(key, s);
    return parity * s;
  }

 private:
  const double* p(Index i) const { return xyz_ + 3 * static_cast<std::size_t>(i); }
  const double* xyz_;
  FlatKeyMap<std::int8_t> signs_;
};

}  // namespace lastresort::internal
