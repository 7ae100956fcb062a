// The search's per-cavity map (the active faces, the memo tables): open
// addressing with backward-shift deletion, checked against std::map under random inserts and erases (with
// colliding keys, and across growth and clearing), half full as the search's
// tables are and nearly full, where probe runs are long.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "internal/flat_key_map.h"

namespace lastresort::internal {
namespace {

class FlatKeyMapAtLoad : public ::testing::TestWithParam<int> {};

TEST_P(FlatKeyMapAtLoad, AgreesWithStdMapUnderRandomInsertsAndErases) {
  std::mt19937_64 rng(9);
  FlatKeyMap<int> map(6, GetParam());
  std::map<std::uint64_t, int> oracle;
  for (int round = 0; round < 3; ++round) {
    for (int step = 0; step < 20000; ++step) {
      // Few distinct keys, so erases hit present keys and probe runs overlap.
      const std::uint64_t key = 1 + rng() % (round == 0 ? 50 : 3000);
      if (rng() % 3 == 0) {
        map.erase(key);
        oracle.erase(key);
      } else {
        const int slot = static_cast<int>(rng() % 1000);
        EXPECT_EQ(map.insert(key, slot), oracle.emplace(key, slot).second);
      }
      ASSERT_EQ(map.size(), oracle.size());
    }
    for (std::uint64_t key = 1; key <= 3000; ++key) {
      const auto it = oracle.find(key);
      const int* found = map.find(key);
      ASSERT_EQ(found ? *found : -1, it == oracle.end() ? -1 : it->second) << "key " << key;
    }
    map.clear();
    oracle.clear();
    EXPECT_EQ(map.size(), 0u);
    EXPECT_EQ(map.find(1), nullptr);
  }
}

INSTANTIATE_TEST_SUITE_P(MaxLoadPercent, FlatKeyMapAtLoad, ::testing::Values(50, 75, 95));

}  // namespace
}  // namespace lastresort::internal
