// Tetrahedron quality measures and summary statistics.
// Quality values are for measuring, never for topology decisions.
#pragma once

#include <string>
#include <vector>

#include "lastresort/types.h"

namespace lastresort {

// All measures are 1 for the regular tetrahedron, 0 for a flat one and
// negative for an inverted one (sign of the volume).
enum class QualityMeasure {
  volume_ratio,  // 6√2·V / l_rms³, l_rms the root mean square edge length (the paper's measure)
  radius_ratio,  // 3·r_in / R_circum
  mean_ratio,    // 12·(3V)^(2/3) / Σ l_i²
  min_dihedral,  // smallest dihedral angle / arccos(1/3) (70.53°)
};

const char* to_string(QualityMeasure m);
// Parses the names above; throws Error(invalid_argument) otherwise.
QualityMeasure parse_quality_measure(const std::string& name);

double tet_quality(const double* a, const double* b, const double* c, const double* d,
                   QualityMeasure measure = QualityMeasure::volume_ratio);

// Quality of each tet, #T.
std::vector<double> tet_qualities(PointsView points, TetsView tets,
                                  QualityMeasure measure = QualityMeasure::volume_ratio);

// Whether the tet is a sliver as quality_stats counts them: volume ratio below
// 0.05 or a dihedral angle below 5 degrees.
bool is_sliver(const double* a, const double* b, const double* c, const double* d);

// Smallest and largest of the six dihedral angles, in degrees.
std::array<double, 2> dihedral_angle_range(const double* a, const double* b, const double* c,
                                           const double* d);

struct QualityStats {
  QualityMeasure measure = QualityMeasure::volume_ratio;
  Index count = 0;
  double min = 0, max = 0, mean = 0;
  Index below_threshold = 0;  // q <= threshold
  double threshold = 0;
  double min_dihedral_deg = 0, max_dihedral_deg = 0;
  // Slivers: volume ratio < 0.05 or smallest dihedral < 5 degrees.
  Index slivers = 0;
  std::vector<Index> histogram;  // `bins` equal bins over [0, 1]; q < 0 counts in the first, q > 1 in the last
};

inline constexpr int kDefaultHistogramBins = 10;

QualityStats quality_stats(PointsView points, TetsView tets,
                           QualityMeasure measure = QualityMeasure::volume_ratio,
                           double threshold = 0.0, int bins = kDefaultHistogramBins);

}  // namespace lastresort
