#include "internal/batches.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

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
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

void BatchSeparation::start_batch() {
  if (mark_.size() < mesh_->points.size()) mark_.resize(mesh_->points.size(), 0);
  if (++stamp_ == 0) {  // wrapped: forget every mark
    std::fill(mark_.begin(), mark_.end(), 0);
    stamp_ = 1;
  }
}

bool BatchSeparation::take(const Index* vertices, int count) {
  for (int i = 0; i < count; ++i)
    for (Index t : mesh_->vertex_tets[vertices[i]])
      for (Index u : mesh_->tets[t])
        if (mark_[u] == stamp_) return false;
  for (int i = 0; i < count; ++i)
    for (Index t : mesh_->vertex_tets[vertices[i]])
      for (Index u : mesh_->tets[t]) mark_[u] = stamp_;
  return true;
}

}  // namespace lastresort::internal
