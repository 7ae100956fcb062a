// Front states proven dead, so the same front reached by placing the same tets
// in another order is not searched again.
#pragma once

#include <cstddef>
#include <cstdint>

#include "internal/flat_key_map.h"

namespace lastresort::internal {

class DeadStates {
 public:
  explicit DeadStates(std::size_t capacity) : capacity_(capacity) {}

  // A state dead at bound b (no fill with every quality above b) is dead at
  // every bound >= b; a proof at a higher bound than the search's (a probe's,
  // when the search restarts lower) does not apply.
  bool dead(std::uint64_t hash, std::uint64_t check, double bound) const {
    const Entry* e = states_.find(key(hash));
    return e != nullptr && e->check == check && e->bound <= bound;
  }

  void insert(std::uint64_t hash, std::uint64_t check, double bound) {
    if (Entry* e = states_.find(key(hash))) {
      // Same state: keep the stronger (lower) bound; a collision: the newer proof wins.
      if (e->check != check || bound < e->bound) *e = {check, bound};
    } else if (states_.size() < capacity_) {
      states_.insert(key(hash), Entry{check, bound});
    }
  }

  std::size_t size() const { return states_.size(); }
  // Empties the table for the next search; the memory stays (an open-addressing
  // table, so a search allocates nothing per state it proves dead).
  void clear() { states_.clear(); }

 private:
  struct Entry {
    std::uint64_t check;
    double bound;
  };
  // The map's empty key is 0; the check word still tells states apart.
  static std::uint64_t key(std::uint64_t hash) { return hash != 0 ? hash : 1; }
  std::size_t capacity_;
  FlatKeyMap<Entry> states_{8};
};

}  // namespace lastresort::internal
