// The replacement clock against a plain 64-bit record of every replacement:
// it never calls fresh a plan that a replacement made stale, and, while the
// base has not moved past a plan, it calls stale exactly those that are. (The
// base moves to now once `span` insertions have passed since it last moved.)
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "internal/batches.h"

namespace lastresort::internal {
namespace {

// Returns how many answers were about plans made before the base moved.
int check_against_reference(std::uint32_t span) {
  std::mt19937 rng(7);
  ReplacementClock clock(span);
  std::vector<std::uint64_t> replaced_at(64, 0);  // the reference
  std::uint64_t now = 0, base = 0;
  int forgotten = 0;  // answers about plans from before the base
  std::vector<std::uint64_t> plans;  // times work was planned at
  for (int step = 0; step < 3000; ++step) {
    Cavity cavity;
    for (int k = 0; k < 3; ++k) cavity.tets.push_back(static_cast<Index>(rng() % 48));
    const std::vector<Index> new_tets{static_cast<Index>(rng() % 64)};
    clock.replaced(cavity, new_tets);
    if (++now - base > span) base = now - 1;
    for (Index t : cavity.tets) replaced_at[t] = now;
    for (Index t : new_tets) replaced_at[t] = now;
    if (clock.now() != now) {
      ADD_FAILURE() << "now " << clock.now() << " at step " << step;
      return -1;
    }
    plans.push_back(now);
    // Ask about random recent plans and random cavities.
    for (int q = 0; q < 4; ++q) {
      const std::uint64_t t = plans[plans.size() - 1 - rng() % std::min<std::size_t>(plans.size(), 20)];
      Cavity asked;
      asked.tets = {static_cast<Index>(rng() % 64), static_cast<Index>(rng() % 64)};
      asked.shell_outside = {{static_cast<Index>(rng() % 64), 0}, {-1, -1}};
      bool stale = false;
      for (Index u : asked.tets) stale |= replaced_at[u] > t;
      stale |= replaced_at[asked.shell_outside[0].tet] > t;
      const bool answer = clock.changed_since(asked, t);
      if ((stale && !answer) || (t >= base && answer != stale)) {
        ADD_FAILURE() << "span " << span << " step " << step << " plan " << t << ": stale "
                      << stale << ", answered " << answer;
        return -1;
      }
      forgotten += t < base;
    }
  }
  return forgotten;
}

TEST(ReplacementClock, StaleExactlyWhenReplacedAfterThePlan) {
  EXPECT_EQ(check_against_reference(UINT32_MAX), 0);
}

TEST(ReplacementClock, BaseMovesSafelyWhenOffsetsRunOut) {
  EXPECT_GT(check_against_reference(5), 0);
  EXPECT_GT(check_against_reference(64), 0);
}

}  // namespace
}  // namespace lastresort::internal
