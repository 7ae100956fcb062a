#include "internal/page_allocator.h"

#include <cstdint>

#include "internal/huge_pages.h"

#if LASTRESORT_MAPPED_BLOCKS
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace lastresort::internal {
namespace {

#if LASTRESORT_MAPPED_BLOCKS
std::size_t page_size() {
  static const std::size_t size = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  return size;
}

std::size_t round_up(std::size_t n, std::size_t to) { return (n + to - 1) / to * to; }
#endif

}  // namespace

void* map_block(std::size_t bytes) {
#if LASTRESORT_MAPPED_BLOCKS
  const std::size_t length = round_up(bytes, page_size());
  // Blocks that huge-page advice would cover start on a huge-page boundary,
  // so that it covers them from their first byte.
  const std::size_t slack = bytes >= kHugePageAdviceFrom ? kHugePageBytes : 0;
  void* mapped = mmap(nullptr, length + slack, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                      -1, 0);
  if (mapped == MAP_FAILED) throw std::bad_alloc();
  if (slack == 0) return mapped;
  // Keep the 2 MB-aligned `length` bytes inside, unmap the rest (whole pages).
  const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(mapped);
  const std::uintptr_t aligned = round_up(start, kHugePageBytes);
  if (aligned > start) munmap(mapped, aligned - start);
  const std::uintptr_t end = start + length + slack;
  if (end > aligned + length)
    munmap(reinterpret_cast<void*>(aligned + length), end - aligned - length);
  return reinterpret_cast<void*>(aligned);
#else
  (void)bytes;
  throw std::bad_alloc();  // not called: kMappedBlocks is false
#endif
}

void unmap_block(void* block, std::size_t bytes) {
#if LASTRESORT_MAPPED_BLOCKS
  munmap(block, round_up(bytes, page_size()));
#else
  (void)block;
  (void)bytes;
#endif
}

}  // namespace lastresort::internal
