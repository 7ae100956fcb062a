// Frees a vector's memory at once. (`v = {}` does not: it assigns an empty
// initializer list, which keeps the capacity.)
#pragma once

#include <vector>

namespace lastresort::internal {

template <class T, class A>
void release(std::vector<T, A>& v) {
  std::vector<T, A>().swap(v);
}

}  // namespace lastresort::internal
