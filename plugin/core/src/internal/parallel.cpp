#include "internal/parallel.h"

#include "internal/predicates_inline.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace lastresort::internal {

int worker_count(int n, int requested) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(requested > 0 ? requested : cores, n));
}

void parallel_for(int n, int workers, const std::function<void(int, int)>& body) {
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(std::max(1, workers));
  auto work = [&](int w) {
    try {
      for (int i = next++; i < n; i = next++) body(i, w);
    } catch (...) {
      errors[w] = std::current_exception();
      next = n;  // the others stop at their next item
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w)
    pool.emplace_back([&work](int worker) {
      work(worker);
      flush_predicate_counts();  // before join returns: the totals are complete
    }, w);
  work(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace lastresort::internal
