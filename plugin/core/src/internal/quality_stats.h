// quality_stats on a given number of threads, for callers that run it beside
// other work (the figures are the same for every thread count), and
// tet_quality for a tet whose orientation is known.
#pragma once

#include <vector>

#include "lastresort/quality.h"

namespace lastresort::internal {

// tet_quality(a, b, c, d, measure) of a tet the caller knows to be exactly
// positively oriented, with finite coordinates: the same value, without
// evaluating the orientation again (the cavity search has it).
double positive_tet_quality(const double* a, const double* b, const double* c, const double* d,
                            QualityMeasure measure);

// quality_stats (quality.h) on up to `threads` threads (<= 0: every core).
QualityStats quality_stats_on(PointsView points, TetsView tets,
                              QualityMeasure measure, double threshold, int bins, int threads);

}  // namespace lastresort::internal
