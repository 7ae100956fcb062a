// Union-find whose unions may run on several threads at once: links are
// compare-and-swaps on roots, so no lock is taken. Every set's representative
// is its smallest member (a root is only ever linked under a smaller one), so
// the partition and its representatives do not depend on the order or the
// interleaving of the unions: a parallel pass gives the serial pass's answer.
#pragma once

#include <atomic>
#include <cstddef>
#include <new>
#include <utility>

#include "internal/huge_pages.h"
#include "internal/page_allocator.h"
#include "lastresort/types.h"

namespace lastresort::internal {

class ConcurrentUnionFind {
 public:
  explicit ConcurrentUnionFind(std::size_t n) : size_(n), parent_(Allocator().allocate(n)) {
    advise_huge_pages(parent_, n * sizeof(std::atomic<Index>));
    for (std::size_t i = 0; i < n; ++i) new (&parent_[i]) std::atomic<Index>(static_cast<Index>(i));
  }
  // The atomics need no destruction.
  ~ConcurrentUnionFind() { Allocator().deallocate(parent_, size_); }
  ConcurrentUnionFind(const ConcurrentUnionFind&) = delete;
  ConcurrentUnionFind& operator=(const ConcurrentUnionFind&) = delete;

  // The smallest member of x's set (while unions run: of a set containing x).
  Index find(Index x) {
    while (true) {
      Index p = parent_[x].load(std::memory_order_relaxed);
      if (p == x) return x;
      const Index grandparent = parent_[p].load(std::memory_order_relaxed);
      // Path halving by a plain store: x is no root, and only roots are ever
      // linked, so whatever another thread stored in x meanwhile was an
      // ancestor of x too, and so is `grandparent`: any of them keeps x in
      // its set (a swap would cost a locked instruction per step).
      if (grandparent != p) parent_[x].store(grandparent, std::memory_order_relaxed);
      x = grandparent;
    }
  }

  // Whether x is its set's representative (its smallest member). O(1): once
  // the unions are done, the roots are exactly the representatives.
  bool is_representative(Index x) const {
    return parent_[x].load(std::memory_order_relaxed) == x;
  }

  void unite(Index a, Index b) {
    while (true) {
      a = find(a), b = find(b);
      if (a == b) return;
      if (a < b) std::swap(a, b);
      Index expected = a;  // a is still a root unless another link got there first
      if (parent_[a].compare_exchange_strong(expected, b, std::memory_order_relaxed)) return;
    }
  }

 private:
  // Parents only ever point to smaller indices, so every find ends.
  // Its own mapping (page_allocator.h): one per validation, freed after it.
  using Allocator = PageAllocator<std::atomic<Index>>;
  std::size_t size_;
  std::atomic<Index>* parent_;
};

}  // namespace lastresort::internal
