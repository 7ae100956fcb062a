#include "lastresort/quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "lastresort/delaunay.h"
#include "lastresort/errors.h"

using namespace lastresort;

namespace {

const QualityMeasure kAllMeasures[] = {QualityMeasure::volume_ratio, QualityMeasure::radius_ratio,
                                       QualityMeasure::mean_ratio, QualityMeasure::min_dihedral};

// A positively oriented regular tet: alternate corners of the cube [-1,1]^3.
const Point kRegular[4] = {{{1, 1, 1}}, {{-1, 1, -1}}, {{1, -1, -1}}, {{-1, -1, 1}}};
// The corner tet of the unit cube.
const Point kCorner[4] = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}};

double quality(const Point (&p)[4], QualityMeasure m) {
  return tet_quality(p[0].data(), p[1].data(), p[2].data(), p[3].data(), m);
}

double deg(double rad) { return rad * 180.0 / 3.14159265358979323846; }

// n reproducible pseudo-random points in [0,1]² × [0,height] (an LCG: the same
// points on every platform).
std::vector<Point> random_points(int n, std::uint64_t seed, double height) {
  std::vector<Point> p;
  auto next = [&] {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(seed >> 11) / 9007199254740992.0;
  };
  for (int i = 0; i < n; ++i) {
    const double x = next(), y = next();
    p.push_back({x, y, height * next()});
  }
  return p;
}

}  // namespace

TEST(Quality, RegularTetIsOneForEveryMeasure) {
  for (QualityMeasure m : kAllMeasures) EXPECT_NEAR(quality(kRegular, m), 1.0, 1e-14) << to_string(m);
}

TEST(Quality, CornerTetKnownValues) {
  // Edges: three of length 1, three of √2, V = 1/6.
  // volume ratio = √2 / (3/2)^(3/2) = 4 / (3√3).
  EXPECT_NEAR(quality(kCorner, QualityMeasure::volume_ratio), 4.0 / (3.0 * std::sqrt(3.0)), 1e-14);
  // mean ratio = 12·(1/2)^(2/3) / 9.
  EXPECT_NEAR(quality(kCorner, QualityMeasure::mean_ratio), 12.0 * std::cbrt(0.25) / 9.0, 1e-14);
  // r = 3V/A = 1/(3+√3), R = √3/2, 3r/R = √3 − 1.
  EXPECT_NEAR(quality(kCorner, QualityMeasure::radius_ratio), std::sqrt(3.0) - 1.0, 1e-14);
  // smallest dihedral: between the slanted face and a coordinate plane, arccos(1/√3).
  EXPECT_NEAR(quality(kCorner, QualityMeasure::min_dihedral),
              std::acos(1.0 / std::sqrt(3.0)) / std::acos(1.0 / 3.0), 1e-14);
}

TEST(Quality, ScaleTranslationAndRotationInvariant) {
  // Rotation by 30° about z, scale 7.5, then translation.
  const double c = std::cos(3.14159265358979323846 / 6), s = std::sin(3.14159265358979323846 / 6);
  Point moved[4];
  for (int i = 0; i < 4; ++i) {
    const Point& p = kCorner[i];
    moved[i] = {7.5 * (c * p[0] - s * p[1]) + 3, 7.5 * (s * p[0] + c * p[1]) - 2, 7.5 * p[2] + 100};
  }
  for (QualityMeasure m : kAllMeasures)
    EXPECT_NEAR(quality(moved, m), quality(kCorner, m), 1e-12) << to_string(m);
}

TEST(Quality, InvertedIsNegativeOfPositive) {
  const Point inverted[4] = {kCorner[1], kCorner[0], kCorner[2], kCorner[3]};
  for (QualityMeasure m : kAllMeasures) {
    EXPECT_LT(quality(inverted, m), 0.0) << to_string(m);
    EXPECT_NEAR(quality(inverted, m), -quality(kCorner, m), 1e-14) << to_string(m);
  }
}

