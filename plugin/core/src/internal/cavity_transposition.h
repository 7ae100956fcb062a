// Front states proven dead, so the same front reached by placing the same tets
// in another order is not searched again.
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>

namespace lastresort::internal {

class DeadStates {
 public:
  explicit DeadStates(std::size_t capacity) : capacity_(capacity) {}

  // A state dead at bound b (no fill with every quality above b) is dead at
  // every bound >= b; the search bound only rises, so stored states stay dead.
  bool dead(std::uint64_t hash, std::uint64_t check, double bound) const {
    const auto it = states_.find(hash);
    return it != states_.end() && it->second.check == check && it->second.bound <= bound;
  }

  void insert(std::uint64_t hash, std::uint64_t check, double bound) {
    const auto it = states_.find(hash);
    if (it != states_.end()) {
      // Same state: keep the stronger (lower) bound; a collision: the newer proof wins.
      if (it->second.check != check || bound < it->second.bound) it->second = {check, bound};
    } else if (states_.size() < capacity_) {
      states_.emplace(hash, Entry{check, bound});
    }
  }

  std::size_t size() const { return states_.size(); }
  // A fresh table: clear() would keep the buckets of the largest search for good.
  void clear() { states_ = {}; }

 private:
  struct Entry {
    std::uint64_t check;
    double bound;
  };
  std::size_t capacity_;
  std::unordered_map<std::uint64_t, Entry> states_;
};

}  // namespace lastresort::internal
