// Work on far-apart parts of a mesh at once: batches of elements whose
// neighbourhoods are apart, planned on several threads.
#pragma once

#include <cstdint>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

#include "internal/carving.h"
#include "internal/parallel.h"

namespace lastresort::internal {

// Builds one batch at a time: take() accepts an element (its vertices) when no
// vertex of the tets around its vertices is one of an element taken before
// in the same batch, so the cavities of the batch's elements rarely meet.
class BatchSeparation {
 public:
  explicit BatchSeparation(const WorkMesh& mesh) : mesh_(&mesh) {}
  void start_batch();
  bool take(const Index* vertices, int count);

 private:
  const WorkMesh* mesh_;
  std::vector<std::uint32_t> mark_;
  std::uint32_t stamp_ = 0;
};

// When each tet slot was last replaced, counted in insertions: work planned
// on a cavity at time `t` is stale once any of the cavity's tets, or of the
// tets across its shell (every tet a cavity's construction read), is replaced
// after t. Times are kept as 32-bit offsets from a base (4 bytes a slot, not 8:
// the table spans every slot of the mesh); past 2^32 insertions the base moves
// to now, and work planned before it is taken as stale (planned again: safe).
class ReplacementClock {
 public:
  // `span`: insertions the offsets cover before the base moves (small in tests).
  explicit ReplacementClock(std::uint32_t span = UINT32_MAX) : span_(span) {}
  std::uint64_t now() const { return now_; }
  // One insertion: the cavity's tets gave way to the slots `new_tets`.
  void replaced(const Cavity& cavity, const std::vector<Index>& new_tets);
  bool changed_since(const Cavity& cavity, std::uint64_t t) const;
  // The same for the tets `watched_tets` gave: what to keep of a cavity read
  // long ago to ask this later (a fraction of the cavity's memory).
  bool changed_since(const std::vector<Index>& watched, std::uint64_t t) const;
  static std::vector<Index> watched_tets(const Cavity& cavity);

 private:
  // What the time alone answers: 0, nothing replaced since (t is now); 1,
  // planned before the base moved, so what changed is forgotten; -1, ask the tets.
  int known_at(std::uint64_t t) const { return t == now_ ? 0 : t < base_ ? 1 : -1; }
  bool replaced_after(Index tet, std::uint64_t t) const {
    return tet >= 0 && static_cast<std::size_t>(tet) < at_.size() && at_[tet] != 0 &&
           base_ + at_[tet] > t;
  }
  void stamp(Index tet);
  std::uint32_t span_;
  std::uint64_t now_ = 0, base_ = 0;
  std::vector<std::uint32_t> at_;  // last replacement - base_, 0: none since base_
};

// A pass's targets, smallest (quality, slot) first: the pass's initial list,
// sorted once and read from the front, and the later arrivals (targets a
// batch skipped, stale plans, a refill's poor tets) in a heap. Sorting the
// whole remaining list after every batch cost a seventh of an improvement's time.
class TargetQueue {
 public:
  using Entry = std::pair<double, Index>;
  void reset(std::vector<Entry> sorted);
  void push(const Entry& e) { arrivals_.push(e); }
  bool pop(Entry* e);

 private:
  std::vector<Entry> sorted_;
  std::size_t next_ = 0;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> arrivals_;
};

}  // namespace lastresort::internal
