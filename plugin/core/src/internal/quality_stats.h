// quality_stats on a given number of threads, for callers that run it beside
// other work (the figures are the same for every thread count).
#pragma once

#include <vector>

#include "lastresort/quality.h"

namespace lastresort::internal {

// quality_stats (quality.h) on up to `threads` threads (<= 0: every core).
QualityStats quality_stats_on(PointsView points, const std::vector<Tet>& tets,
                              QualityMeasure measure, double threshold, int bins, int threads);

}  // namespace lastresort::internal
