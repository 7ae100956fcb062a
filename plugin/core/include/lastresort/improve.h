// Quality improvement without new vertices (the seed paper, §3.1): each poor
// element's neighbourhood is carved out and refilled by the LAST RESORT search
// with the best worst-element quality it can prove, keeping Θ and material
// interfaces.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lastresort/quality.h"
#include "lastresort/types.h"

namespace lastresort {

struct ImproveOptions {
  // η_e: elements with quality <= threshold are targets, worst first.
  double threshold = 0.3;
  QualityMeasure measure = QualityMeasure::volume_ratio;
  // Search nodes per cavity (the fill is optimizing: the best fill found within
  // this budget is used; a search with no fill after a quarter of it stops).
  std::int64_t cavity_node_budget = 2000;
  // Passes over the targets, worst first; a pass that improves nothing ends
  // the run. Before them, up to as many sweeps with the two small cavities
  // only (see star_cavity_threshold), while they improve something: they fix
  // most of the worst elements in a fraction of the time, so a run that hits
  // its budget has raised the worst element the most. A refill's own elements
  // below the threshold join the pass they were made in.
  int max_passes = 3;
  // Whole-run budgets; <= 0 means unlimited. The time budget counts from the
  // end of the input checks; what was improved by then is kept.
  std::int64_t total_node_budget = 0;
  double time_budget_seconds = 0.0;
  // The first cavity is the element and its face neighbours, the second adds
  // their face neighbours; the third, for elements of quality at or below
  // star_cavity_threshold, is every tet sharing a vertex with the element (the
  // paper's cavity), grown by `grow` layers of face neighbours. The default
  // gives the paper's cavity to slivers (volume ratio below 0.05, as the
  // reports count them); set it to `threshold` to give it to every target (a
  // little better, and ten or more times slower).
  double star_cavity_threshold = 0.05;
  // A vertex-star cavity is refilled only when every new tet is also above
  // this floor (the default: the sliver level), so that the paper's cavity,
  // the expensive last resort, is spent on removing a sliver rather than on
  // trading it for slightly better ones, which is the small cavities' work.
  // Asked for that, its searches end far sooner: most star cavities of a
  // sliver have a better worst element only with more slivers, which the
  // acceptance rule then refused after a search to optimality (an
  // 80k-triangle folded surface took 278 s to improve instead of 22 s, for
  // 4% fewer slivers). 0: any strictly better worst element.
  double star_cavity_floor = 0.05;
  // Threads that search the cavities of far-apart elements at once (<= 0:
  // every core). The output is the same for every thread count.
  int threads = 0;
  int grow = 0;
};

enum class UnimprovedReason {
  no_better_fill,  // the search proved or found nothing better than the current cavity
  budget,          // a budget ended first
};
const char* to_string(UnimprovedReason r);

struct UnimprovedElement {
  Tet vertices;
  double quality = 0;
  UnimprovedReason reason = UnimprovedReason::no_better_fill;
  // All four vertices are surface vertices: no vertex inside the domain is
  // near to reconnect to, so on a flat or thin part of the surface no fill of
  // these vertices is much better (interior points would give it room).
  bool on_surface = false;
};

struct ImproveResult {
  std::vector<Tet> tets;         // positively oriented
  std::vector<Index> materials;  // per tet (empty when none were given)
  Index improved_elements = 0;   // targets whose cavity was replaced by a better fill
  std::vector<UnimprovedElement> unimproved;  // targets left at the end
  double min_quality_before = 0, min_quality_after = 0;
  double mean_quality_before = 0, mean_quality_after = 0;
  // Of the input and of the output tets (options.measure; below_threshold
  // counts q <= options.threshold; 10 histogram bins), as quality_stats gives.
  QualityStats quality_before, quality_after;
  std::int64_t nodes = 0;  // cavity search nodes
  Index cavities = 0;      // cavity searches run
  bool valid = false;      // the exact validator's verdict (against `surface` when given)
  double seconds = 0;      // wall time of the improvement, its checks and validation included
};

// Improves the elements of (points, tets) whose quality is <= threshold. A
// cavity is made of tets of the target's material only (so material interfaces
// stay on the shell); Θ triangles strictly inside the cavity are constraints;
// the shell, and so the mesh boundary, is kept exactly. A refill is accepted only
// when its worst element is strictly better than the cavity's current worst,
// and, if its mean quality is lower, it has no more slivers (is_sliver) than the
// tets it replaces; a vertex-star cavity's, only when its worst element is also
// above star_cavity_floor.
// Points are never added or moved. Input arrays are not modified. Deterministic
// for the same input and node budgets. Throws Error(invalid_argument) for
// out-of-range indices or a materials array of the wrong length, and
// Error(invalid_mesh) for a non-conforming input.
ImproveResult improve_quality(PointsView points, TetsView tets,
                              const std::vector<Tri>& surface = {},
                              const std::vector<Index>& materials = {},
                              const ImproveOptions& options = {});

}  // namespace lastresort
