// Transparent huge pages for the large arrays that are read and written at
// random (face tables, adjacency, union-find parents, the work mesh). With 4 KB
// pages nearly every such access misses the TLB, and in a virtual machine a
// miss is a two-level page walk: on a 10-million-tet mesh, 2 MB pages take a
// quarter off the serial phases of a recovery and a sixth off the validator.
// Kernels configured "madvise" (Ubuntu's default) give huge pages only to
// memory that asks for them; "always" gives them anyway, "never" refuses.
#pragma once

#include <cstddef>
#include <vector>

namespace lastresort::internal {

// The huge page size on x86-64 and arm64 Linux, and the smallest range worth
// advising (below a few megabytes the TLB covers it anyway).
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
inline constexpr std::size_t kHugePageAdviceFrom = std::size_t{4} << 20;

// Asks for huge pages on the 2 MB-aligned blocks that lie wholly inside [data,
// data + bytes), when the range is at least kHugePageAdviceFrom. A huge page is
// faulted in whole, so `bytes` should be the part the caller will write: then
// no page holds memory that a 4 KB page would not, and the peak does not grow.
// Pages faulted in afterwards are huge, so call it before the memory is first
// written. A hint only: no effect on the contents, nothing off Linux.
void advise_huge_pages(const void* data, std::size_t bytes);

// v.reserve(capacity), advising huge pages on the first `written` elements of
// the new storage (all of it by default), which are untouched until written.
// Storage that already held `capacity` is left as it is.
template <class T, class A>
void reserve_huge(std::vector<T, A>& v, std::size_t capacity, std::size_t written) {
  if (v.capacity() >= capacity) return;
  v.reserve(capacity);
  advise_huge_pages(v.data(), written * sizeof(T));
}

template <class T, class A>
void reserve_huge(std::vector<T, A>& v, std::size_t n) {
  reserve_huge(v, n, n);
}

}  // namespace lastresort::internal
