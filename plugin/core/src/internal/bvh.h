// A static bounding-box tree for culling candidate pairs before exact tests.
//
// Boxes are in double and must be *conservative*: computed from the exact
// input coordinates (min/max of doubles is exact) and compared with <=, never
// with an epsilon, so that every pair of objects that touches has overlapping
// boxes. The tree only culls; exact predicates decide.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "lastresort/types.h"

namespace lastresort::internal {

struct Box {
  std::array<double, 3> lo, hi;
  static Box of_points(const double* a, const double* b, const double* c);
  void expand(const Box& other);
};

// Inline: the self-intersection search builds two boxes per neighbour pair.
inline Box Box::of_points(const double* a, const double* b, const double* c) {
  Box box;
  for (int k = 0; k < 3; ++k) {
    const double lo_ab = a[k] < b[k] ? a[k] : b[k], hi_ab = a[k] < b[k] ? b[k] : a[k];
    box.lo[k] = c[k] < lo_ab ? c[k] : lo_ab;
    box.hi[k] = c[k] > hi_ab ? c[k] : hi_ab;
  }
  return box;
}

inline bool boxes_overlap(const Box& a, const Box& b) {
  return a.lo[0] <= b.hi[0] && b.lo[0] <= a.hi[0] && a.lo[1] <= b.hi[1] && b.lo[1] <= a.hi[1] &&
         a.lo[2] <= b.hi[2] && b.lo[2] <= a.hi[2];
}

class BoxTree {
 public:
  // Builds the tree over boxes[0..n); item ids are the indices into `boxes`.
  // Deterministic: depends only on the boxes.
  explicit BoxTree(std::vector<Box> boxes);

  // Calls f(i, j) with i < j once for every pair of items whose boxes overlap.
  template <class F>
  void for_each_overlapping_pair(F&& f) const {
    if (!nodes_.empty()) for_each_overlapping_pair({0, 0}, f);
  }

  // The same pairs split into independent parts, for threads: each task is a
  // pair of nodes (a, a: pairs within a's subtree), and every overlapping pair
  // is reported by exactly one task. About `wanted` tasks (fewer for small trees).
  std::vector<std::array<Index, 2>> pair_tasks(int wanted) const;
  // The pairs of one task.
  template <class F>
  void for_each_overlapping_pair(const std::array<Index, 2>& task, F&& f) const;

  // Calls f(i) for every item whose box overlaps `query`.
  template <class F>
  void for_each_overlapping(const Box& query, F&& f) const;

  Index size() const { return static_cast<Index>(boxes_.size()); }

 private:
  struct Node {
    Box box;
    Index first;  // leaf: first position in order_; inner: left child (right = first + 1)
    Index count;  // leaf: number of items (> 0); inner: 0
  };
  static constexpr Index kLeafSize = 4;

  // One step of the pair traversal: a pair of leaves (or a leaf with itself)
  // goes to leaves(a, b); an inner pair whose boxes overlap is replaced by the
  // pairs of its children, given to push. Shared by the traversal and pair_tasks.
  template <class Leaves, class Push>
  void pair_step(const std::array<Index, 2>& pair, Leaves&& leaves, Push&& push) const;

  void build();

  std::vector<Box> boxes_;    // in leaf order: boxes_[p] is item order_[p]'s
  std::vector<Index> order_;  // item ids, grouped by leaf
  std::vector<Node> nodes_;   // nodes_[0] is the root (when not empty)
};

template <class Leaves, class Push>
void BoxTree::pair_step(const std::array<Index, 2>& pair, Leaves&& leaves, Push&& push) const {
  const auto [a, b] = pair;
  const Node& na = nodes_[a];
  const Node& nb = nodes_[b];
  if (a == b) {
    if (na.count > 0) {
      leaves(a, b);
    } else {
      push({na.first, na.first});
      push({na.first + 1, na.first + 1});
      push({na.first, na.first + 1});
    }
    return;
  }
  if (!boxes_overlap(na.box, nb.box)) return;
  if (na.count > 0 && nb.count > 0) {
    leaves(a, b);
  } else if (nb.count > 0 || (na.count == 0 && a < b)) {
    // Descend into the inner node (the shallower one first: smaller index is nearer the root).
    push({na.first, b});
    push({na.first + 1, b});
  } else {
    push({a, nb.first});
    push({a, nb.first + 1});
  }
}

template <class F>
void BoxTree::for_each_overlapping_pair(const std::array<Index, 2>& task, F&& f) const {
  auto report = [&](Index p, Index q) {
    if (!boxes_overlap(boxes_[p], boxes_[q])) return;
    const Index i = order_[p], j = order_[q];
    i < j ? f(i, j) : f(j, i);
  };
  auto leaves = [&](Index a, Index b) {
    const Node& na = nodes_[a];
    const Node& nb = nodes_[b];
    for (Index p = na.first; p < na.first + na.count; ++p)
      for (Index q = a == b ? p + 1 : nb.first; q < nb.first + nb.count; ++q)
        report(p, q);
  };
  // Explicit stack of node pairs; (a, a) means pairs within the subtree of a.
  std::vector<std::array<Index, 2>> stack = {task};
  auto push = [&](const std::array<Index, 2>& next) { stack.push_back(next); };
  while (!stack.empty()) {
    const std::array<Index, 2> pair = stack.back();
    stack.pop_back();
    pair_step(pair, leaves, push);
  }
}

template <class F>
void BoxTree::for_each_overlapping(const Box& query, F&& f) const {
  if (nodes_.empty()) return;
  // Depth-first: at most one pending sibling per level, and the median split
  // keeps the depth below 32 for any Index count (no allocation per query).
  Index stack[64];
  int size = 0;
  stack[size++] = 0;
  while (size > 0) {
    const Node& n = nodes_[stack[--size]];
    if (!boxes_overlap(n.box, query)) continue;
    if (n.count > 0) {
      for (Index p = n.first; p < n.first + n.count; ++p)
        if (boxes_overlap(boxes_[p], query)) f(order_[p]);
    } else {
      stack[size++] = n.first + 1;
      stack[size++] = n.first;
    }
  }
}

}  // namespace lastresort::internal
