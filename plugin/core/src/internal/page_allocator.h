// An allocator for the largest short-lived arrays (Delaunay cells, face
// tables, union-find parents): a block of at least kOwnMappingBytes gets a memory mapping of its
// own, returned to the system when freed.
//
// Why: glibc raises its mmap threshold (up to 32 MB) each time a mapped block
// is freed, so after the first large free, multi-megabyte arrays come from the
// heap; freed there, they stay resident and split the heap, and the next
// phase's arrays are placed beside them. A recovery's peak resident memory was
// 15-25% above the bytes it had in use. Pages of a mapping that are never
// written are never resident, so a generous reservation costs address space
// only. Smaller blocks, and systems without mmap, use operator new.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace lastresort::internal {

inline constexpr std::size_t kOwnMappingBytes = std::size_t{1} << 20;
// Not under AddressSanitizer, which checks heap blocks only.
#if defined(__SANITIZE_ADDRESS__)
#define LASTRESORT_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LASTRESORT_UNDER_ASAN 1
#endif
#endif
#if (defined(__linux__) || defined(__APPLE__)) && !defined(LASTRESORT_UNDER_ASAN)
#define LASTRESORT_MAPPED_BLOCKS 1
#else
#define LASTRESORT_MAPPED_BLOCKS 0
#endif
inline constexpr bool kMappedBlocks = LASTRESORT_MAPPED_BLOCKS;

// A zero-filled mapping of at least `bytes` (kMappedBlocks only), 2 MB aligned
// when it is large enough for huge pages (huge_pages.h). Throws std::bad_alloc
// when the system refuses.
void* map_block(std::size_t bytes);
// Releases a block of map_block(bytes).
void unmap_block(void* block, std::size_t bytes);

template <class T>
struct PageAllocator {
  using value_type = T;
  PageAllocator() = default;
  template <class U>
  PageAllocator(const PageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (kMappedBlocks && bytes >= kOwnMappingBytes) return static_cast<T*>(map_block(bytes));
    return static_cast<T*>(::operator new(bytes));
  }
  // The n given to allocate (as containers do) tells which kind of block p is.
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (kMappedBlocks && bytes >= kOwnMappingBytes)
      unmap_block(p, bytes);
    else
      ::operator delete(p);
  }

  template <class U>
  bool operator==(const PageAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const PageAllocator<U>&) const noexcept { return false; }
};

template <class T>
using PageVector = std::vector<T, PageAllocator<T>>;

}  // namespace lastresort::internal
