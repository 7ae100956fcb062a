// Bringing caller coordinates into the range where the predicates are exact.
#pragma once

#include <vector>

#include "lastresort/types.h"

namespace lastresort::internal {

// The predicates are exact for coordinates 0 or of magnitude in [2^-100, 2^100]
// (predicates.h). Scaling every coordinate by one power of two is exact and keeps
// every predicate sign (orient3d scales by s^3, the lifted insphere determinant
// by s^5) and every quality measure (they are scale-free), so inputs whose
// nonzero magnitudes span at most 2^200 are brought into that range. Returns the
// exponent (0 when already in range); throws Error(invalid_argument) naming the
// smallest and the largest point when the span is wider. `who` prefixes the message.
// `caller_ids`, when given, maps each row of `points` to the caller's point
// index for the error message (a cavity's own copy of its points).
int exactness_scale_exponent(PointsView points, const char* who,
                             const Index* caller_ids = nullptr);

// A view of `points` inside the exact range: the caller's array when it already
// is, else a copy scaled by 2^exponent(). Non-finite coordinates are left to the
// caller's own checks (they are skipped here).
class ExactRangePoints {
 public:
  ExactRangePoints(PointsView points, const char* who);
  PointsView view() const { return view_; }
  int exponent() const { return exponent_; }

 private:
  std::vector<double> scaled_;
  PointsView view_;
  int exponent_ = 0;
};

// Throws Error(invalid_argument) naming the points outside the exact range, for
// entry points that return coordinates and so must not rescale.
void require_exact_range(PointsView points, const char* who);

}  // namespace lastresort::internal
