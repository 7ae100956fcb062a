// Open addressing map from a nonzero 64-bit key to a small value, for the
// per-cavity tables of the search (memoized predicates, the active faces):
// linear probing, erase by backward shift, and a clear that keeps the memory
// for the next cavity. Probing order depends only on the keys: deterministic.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace lastresort::internal {

template <class Value>
class FlatKeyMap {
 public:
  // `max_load_percent`: how full the table gets before it doubles. Half full
  // keeps probe runs short for the search's hot tables; a large table that is
  // read seldom can be fuller (a doubling holds both tables at once). At most
  // 95: a probe ends at an empty slot.
  explicit FlatKeyMap(std::size_t capacity_log2 = 10, int max_load_percent = 50)
      : initial_(std::size_t{1} << capacity_log2),
        max_load_percent_(std::clamp(max_load_percent, 1, 95)),
        keys_(initial_, 0),
        values_(keys_.size()) {}

  // Empties the map for the next cavity. The table keeps its size while the
  // last cavity used a fair part of it, so clearing costs about what filling
  // it did; after a cavity much smaller than the table it starts small again.
  void clear() {
    if (keys_.size() > initial_ && 16 * peak_ < keys_.size()) {
      keys_.assign(initial_, 0);
      values_.assign(initial_, Value{});
      keys_.shrink_to_fit();
      values_.shrink_to_fit();
    } else {
      std::fill(keys_.begin(), keys_.end(), 0);
    }
    size_ = peak_ = 0;
  }

  // Pointer to the stored value, or nullptr.
  const Value* find(std::uint64_t key) const {
    for (std::size_t i = slot(key);; i = next(i)) {
      if (keys_[i] == key) return &values_[i];
      if (keys_[i] == 0) return nullptr;
    }
  }

  Value* find(std::uint64_t key) {
    return const_cast<Value*>(static_cast<const FlatKeyMap&>(*this).find(key));
  }

  // Adds the key with the value; false (and nothing changed) when it is present.
  bool insert(std::uint64_t key, Value value) {
    if (100 * (size_ + 1) > static_cast<std::size_t>(max_load_percent_) * keys_.size()) grow();
    return place(key, value);
  }

  void erase(std::uint64_t key) {
    std::size_t i = slot(key);
    while (keys_[i] != key) {
      if (keys_[i] == 0) return;
      i = next(i);
    }
    // Backward shift: move later entries of the probe run into the hole when
    // their home is not strictly between the hole and them (cyclically).
    for (std::size_t j = next(i); keys_[j] != 0; j = next(j)) {
      const std::size_t h = slot(keys_[j]);
      const bool stays = i <= j ? (i < h && h <= j) : (i < h || h <= j);
      if (stays) continue;
      keys_[i] = keys_[j];
      values_[i] = values_[j];
      i = j;
    }
    keys_[i] = 0;
    --size_;
  }

  std::size_t size() const { return size_; }

 private:
  std::size_t next(std::size_t i) const { return (i + 1) & (keys_.size() - 1); }
  std::size_t slot(std::uint64_t key) const {
    key ^= key >> 29;
    key *= 0xbf58476d1ce4e5b9ULL;
    key ^= key >> 32;
    return static_cast<std::size_t>(key) & (keys_.size() - 1);
  }
  bool place(std::uint64_t key, Value value) {
    std::size_t i = slot(key);
    while (keys_[i] != 0 && keys_[i] != key) i = next(i);
    if (keys_[i] != 0) return false;
    keys_[i] = key;
    values_[i] = value;
    peak_ = std::max(peak_, ++size_);
    return true;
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

  std::size_t initial_;
  int max_load_percent_;
  std::vector<std::uint64_t> keys_;
  std::vector<Value> values_;
  std::size_t size_ = 0;
  std::size_t peak_ = 0;  // the most entries at once since the last clear
};

}  // namespace lastresort::internal