TEST(Quality, FlatIsZero) {
  const Point flat[4] = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{1, 1, 0}}};
  const Point collapsed[4] = {{{0, 0, 0}}, {{0, 0, 0}}, {{0, 0, 0}}, {{0, 0, 0}}};
  for (QualityMeasure m : kAllMeasures) {
    EXPECT_EQ(quality(flat, m), 0.0) << to_string(m);
    EXPECT_EQ(quality(collapsed, m), 0.0) << to_string(m);
  }
}

TEST(Quality, NearlyFlatSliverIsSmallForEveryMeasure) {
  // Four points near a square, one lifted slightly: the classic sliver.
  const Point sliver[4] = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{1, 1, 1e-3}}};
  for (QualityMeasure m : kAllMeasures) {
    const double q = quality(sliver, m);
    EXPECT_GT(q, 0.0) << to_string(m);
    EXPECT_LT(q, 0.01) << to_string(m);
  }
}

TEST(Quality, DihedralRangeRegularAndCorner) {
  const auto r = dihedral_angle_range(kRegular[0].data(), kRegular[1].data(), kRegular[2].data(),
                                      kRegular[3].data());
  EXPECT_NEAR(r[0], 70.528779365509308, 1e-10);
  EXPECT_NEAR(r[1], 70.528779365509308, 1e-10);
  const auto c = dihedral_angle_range(kCorner[0].data(), kCorner[1].data(), kCorner[2].data(),
                                      kCorner[3].data());
  EXPECT_NEAR(c[0], deg(std::acos(1.0 / std::sqrt(3.0))), 1e-10);  // 54.7356°
  EXPECT_NEAR(c[1], 90.0, 1e-10);
}

TEST(Quality, ParseAndPrintMeasures) {
  for (QualityMeasure m : kAllMeasures) EXPECT_EQ(parse_quality_measure(to_string(m)), m);
  try {
    parse_quality_measure("aspect");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument);
  }
}

TEST(Quality, TetQualitiesAndStats) {
  // Regular tet, corner tet, inverted corner tet, sliver, over one point array.
  std::vector<Point> pts = {kRegular[0], kRegular[1], kRegular[2], kRegular[3],
                            {{10, 0, 0}}, {{11, 0, 0}}, {{10, 1, 0}}, {{10, 0, 1}},
                            {{20, 0, 0}}, {{21, 0, 0}}, {{20, 1, 0}}, {{21, 1, 1e-3}}};
  std::vector<Tet> tets = {{0, 1, 2, 3}, {4, 5, 6, 7}, {5, 4, 6, 7}, {8, 9, 10, 11}};
  const auto q = tet_qualities(view(pts), tets);
  ASSERT_EQ(q.size(), 4u);
  EXPECT_NEAR(q[0], 1.0, 1e-14);
  EXPECT_NEAR(q[1], 4.0 / (3.0 * std::sqrt(3.0)), 1e-14);
  EXPECT_NEAR(q[2], -q[1], 1e-14);

  const QualityStats s = quality_stats(view(pts), tets, QualityMeasure::volume_ratio, 0.5, 4);
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.min, q[2]);
  EXPECT_DOUBLE_EQ(s.max, q[0]);
  EXPECT_NEAR(s.mean, (q[0] + q[1] + q[2] + q[3]) / 4, 1e-15);
  EXPECT_EQ(s.below_threshold, 2);  // the inverted one and the sliver
  EXPECT_DOUBLE_EQ(s.threshold, 0.5);
  EXPECT_EQ(s.slivers, 2);          // inverted (volume ratio < 0.05) and the sliver
  EXPECT_NEAR(s.max_dihedral_deg, 180.0, 1.0);  // the sliver has two angles near 180°
  EXPECT_LT(s.min_dihedral_deg, 1.0);
  // Histogram over [0,1] in 4 bins: inverted + sliver in bin 0, corner (0.77) in bin 3,
  // regular (1.0) in the last bin.
  ASSERT_EQ(s.histogram.size(), 4u);
  EXPECT_EQ(s.histogram[0], 2);
  EXPECT_EQ(s.histogram[1], 0);
  EXPECT_EQ(s.histogram[2], 0);
  EXPECT_EQ(s.histogram[3], 2);
}

