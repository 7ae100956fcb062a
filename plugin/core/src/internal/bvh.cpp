#include "internal/bvh.h"

#include <algorithm>

#include "internal/release.h"

namespace lastresort::internal {
namespace {

// Nodes build() makes for n items: a leaf, or a node and the trees of the two
// halves. Exact, so the node array is allocated once (two sizes per depth).
std::size_t node_count(Index n, Index leaf_size) {
  if (n <= leaf_size) return 1;
  return 1 + node_count(n / 2, leaf_size) + node_count(n - n / 2, leaf_size);
}

}  // namespace

void Box::expand(const Box& other) {
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::min(lo[k], other.lo[k]);
    hi[k] = std::max(hi[k], other.hi[k]);
  }
}

BoxTree::BoxTree(std::vector<Box> boxes) : boxes_(std::move(boxes)) {
  const Index n = static_cast<Index>(boxes_.size());
  if (n == 0) return;
  order_.resize(n);
  nodes_.reserve(node_count(n, kLeafSize));
  build();
}

// Top-down median split with an explicit work list (no recursion depth limit).
// Children are allocated as a pair so that the right child is always first + 1,
// and after their parent, so node boxes can be filled bottom-up afterwards.
// The split works on a contiguous array of (centre, id), not on ids into the
// centres: the selection's comparisons then read memory in order.
void BoxTree::build() {
  const Index n = static_cast<Index>(boxes_.size());
  struct Item {
    double centre[3];  // doubled: lo + hi
    Index id;
  };
  std::vector<Item> items(n);
  for (Index i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) items[i].centre[k] = boxes_[i].lo[k] + boxes_[i].hi[k];
    items[i].id = i;
  }
  nodes_.push_back({});
  std::vector<std::array<Index, 3>> work = {{0, 0, n}};
  while (!work.empty()) {
    const auto [node, lo, hi] = work.back();
    work.pop_back();
    if (hi - lo <= kLeafSize) {
      nodes_[node].first = lo;
      nodes_[node].count = hi - lo;
      continue;
    }
    // Split at the median of box centres along the widest axis of the centres.
    double cmin[3], cmax[3];
    for (int k = 0; k < 3; ++k) cmin[k] = cmax[k] = items[lo].centre[k];
    for (Index p = lo + 1; p < hi; ++p)
      for (int k = 0; k < 3; ++k) {
        const double c = items[p].centre[k];
        cmin[k] = std::min(cmin[k], c);
        cmax[k] = std::max(cmax[k], c);
      }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (cmax[k] - cmin[k] > cmax[axis] - cmin[axis]) axis = k;
    const Index mid = lo + (hi - lo) / 2;
    std::nth_element(items.begin() + lo, items.begin() + mid, items.begin() + hi,
                     [axis](const Item& x, const Item& y) {
                       const double cx = x.centre[axis], cy = y.centre[axis];
                       return cx != cy ? cx < cy : x.id < y.id;  // total order: deterministic
                     });
    const Index left = static_cast<Index>(nodes_.size());
    nodes_.push_back({});
    nodes_.push_back({});
    nodes_[node].first = left;
    nodes_[node].count = 0;
    work.push_back({left + 1, mid, hi});
    work.push_back({left, lo, mid});
  }
  for (Index p = 0; p < n; ++p) order_[p] = items[p].id;
  release(items);
  // Boxes in leaf order, so a leaf's boxes are contiguous: permuted in place
  // (box p := box order_[p]) along the permutation's cycles, without a copy.
  std::vector<bool> placed(n, false);
  for (Index start = 0; start < n; ++start) {
    if (placed[start]) continue;
    const Box first = boxes_[start];
    for (Index p = start;;) {
      placed[p] = true;
      const Index from = order_[p];
      if (from == start) {
        boxes_[p] = first;
        break;
      }
      boxes_[p] = boxes_[from];
      p = from;
    }
  }
  for (Index i = static_cast<Index>(nodes_.size()) - 1; i >= 0; --i) {
    Node& node = nodes_[i];
    if (node.count > 0) {
      node.box = boxes_[node.first];
      for (Index p = node.first + 1; p < node.first + node.count; ++p) node.box.expand(boxes_[p]);
    } else {
      node.box = nodes_[node.first].box;
      node.box.expand(nodes_[node.first + 1].box);
    }
  }
}

std::vector<std::array<Index, 2>> BoxTree::pair_tasks(int wanted) const {
  std::vector<std::array<Index, 2>> tasks;
  if (nodes_.empty()) return tasks;
  // Breadth-first splitting by the traversal's own steps, so the parts cover
  // each pair once.
  std::vector<std::array<Index, 2>> open = {{0, 0}};
  while (!open.empty() && static_cast<int>(tasks.size() + open.size()) < wanted) {
    std::vector<std::array<Index, 2>> next;
    for (const auto& pair : open)
      pair_step(pair, [&](Index a, Index b) { tasks.push_back({a, b}); },
                [&](const std::array<Index, 2>& child) { next.push_back(child); });
    open = std::move(next);
  }
  tasks.insert(tasks.end(), open.begin(), open.end());
  return tasks;
}

}  // namespace lastresort::internal
