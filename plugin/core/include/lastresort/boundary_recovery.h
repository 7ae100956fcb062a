// Boundary recovery without new vertices (the seed paper, §3.2, Algorithm 2),
// over the LAST RESORT cavity search.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lastresort/cavity_search.h"
#include "lastresort/quality.h"
#include "lastresort/types.h"

namespace lastresort {

enum class RecoveryPath {
  automatic,  // hull if the mesh's boundary is its points' convex hull, else carved
  hull,       // Γ covers the convex hull: recover Θ inside it, then drop the exterior
  carved,     // Γ is already (roughly) the volume inside Θ: the paper's open cavities
};
const char* to_string(RecoveryPath p);
RecoveryPath parse_recovery_path(const std::string& name);  // "auto", "hull", "carved"

struct RecoveryOptions {
  RecoveryPath path = RecoveryPath::automatic;
  // Cavity fills use only tets with quality above this (volume ratio by default).
  double threshold = 0.0;
  QualityMeasure measure = QualityMeasure::volume_ratio;
  // Per-cavity search budget (nodes); the cavity grows by one layer of tets
  // after a failure, at most `max_growth` times, before the face waits at the
  // back of the queue.
  std::int64_t cavity_node_budget = 100000;
  int max_growth = 3;
  // Whole-run budgets; <= 0 means unlimited. On exhaustion the faces recovered
  // so far are kept and reported.
  std::int64_t total_node_budget = 0;
  double time_budget_seconds = 0.0;
  // Opt-in: for a cavity proven infeasible, add one Steiner point strictly
  // inside it (never on Θ). Off by default; every point added is reported.
  bool allow_steiner = false;
};

enum class UnrecoveredReason {
  intersecting_input,  // the triangle crosses or overlaps another Θ triangle (exact)
  infeasible,          // proven: no fill without new vertices in the largest cavity tried
  budget,              // the search budget ended first
};
const char* to_string(UnrecoveredReason r);

struct UnrecoveredFace {
  Index face;  // index into the surface array
  Tri vertices;
  UnrecoveredReason reason;
  std::vector<Index> intersecting_faces;  // for intersecting_input: the other triangles
};

struct RecoveryResult {
  std::vector<Point> points;      // the input points, plus any opt-in Steiner points appended
  std::vector<Tet> tets;          // positively oriented
  std::vector<Index> materials;   // per tet: region id (see recover_boundary)
  RecoveryPath path_used = RecoveryPath::hull;
  Index missing_faces_before = 0;
  Index missing_faces_after = 0;
  Index recovered_faces = 0;
  Index steiner_points = 0;
  std::vector<UnrecoveredFace> unrecovered;
  std::int64_t nodes = 0;      // cavity search nodes, all cavities
  Index cavities = 0;          // cavity searches run
  bool valid = false;          // the exact validator's verdict on the output
};

// Recovers every triangle of `surface` (Θ, indices into points; closed shells,
// outward oriented, interface triangles once) as a face of the mesh, adding no
// vertex. `materials` (#T, optional) labels the input tets; out, regions are
// labelled by an exact flood fill across non-Θ faces: given input materials, each
// region takes the majority input label of its tets; else regions are numbered
// 1, 2, ... in order of their smallest tet. The exterior (hull path) is dropped.
// Input arrays are not modified. Throws Error for an invalid surface (open,
// non-manifold, degenerate), naming the elements.
RecoveryResult recover_boundary(PointsView points, const std::vector<Tet>& tets,
                                const std::vector<Tri>& surface,
                                const std::vector<Index>& materials = {},
                                const RecoveryOptions& options = {});

}  // namespace lastresort
