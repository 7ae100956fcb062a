// The huge-page advice is a hint: it must never change what a vector holds or
// how much it reserves, whatever the range (small, unaligned, already written).
#include "internal/huge_pages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

using namespace lastresort::internal;

TEST(HugePages, ReserveHugeReservesAndKeepsContents) {
  std::vector<std::uint32_t> v = {7, 8, 9};
  reserve_huge(v, std::size_t{24} << 20);  // 96 MB: advised
  EXPECT_GE(v.capacity(), std::size_t{24} << 20);
  EXPECT_EQ(v, (std::vector<std::uint32_t>{7, 8, 9}));
  v.resize(std::size_t{24} << 20);
  std::iota(v.begin(), v.end(), 0u);
  EXPECT_EQ(v[(std::size_t{24} << 20) - 1], (24u << 20) - 1);

  // Asking for less than the vector holds changes nothing.
  const std::uint32_t* data = v.data();
  reserve_huge(v, 10, 10);
  EXPECT_EQ(v.data(), data);

  // Capacity beyond what is written: the advice covers the written part only.
  std::vector<double> w;
  reserve_huge(w, std::size_t{8} << 20, std::size_t{1} << 20);
  EXPECT_GE(w.capacity(), std::size_t{8} << 20);
  EXPECT_TRUE(w.empty());
}

TEST(HugePages, AdviceOnAnyRangeIsHarmless) {
  std::vector<char> bytes(std::size_t{6} << 20, 'x');
  advise_huge_pages(nullptr, std::size_t{1} << 30);
  advise_huge_pages(bytes.data(), 0);
  advise_huge_pages(bytes.data() + 1, bytes.size() - 1);  // unaligned, already written
  advise_huge_pages(bytes.data() + 3, 4097);              // below the size worth advising
  for (char c : bytes) ASSERT_EQ(c, 'x');
}
