#include "internal/bvh.h"

#include <algorithm>
#include <numeric>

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
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(node_count(n, kLeafSize));
  build();
}

// Top-down median split with an explicit work list (no recursion depth limit).
// Children are allocated as a pair so that the right child is always first + 1,
// and after their parent, so node boxes can be filled bottom-up afterwards.
void BoxTree::build() {
  const Index n = static_cast<Index>(boxes_.size());
  std::vector<std::array<double, 3>> centre(n);  // doubled centres: lo + hi
  for (Index i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) centre[i][k] = boxes_[i].lo[k] + boxes_[i].hi[k];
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
    std::array<double, 3> cmin = centre[order_[lo]], cmax = cmin;
    for (Index p = lo + 1; p < hi; ++p)
      for (int k = 0; k < 3; ++k) {
        const double c = centre[order_[p]][k];
        cmin[k] = std::min(cmin[k], c);
        cmax[k] = std::max(cmax[k], c);
      }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (cmax[k] - cmin[k] > cmax[axis] - cmin[axis]) axis = k;
    const Index mid = lo + (hi - lo) / 2;
    std::nth_element(order_.begin() + lo, order_.begin() + mid, order_.begin() + hi,
                     [&](Index x, Index y) {
                       const double cx = centre[x][axis], cy = centre[y][axis];
                       return cx != cy ? cx < cy : x < y;  // total order: deterministic
                     });
    const Index left = static_cast<Index>(nodes_.size());
    nodes_.push_back({});
    nodes_.push_back({});
    nodes_[node].first = left;
    nodes_[node].count = 0;
    work.push_back({left + 1, mid, hi});
    work.push_back({left, lo, mid});
  }
  for (Index i = static_cast<Index>(nodes_.size()) - 1; i >= 0; --i) {
    Node& node = nodes_[i];
    if (node.count > 0) {
      node.box = boxes_[order_[node.first]];
      for (Index p = node.first + 1; p < node.first + node.count; ++p) node.box.expand(boxes_[order_[p]]);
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
