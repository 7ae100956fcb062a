// The validator's face-connected parts: unions from several threads at once
// give the partition of a plain serial union-find, each part represented by
// its smallest member.
#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <thread>
#include <vector>

#include "internal/concurrent_union_find.h"

namespace lastresort::internal {
namespace {

// Serial union-find: the oracle.
Index serial_find(std::vector<Index>& parent, Index x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

TEST(ConcurrentUnionFind, ThreadsGiveTheSerialPartitionWithSmallestRepresentatives) {
  for (int round = 0; round < 4; ++round) {
    std::mt19937 rng(17 + round);
    const Index n = 20000;
    // Few parts in the first rounds (long chains, many contended roots), many in the last.
    const int unions = round < 2 ? 30000 : 8000;
    std::vector<std::pair<Index, Index>> pairs;
    for (int k = 0; k < unions; ++k)
      pairs.push_back({static_cast<Index>(rng() % n), static_cast<Index>(rng() % n)});

    std::vector<Index> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    for (const auto& [a, b] : pairs) {
      const Index ra = serial_find(parent, a), rb = serial_find(parent, b);
      if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    }

    ConcurrentUnionFind parts(static_cast<std::size_t>(n));
    const int threads = 4;
    std::vector<std::thread> pool;
    for (int w = 0; w < threads; ++w)
      pool.emplace_back([&, w] {
        for (std::size_t k = static_cast<std::size_t>(w); k < pairs.size(); k += threads)
          parts.unite(pairs[k].first, pairs[k].second);
      });
    for (auto& t : pool) t.join();

    for (Index x = 0; x < n; ++x) {
      const Index expected = serial_find(parent, x);
      // The representative test first: it must hold before any find compresses paths.
      ASSERT_EQ(parts.is_representative(x), expected == x) << "element " << x << ", round " << round;
      ASSERT_EQ(parts.find(x), expected) << "element " << x << ", round " << round;
    }
  }
}

}  // namespace
}  // namespace lastresort::internal
