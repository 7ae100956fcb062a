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

// Asks for huge pages on the whole pages inside [data, data + bytes) when the
// range is large (below a few megabytes the TLB covers it anyway). Pages
// faulted in afterwards are huge, so call it before the memory is first
// written. A hint only: no effect on the contents, nothing off Linux.
void advise_huge_pages(const void* data, std::size_t bytes);

// v.reserve(n), advising huge pages on the new storage (untouched until the
// elements are written). Storage that already held n is left as it is.
template <class T, class A>
void reserve_huge(std::vector<T, A>& v, std::size_t n) {
  if (v.capacity() >= n) return;
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
}

}  // namespace lastresort::internal
