#include "internal/batches.h"

#include <algorithm>

namespace lastresort::internal {

void BatchSeparation::start_batch() {
  if (mark_.size() < mesh_->points.size()) mark_.resize(mesh_->points.size(), 0);
  if (++stamp_ == 0) {  // wrapped: forget every mark
    std::fill(mark_.begin(), mark_.end(), 0);
    stamp_ = 1;
  }
}

bool BatchSeparation::take(const Index* vertices, int count) {
  for (int i = 0; i < count; ++i)
    for (Index t : mesh_->vertex_tets[vertices[i]])
      for (Index u : mesh_->tets[t])
        if (mark_[u] == stamp_) return false;
  for (int i = 0; i < count; ++i)
    for (Index t : mesh_->vertex_tets[vertices[i]])
      for (Index u : mesh_->tets[t]) mark_[u] = stamp_;
  return true;
}

void ReplacementClock::stamp(Index tet) {
  const auto slot = static_cast<std::size_t>(tet);
  if (slot >= at_.size()) {
    // Slots grow a few at a time: an eighth to spare, not vector's doubling.
    if (slot >= at_.capacity()) at_.reserve(slot + 1 + slot / 8);
    at_.resize(slot + 1, 0);
  }
  at_[slot] = static_cast<std::uint32_t>(now_ - base_);
}

void ReplacementClock::replaced(const Cavity& cavity, const std::vector<Index>& new_tets) {
  ++now_;
  if (now_ - base_ > span_) {
    base_ = now_ - 1;
    std::fill(at_.begin(), at_.end(), 0);
  }
  for (const std::vector<Index>* ids : {&cavity.tets, &new_tets})
    for (Index t : *ids) stamp(t);
}

// (The Cavity form reads the cavity in place: recovery asks it for every
// plan, where watched_tets would allocate.)
bool ReplacementClock::changed_since(const Cavity& cavity, std::uint64_t t) const {
  if (const int known = known_at(t); known >= 0) return known == 1;
  for (Index tet : cavity.tets)
    if (replaced_after(tet, t)) return true;
  for (const FaceRef& o : cavity.shell_outside)
    if (replaced_after(o.tet, t)) return true;
  return false;
}

bool ReplacementClock::changed_since(const std::vector<Index>& watched, std::uint64_t t) const {
  if (const int known = known_at(t); known >= 0) return known == 1;
  for (Index tet : watched)
    if (replaced_after(tet, t)) return true;
  return false;
}

std::vector<Index> ReplacementClock::watched_tets(const Cavity& cavity) {
  std::vector<Index> watched;
  watched.reserve(cavity.tets.size() + cavity.shell_outside.size());  // kept long: no slack
  watched.insert(watched.end(), cavity.tets.begin(), cavity.tets.end());
  for (const FaceRef& o : cavity.shell_outside)
    if (o.tet >= 0) watched.push_back(o.tet);
  return watched;
}

void TargetQueue::reset(std::vector<Entry> sorted) {
  sorted_ = std::move(sorted);
  next_ = 0;
  arrivals_ = {};
}

bool TargetQueue::pop(Entry* e) {
  const bool from_sorted =
      next_ < sorted_.size() && (arrivals_.empty() || !(arrivals_.top() < sorted_[next_]));
  if (from_sorted) {
    *e = sorted_[next_++];
    return true;
  }
  if (arrivals_.empty()) return false;
  *e = arrivals_.top();
  arrivals_.pop();
  return true;
}

}  // namespace lastresort::internal
