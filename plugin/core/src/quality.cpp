// Tetrahedron quality measures. Floating point on purpose: these values rank
// and threshold tets, they never decide topology (that is predicates.h's job).
#include "lastresort/quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lastresort/errors.h"
#include "lastresort/predicates.h"
#include "internal/parallel.h"
#include "internal/exact_range.h"
#include "internal/quality_stats.h"
#include "internal/vec3.h"

namespace lastresort {

using internal::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;
// Dihedral angle of the regular tetrahedron, arccos(1/3), in radians.
const double kRegularDihedral = std::acos(1.0 / 3.0);

// Edges as vertex pairs, in the order of TetGeometry::edge2. The faces
// opposite vertices k < l (pair number e in k, l order) share edge 5 - e.
constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

struct TetGeometry {
  Vec3 p[4];
  double edge2[6];  // squared edge lengths, in kEdges order
  double volume6;   // |det[b-a, c-a, d-a]| = 6·volume, in floating point
  int sign;         // exact orientation (orient3d): the sign of every measure
  bool finite;      // all coordinates finite; otherwise every measure is NaN
};

// The vertices' coordinates in lexicographic order (a sorting network: five
// compare-exchanges; distinct tets give the same value for any vertex order).
void sort_vertices(const double* v[4]) {
  auto exchange = [&](int i, int j) {
    if (std::lexicographical_compare(v[j], v[j] + 3, v[i], v[i] + 3)) std::swap(v[i], v[j]);
  };
  exchange(0, 1);
  exchange(2, 3);
  exchange(0, 2);
  exchange(1, 3);
  exchange(1, 2);
}

// `sign`: orient3d(a, b, c, d) when the caller knows it (then the coordinates
// are finite), or 0 to compute it here.
TetGeometry load(const double* a, const double* b, const double* c, const double* d,
                 int sign = 0) {
  TetGeometry g;
  // Every measure is a symmetric function of the vertices (up to the exact sign
  // below), so compute it in one canonical order: lexicographic by coordinates.
  // The same tet then gets the same value for every vertex order, and the base
  // vertex is an extreme one, which keeps the differences well conditioned for
  // needles (a far apex taken as base makes the edge vectors nearly parallel).
  const double* v[4] = {a, b, c, d};
  sort_vertices(v);
  for (int i = 0; i < 4; ++i) g.p[i] = Vec3::of(v[i]);
  for (int e = 0; e < 6; ++e) g.edge2[e] = internal::norm2(g.p[kEdges[e][1]] - g.p[kEdges[e][0]]);
  g.volume6 = std::fabs(
      internal::dot(g.p[1] - g.p[0], internal::cross(g.p[2] - g.p[0], g.p[3] - g.p[0])));
  if (sign != 0) {
    g.finite = true;
    g.sign = sign;
    return g;
  }
  // The sign is exact so that "q > 0" agrees with the validator's orientation
  // test even for nearly flat tets, where the rounded determinant may lie.
  g.finite = true;
  for (const double* p : {a, b, c, d})
    for (int k = 0; k < 3; ++k) g.finite = g.finite && std::isfinite(p[k]);
  g.sign = g.finite ? orient3d(a, b, c, d) : 0;
  return g;
}

// Sum of the squared lengths of the six edges.
double sum_squared_edges(const TetGeometry& g) {
  double s = 0;
  for (double l2 : g.edge2) s += l2;
  return s;
}

double volume_ratio(const TetGeometry& g) {
  const double l2 = sum_squared_edges(g) / 6.0;
  if (!(l2 > 0)) return 0.0;
  // 6√2·V with V = volume6/6.
  return g.sign * std::sqrt(2.0) * g.volume6 / (l2 * std::sqrt(l2));
}

double mean_ratio(const TetGeometry& g) {
  const double s = sum_squared_edges(g);
  if (!(s > 0)) return 0.0;
  const double three_v = g.volume6 / 2.0;
  return g.sign * 12.0 * std::cbrt(three_v * three_v) / s;
}

// 3r/R = 216·V² / (A·√P), with A the total face area and
// P = (aA+bB+cC)(aA+bB−cC)(aA−bB+cC)(−aA+bB+cC) from the products of opposite
// edge lengths (R = √P / 24V); this form needs no division by the volume.
double radius_ratio(const TetGeometry& g) {
  double area = 0;
  for (const auto& f : kTetFaces)
    area += 0.5 * internal::norm(internal::cross(g.p[f[1]] - g.p[f[0]], g.p[f[2]] - g.p[f[0]]));
  auto len = [&](int i, int j) { return internal::norm(g.p[j] - g.p[i]); };
  const double x = len(0, 1) * len(2, 3);
  const double y = len(0, 2) * len(1, 3);
  const double z = len(0, 3) * len(1, 2);
  const double p = (x + y + z) * (x + y - z) * (x - y + z) * (-x + y + z);
  if (!(p > 0) || !(area > 0)) return 0.0;
  const double v = g.volume6 / 6.0;
  return g.sign * 216.0 * v * v / (area * std::sqrt(p));
}

// The six dihedral angles in radians. The edge shared by the faces opposite
// vertices k and l has the angle π − ∠(n_k, n_l) between their outward normals;
// atan2 keeps it accurate near 0 and π. Flipping the orientation flips every
// normal, so the angles do not depend on it.
std::array<double, 6> dihedral_angles(const TetGeometry& g) {
  Vec3 n[4];
  for (int k = 0; k < 4; ++k) {
    const auto& f = kTetFaces[k];
    n[k] = internal::cross(g.p[f[1]] - g.p[f[0]], g.p[f[2]] - g.p[f[0]]);
  }
  std::array<double, 6> angles{};
  int e = 0;
  for (int k = 0; k < 4; ++k)
    for (int l = k + 1; l < 4; ++l)
      angles[e++] = std::atan2(internal::norm(internal::cross(n[k], n[l])), -internal::dot(n[k], n[l]));
  return angles;
}

// The smallest and largest of dihedral_angles(g) without evaluating them: the
// angle atan2(y, x) of an edge (y > 0) falls as x / y grows, so the extreme
// edges are picked by comparing x·y' with x'·y, and each is given as (x, y)
// (angle = atan2(y, x)) and as its cotangent x / y, which orders angles across
// tets. y = |n_k × n_l| is 6·volume·(length of the shared edge) (sin θ =
// 3·V·ℓ / (2·A_k·A_l)), which costs a square root where the cross product of
// the normals costs nine products, and keeps accuracy where the normals are
// nearly parallel. A zero volume or non-finite values give `plain`: then lo
// and hi hold the angles themselves.
struct DihedralExtremes {
  bool plain;
  double lo, hi;              // when plain
  double x_lo, y_lo, x_hi, y_hi;  // otherwise
  double cot_lo, cot_hi;
};

DihedralExtremes dihedral_extremes(const TetGeometry& g) {
  Vec3 n[4];
  for (int k = 0; k < 4; ++k) {
    const auto& f = kTetFaces[k];
    n[k] = internal::cross(g.p[f[1]] - g.p[f[0]], g.p[f[2]] - g.p[f[0]]);
  }
  double x[6], y[6];
  int e = 0;
  DihedralExtremes d{};
  for (int k = 0; k < 4; ++k)
    for (int l = k + 1; l < 4; ++l, ++e) {
      y[e] = g.volume6 * std::sqrt(g.edge2[5 - e]);
      x[e] = -internal::dot(n[k], n[l]);
      d.plain = d.plain || !(y[e] > 0) || !std::isfinite(y[e]) || !std::isfinite(x[e]);
    }
  if (d.plain) {
    const auto angles = dihedral_angles(g);
    const auto [lo, hi] = std::minmax_element(angles.begin(), angles.end());
    d.lo = *lo, d.hi = *hi;
    return d;
  }
  int smallest = 0, largest = 0;
  for (int i = 1; i < 6; ++i) {
    if (x[i] * y[smallest] > x[smallest] * y[i]) smallest = i;
    if (x[i] * y[largest] < x[largest] * y[i]) largest = i;
  }
  d.x_lo = x[smallest], d.y_lo = y[smallest], d.cot_lo = x[smallest] / y[smallest];
  d.x_hi = x[largest], d.y_hi = y[largest], d.cot_hi = x[largest] / y[largest];
  return d;
}

double min_dihedral(const TetGeometry& g) {
  const auto angles = dihedral_angles(g);
  // No tetrahedron's smallest dihedral angle exceeds the regular one's; a larger
  // value can only come from rounding in a nearly flat tet.
  return g.sign * std::min(1.0, *std::min_element(angles.begin(), angles.end()) / kRegularDihedral);
}

double quality_of(const TetGeometry& g, QualityMeasure measure) {
  if (!g.finite) return std::numeric_limits<double>::quiet_NaN();
  if (g.sign == 0) return 0.0;  // exactly flat: every measure is 0 by definition
  switch (measure) {
    case QualityMeasure::volume_ratio: return volume_ratio(g);
    case QualityMeasure::radius_ratio: return radius_ratio(g);
    case QualityMeasure::mean_ratio: return mean_ratio(g);
    case QualityMeasure::min_dihedral: return min_dihedral(g);
  }
  throw Error(ErrorCode::invalid_argument, "unknown quality measure");
}

void check_tet_indices(PointsView points, TetsView tets) {
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (Index v : tets[t])
      if (v < 0 || v >= points.count)
        throw Error(ErrorCode::invalid_argument,
                    "tet " + std::to_string(t) + " has vertex index " + std::to_string(v) +
                        " outside [0, " + std::to_string(points.count) + ")",
                    ElementKind::tet, {{static_cast<Index>(t)}});
}

TetGeometry load(PointsView points, const Tet& t) {
  return load(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
}

// Slivers as the reports count them (quality.h): volume ratio below 0.05 or a
// dihedral angle below 5 degrees, the angle compared by cotangent unless plain.
constexpr double kSliverVolumeRatio = 0.05;
const double kSliverDihedral = 5.0 * kPi / 180.0;
const double kSliverCotangent = 1.0 / std::tan(kSliverDihedral);  // angle < 5° ⇔ cot > this

bool sharp(const DihedralExtremes& d) {
  return d.plain ? d.lo < kSliverDihedral : d.cot_lo > kSliverCotangent;
}

bool sliver(double volume_ratio, const DihedralExtremes& d) {
  return volume_ratio < kSliverVolumeRatio || sharp(d);
}

}  // namespace

const char* to_string(QualityMeasure m) {
  switch (m) {
    case QualityMeasure::volume_ratio: return "volume_ratio";
    case QualityMeasure::radius_ratio: return "radius_ratio";
    case QualityMeasure::mean_ratio: return "mean_ratio";
    case QualityMeasure::min_dihedral: return "min_dihedral";
  }
  return "unknown";
}

QualityMeasure parse_quality_measure(const std::string& name) {
  for (QualityMeasure m : {QualityMeasure::volume_ratio, QualityMeasure::radius_ratio,
                           QualityMeasure::mean_ratio, QualityMeasure::min_dihedral})
    if (name == to_string(m)) return m;
  throw Error(ErrorCode::invalid_argument,
              "unknown quality measure '" + name +
                  "' (expected volume_ratio, radius_ratio, mean_ratio or min_dihedral)");
}

double tet_quality(const double* a, const double* b, const double* c, const double* d,
                   QualityMeasure measure) {
  return quality_of(load(a, b, c, d), measure);
}

double internal::positive_tet_quality(const double* a, const double* b, const double* c,
                                      const double* d, QualityMeasure measure) {
  return quality_of(load(a, b, c, d, 1), measure);
}

std::vector<double> tet_qualities(PointsView points, TetsView tets,
                                  QualityMeasure measure) {
  check_tet_indices(points, tets);
  const internal::ExactRangePoints in_range(points, "tet_qualities");
  points = in_range.view();
  std::vector<double> q(tets.size());
  for (std::size_t t = 0; t < tets.size(); ++t) q[t] = quality_of(load(points, tets[t]), measure);
  return q;
}

bool is_sliver(const double* a, const double* b, const double* c, const double* d) {
  const TetGeometry g = load(a, b, c, d);
  return sliver(quality_of(g, QualityMeasure::volume_ratio), dihedral_extremes(g));
}

std::array<double, 2> dihedral_angle_range(const double* a, const double* b, const double* c,
                                           const double* d) {
  const auto angles = dihedral_angles(load(a, b, c, d));
  const auto [lo, hi] = std::minmax_element(angles.begin(), angles.end());
  const double to_deg = 180.0 / kPi;
  return {*lo * to_deg, *hi * to_deg};
}

QualityStats quality_stats(PointsView points, TetsView tets,
                           QualityMeasure measure, double threshold, int bins) {
  return internal::quality_stats_on(points, tets, measure, threshold, bins, 0);
}

QualityStats internal::quality_stats_on(PointsView points, TetsView tets,
                                        QualityMeasure measure, double threshold, int bins,
                                        int threads) {
  if (bins < 1)
    throw Error(ErrorCode::invalid_argument,
                "quality_stats needs at least one histogram bin, got " + std::to_string(bins));
  check_tet_indices(points, tets);
  const internal::ExactRangePoints in_range(points, "quality_stats");
  points = in_range.view();
  QualityStats s;
  s.measure = measure;
  s.count = static_cast<Index>(tets.size());
  s.threshold = threshold;
  s.histogram.assign(static_cast<std::size_t>(bins), 0);
  if (tets.empty()) return s;

  // Fixed chunks summed in chunk order: the same figures on any number of
  // threads (the chunking, not the thread count, decides the rounding).
  struct Partial {
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
    double min_angle = std::numeric_limits<double>::infinity();
    double max_angle = -std::numeric_limits<double>::infinity();
    double sum = 0;
    Index below = 0, slivers = 0;
    std::vector<Index> histogram;
    // The smallest and largest angles of the non-plain tets, as (x, y) and cotangent.
    double cot_smallest = -std::numeric_limits<double>::infinity(), x_lo = 0, y_lo = 0;
    double cot_largest = std::numeric_limits<double>::infinity(), x_hi = 0, y_hi = 0;
  };
  constexpr std::size_t kChunk = std::size_t{1} << 16;
  constexpr std::size_t kPrefetchDistance = 8;
  const int chunks = static_cast<int>((tets.size() + kChunk - 1) / kChunk);
  std::vector<Partial> partials(static_cast<std::size_t>(chunks));
  internal::parallel_for(chunks, internal::worker_count(chunks, threads), [&](int c, int) {
    Partial& part = partials[static_cast<std::size_t>(c)];
    part.histogram.assign(static_cast<std::size_t>(bins), 0);
    const std::size_t end = std::min(tets.size(), (static_cast<std::size_t>(c) + 1) * kChunk);
    for (std::size_t k = static_cast<std::size_t>(c) * kChunk; k < end; ++k) {
      // The points of a large mesh's tets are scattered in memory: fetch those
      // of a tet a few iterations ahead (misses cost more than the arithmetic).
      if (k + kPrefetchDistance < end)
        for (Index v : tets[k + kPrefetchDistance]) __builtin_prefetch(points[v]);
      const TetGeometry g = load(points, tets[k]);
      const double q = quality_of(g, measure);
      part.min = std::min(part.min, q);
      part.max = std::max(part.max, q);
      part.sum += q;
      if (q <= threshold) ++part.below;
      // Angles are compared by cotangent and evaluated once per chunk.
      const DihedralExtremes d = dihedral_extremes(g);
      if (d.plain) {
        part.min_angle = std::min(part.min_angle, d.lo);
        part.max_angle = std::max(part.max_angle, d.hi);
      } else {
        if (d.cot_lo > part.cot_smallest) part.cot_smallest = d.cot_lo, part.x_lo = d.x_lo, part.y_lo = d.y_lo;
        if (d.cot_hi < part.cot_largest) part.cot_largest = d.cot_hi, part.x_hi = d.x_hi, part.y_hi = d.y_hi;
      }
      const double vr =
          measure == QualityMeasure::volume_ratio ? q : quality_of(g, QualityMeasure::volume_ratio);
      part.slivers += sliver(vr, d);
      // NaN (non-finite input) lands in the first bin rather than indexing out of range.
      const double scaled = std::floor(q * bins);
      const int bin = scaled >= bins ? bins - 1 : (scaled >= 0 ? static_cast<int>(scaled) : 0);
      ++part.histogram[static_cast<std::size_t>(bin)];
    }
    if (part.cot_smallest > -std::numeric_limits<double>::infinity())
      part.min_angle = std::min(part.min_angle, std::atan2(part.y_lo, part.x_lo));
    if (part.cot_largest < std::numeric_limits<double>::infinity())
      part.max_angle = std::max(part.max_angle, std::atan2(part.y_hi, part.x_hi));
  });
  s.min = std::numeric_limits<double>::infinity();
  s.max = -std::numeric_limits<double>::infinity();
  double min_angle = std::numeric_limits<double>::infinity();
  double max_angle = -std::numeric_limits<double>::infinity();
  double sum = 0;
  for (const Partial& part : partials) {
    s.min = std::min(s.min, part.min);
    s.max = std::max(s.max, part.max);
    min_angle = std::min(min_angle, part.min_angle);
    max_angle = std::max(max_angle, part.max_angle);
    sum += part.sum;
    s.below_threshold += part.below;
    s.slivers += part.slivers;
    for (std::size_t b = 0; b < s.histogram.size(); ++b) s.histogram[b] += part.histogram[b];
  }
  s.mean = sum / static_cast<double>(tets.size());
  s.min_dihedral_deg = min_angle * 180.0 / kPi;
  s.max_dihedral_deg = max_angle * 180.0 / kPi;
  return s;
}

}  // namespace lastresort
