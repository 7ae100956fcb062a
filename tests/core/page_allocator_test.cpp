// Large blocks get mappings of their own and small ones come from operator
// new; either way a vector must behave as with std::allocator: contents kept
// across growth, capacity honoured, memory released by the right call.
#include "internal/page_allocator.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

#include "internal/huge_pages.h"
#include "internal/release.h"

using namespace lastresort::internal;

TEST(PageAllocator, VectorsKeepTheirContentsAcrossBothKindsOfBlock) {
  PageVector<std::uint32_t> v;
  // Small (operator new), then past kOwnMappingBytes (mapped), by doubling.
  const std::size_t n = 3 * kOwnMappingBytes / sizeof(std::uint32_t);
  for (std::uint32_t i = 0; i < n; ++i) v.push_back(i * 7u);
  for (std::uint32_t i = 0; i < n; ++i) ASSERT_EQ(v[i], i * 7u);
  v.resize(10);  // shrinking keeps the mapped block
  v.shrink_to_fit();  // back to a small block
  EXPECT_EQ(v, (PageVector<std::uint32_t>{0, 7, 14, 21, 28, 35, 42, 49, 56, 63}));
}

TEST(PageAllocator, LargeBlocksAreHugePageAlignedAndAdvisable) {
  PageVector<double> w;
  reserve_huge(w, std::size_t{6} << 20);  // 48 MB: mapped, 2 MB aligned, advised
  EXPECT_GE(w.capacity(), std::size_t{6} << 20);
  if (kMappedBlocks) {
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(w.data()) % kHugePageBytes, 0u);
  }
  w.resize(std::size_t{6} << 20);
  std::iota(w.begin(), w.end(), 0.0);
  EXPECT_EQ(w.back(), static_cast<double>((std::size_t{6} << 20) - 1));
  release(w);
  EXPECT_EQ(w.capacity(), 0u);
}

TEST(PageAllocator, BlocksJustAroundTheThresholdRoundTrip) {
  for (std::size_t bytes : {kOwnMappingBytes - 1, kOwnMappingBytes, kOwnMappingBytes + 1,
                            kHugePageAdviceFrom, kHugePageAdviceFrom + 4093}) {
    PageAllocator<char> a;
    char* p = a.allocate(bytes);
    p[0] = 'a';
    p[bytes - 1] = 'z';
    EXPECT_EQ(p[0] + 0, 'a');
    EXPECT_EQ(p[bytes - 1] + 0, 'z');
    a.deallocate(p, bytes);
  }
  PageAllocator<int> ints;
  EXPECT_THROW(ints.allocate(static_cast<std::size_t>(-1) / 2), std::bad_array_new_length);
}
