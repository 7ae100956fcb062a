// Work on a thread of its own beside the caller's, for the independent parts
// of a run (a surface check beside a mesh check, statistics beside the search).
#pragma once

#include <future>
#include <type_traits>
#include <vector>

#include "internal/predicates_inline.h"
#include "internal/quality_stats.h"
#include "lastresort/quality.h"

namespace lastresort::internal {

// work() on a thread of its own; its predicate counts join the totals.
template <class Work>
auto in_background(Work work) {
  return std::async(std::launch::async, [work] {
    if constexpr (std::is_void_v<decltype(work())>) {
      work();
      flush_predicate_counts();
    } else {
      auto result = work();
      flush_predicate_counts();
      return result;
    }
  });
}

// quality_stats in the background, on that one thread: the caller's own
// phases keep the other cores. The tets `tets` views must outlive the future
// and stay unchanged.
inline std::future<QualityStats> stats_in_background(PointsView points, TetsView tets,
                                                     QualityMeasure measure, double threshold) {
  return in_background([points, tets, measure, threshold] {
    return quality_stats_on(points, tets, measure, threshold, kDefaultHistogramBins, 1);
  });
}

}  // namespace lastresort::internal