TEST(Quality, StatsOfEmptyMeshAndBadInput) {
  std::vector<Point> pts = {kCorner[0], kCorner[1], kCorner[2], kCorner[3]};
  const QualityStats s = quality_stats(view(pts), {});
  EXPECT_EQ(s.count, 0);
  EXPECT_EQ(s.histogram.size(), 10u);
  EXPECT_THROW(quality_stats(view(pts), {{0, 1, 2, 3}}, QualityMeasure::volume_ratio, 0, 0), Error);
  try {
    tet_qualities(view(pts), {{0, 1, 2, 3}, {0, 1, 2, 4}});
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument);
    EXPECT_EQ(e.element_kind(), ElementKind::tet);
    ASSERT_EQ(e.elements().size(), 1u);
    EXPECT_EQ(e.elements()[0], std::vector<Index>{1});
  }
}

TEST(Quality, SignIsTheExactOrientation) {
  // Nearly flat: d is 1e-17 above the plane z = x·2^-30 of a, b, c; the rounded
  // determinant cannot be trusted but the sign comes from orient3d.
  const double h = std::ldexp(1.0, -30);
  const Point above[4] = {{{0, 0, 0}}, {{1, 0, h}}, {{0, 1, 0}}, {{0.5, 0.5, 0.5 * h + 1e-17}}};
  const Point below[4] = {{{0, 0, 0}}, {{1, 0, h}}, {{0, 1, 0}}, {{0.5, 0.5, 0.5 * h - 1e-17}}};
  for (QualityMeasure m : kAllMeasures) {
    EXPECT_GE(quality(above, m), 0.0) << to_string(m);
    EXPECT_LE(quality(below, m), 0.0) << to_string(m);
  }
  const Point nan[4] = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, std::nan("")}}};
  for (QualityMeasure m : kAllMeasures) EXPECT_TRUE(std::isnan(quality(nan, m))) << to_string(m);
}

// is_sliver is the test quality_stats counts with: on a Delaunay mesh of random
// points (slivers of both kinds, flat by volume and by a sharp dihedral angle)
// the two counts agree.
TEST(Quality, IsSliverAgreesWithTheStatisticsCount) {
  const std::vector<Point> p = random_points(400, 12345, 1.0);
  const std::vector<Tet> tets = delaunay(view(p)).tets;
  Index slivers = 0;
  for (const Tet& t : tets)
    slivers += is_sliver(p[t[0]].data(), p[t[1]].data(), p[t[2]].data(), p[t[3]].data());
  EXPECT_GT(slivers, 0);
  EXPECT_LT(slivers, static_cast<Index>(tets.size()));
  EXPECT_EQ(slivers, quality_stats(view(p), tets).slivers);
  EXPECT_EQ(slivers, quality_stats(view(p), tets, QualityMeasure::radius_ratio).slivers);
}

// The statistics find the extreme dihedral angles without evaluating them
// (from 6·volume·edge length in place of the normals' cross product): on every
// tet of a random Delaunay mesh, a one-tet mesh's extremes are the angles
// dihedral_angle_range evaluates, and the mesh's are their minimum and maximum.
TEST(Quality, StatisticsDihedralExtremesAgreeWithTheAngles) {
  const std::vector<Point> p = random_points(300, 777, 0.2);  // a flat box: slivers
  const std::vector<Tet> tets = delaunay(view(p)).tets;
  double lo = 180, hi = 0;
  for (const Tet& t : tets) {
    const auto r = dihedral_angle_range(p[t[0]].data(), p[t[1]].data(), p[t[2]].data(), p[t[3]].data());
    const QualityStats one = quality_stats(view(p), {t});
    ASSERT_NEAR(one.min_dihedral_deg, r[0], 1e-9 * std::max(1.0, r[0]));
    ASSERT_NEAR(one.max_dihedral_deg, r[1], 1e-9 * r[1]);
    lo = std::min(lo, r[0]);
    hi = std::max(hi, r[1]);
  }
  const QualityStats s = quality_stats(view(p), tets);
  EXPECT_LT(lo, 5.0);  // the mesh has sharp angles, the case that matters
  EXPECT_NEAR(s.min_dihedral_deg, lo, 1e-9 * std::max(1.0, lo));
  EXPECT_NEAR(s.max_dihedral_deg, hi, 1e-9 * hi);
}
