#include "internal/exact_range.h"

#include <cmath>
#include <string>

#include "lastresort/errors.h"

namespace lastresort::internal {

namespace {
const double kLow = std::ldexp(1.0, -100);
const double kHigh = std::ldexp(1.0, 100);
}  // namespace

int exactness_scale_exponent(PointsView points, const char* who, const Index* caller_ids) {
  if (points.data == nullptr) return 0;  // the caller reports a missing array
  double largest = 0, smallest = HUGE_VAL;
  Index largest_at = 0, smallest_at = 0;
  for (Index i = 0; i < points.count; ++i)
    for (int k = 0; k < 3; ++k) {
      const double a = std::fabs(points[i][k]);
      if (a == 0 || !std::isfinite(a)) continue;
      if (a > largest) largest = a, largest_at = i;
      if (a < smallest) smallest = a, smallest_at = i;
    }
  if (largest == 0 || (smallest >= kLow && largest <= kHigh)) return 0;
  int e = 0;
  std::frexp(largest, &e);    // largest = m 2^e, m in [0.5, 1)
  const int shift = 100 - e;  // largest * 2^shift < 2^100
  if (caller_ids != nullptr) smallest_at = caller_ids[smallest_at], largest_at = caller_ids[largest_at];
  if (std::ldexp(smallest, shift) < kLow)
    throw Error(ErrorCode::invalid_argument,
                std::string(who) + ": nonzero coordinate magnitudes span more than 2^200 (from point " +
                    std::to_string(smallest_at) + " to point " + std::to_string(largest_at) +
                    "), beyond the range of the exact predicates",
                ElementKind::vertex, {{smallest_at}, {largest_at}});
  return shift;
}

ExactRangePoints::ExactRangePoints(PointsView points, const char* who)
    : view_(points), exponent_(exactness_scale_exponent(points, who)) {
  if (exponent_ == 0) return;
  scaled_.resize(3 * static_cast<std::size_t>(points.count));
  for (std::size_t i = 0; i < scaled_.size(); ++i) scaled_[i] = std::ldexp(points.data[i], exponent_);
  view_ = PointsView{scaled_.data(), points.count};
}

void require_exact_range(PointsView points, const char* who) {
  if (points.data == nullptr) return;
  std::vector<std::vector<Index>> outside;
  for (Index i = 0; i < points.count; ++i)
    for (int k = 0; k < 3; ++k) {
      const double a = std::fabs(points[i][k]);
      if (a != 0 && std::isfinite(a) && (a < kLow || a > kHigh)) {
        outside.push_back({i});
        break;
      }
    }
  if (outside.empty()) return;
  const Index first = outside.front().front();
  throw Error(ErrorCode::invalid_argument,
              std::string(who) + ": " + std::to_string(outside.size()) +
                  " point(s) have a coordinate of magnitude outside [2^-100, 2^100], where the "
                  "exact predicates are exact (first: point " + std::to_string(first) +
                  "); scale the input by a power of two",
              ElementKind::vertex, std::move(outside));
}

}  // namespace lastresort::internal
