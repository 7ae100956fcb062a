// Boundary recovery without new vertices (the seed paper, §3.2, Algorithm 2),
// over the LAST RESORT cavity search.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "lastresort/cavity_search.h"
#include "lastresort/delaunay.h"
#include "lastresort/improve.h"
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
  // Per-cavity search budget (nodes; <= 0: unlimited). After a failed fill the
  // cavity grows (see max_growth); when the largest fails, the face waits at the
  // back of the queue. The first pass gives each search at most 500 nodes and
  // no layer beyond the paper's cavity; a pass that recovers nothing allows one
  // more layer, up to max_growth, and then raises the budget tenfold up to this
  // one; the run stops when a pass at the full growth and budget recovers nothing.
  std::int64_t cavity_node_budget = 100000;
  // Growth: the first cavity is the tets the missing triangle passes through
  // (closed under the shell faces it crosses), the next two add one layer of
  // face neighbours each, the fourth adds the paper's cavity (every tet sharing
  // a vertex with the triangle); then up to `max_growth` more layers.
  int max_growth = 3;
  // Keep searching each cavity for its best fill (worst, then mean quality)
  // instead of taking the first valid one. Off: recovery is much faster.
  bool optimize = false;
  // Threads that search cavities of far-apart faces at once (<= 0: every
  // core). The output is the same for every thread count.
  int threads = 0;
  // Whole-run budgets; <= 0 means unlimited. On exhaustion the faces recovered
  // so far are kept and reported.
  std::int64_t total_node_budget = 0;
  double time_budget_seconds = 0.0;
  // Opt-in: for a cavity proven infeasible, add one Steiner point strictly
  // inside it (never on Θ). Off by default; every point added is reported.
  bool allow_steiner = false;
  // Then raise the recovered mesh's quality in the same call: improve_quality
  // with `improvement`, without checking the mesh again (the recovery's
  // validation did, and gives the adjacency and the boundary's crossings that
  // the improvement needs). Off by default.
  bool improve = false;
  ImproveOptions improvement;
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

// Where a call's wall time went, in seconds, phase by phase on the calling
// thread (a phase that waits for work on a second thread counts the wait).
struct RecoveryTimings {
  double delaunay = 0;     // recover_delaunay's triangulation; 0 for recover_boundary
  double input_check = 0;  // the mesh (recover_boundary) and Θ checks
  // The working mesh, the Θ triangles present and Θ's self-intersections, the
  // path, the hull's ghost pyramids, the shells' orientation.
  double setup = 0;
  double faces = 0;        // the queue of missing faces: cavities carved, searched, filled
  double regions = 0;      // the regions' flood fill, the exterior dropped, the output built
  double validation = 0;   // the output's exact validation and quality statistics
  double improvement = 0;  // options.improve
  double total = 0;        // the whole call
  // Every field by its name ("delaunay", "input_check", ..., "total"), in this order.
  std::array<std::pair<const char*, double>, 8> named() const {
    return {{{"delaunay", delaunay},
             {"input_check", input_check},
             {"setup", setup},
             {"faces", faces},
             {"regions", regions},
             {"validation", validation},
             {"improvement", improvement},
             {"total", total}}};
  }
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
  Index flips = 0;             // smallest cavities (2-3 and 3-2 flips) refilled without a search
  bool valid = false;          // the exact validator's verdict on the output
  // The quality of the input tets and of the output tets (options.measure;
  // below_threshold counts q <= options.threshold; 10 histogram bins).
  QualityStats quality_before, quality_after;
  // Θ triangles of shells given inward oriented (every triangle reversed), which
  // the recovery reversed: the output is validated against Θ with them reversed.
  std::vector<Index> reversed_faces;
  // With options.improve: whether the improvement ran (it needs a conforming
  // output, which the recovery always gives) and its result, whose tets and
  // materials are `tets` and `materials` above (left empty here). Then
  // `quality_after` and `valid` are the improved mesh's, and
  // improvement.quality_before is the recovered mesh's.
  bool improved = false;
  ImproveResult improvement;
  RecoveryTimings timings;
};

// Recovers every triangle of `surface` (Θ, indices into points; closed shells,
// outward oriented, interface triangles once, or each material's own closed
// surface: a triangle given twice in opposite orientations, and nowhere else,
// is one interface triangle, and reports name both copies) as a face of the mesh, adding no
// vertex. `materials` (#T, optional) labels the input tets; out, regions are
// labelled by an exact flood fill across non-Θ faces: given input materials, each
// region takes the majority input label of its tets; else regions are numbered
// 1, 2, ... in order of their smallest tet. The exterior (hull path) is dropped.
// Input arrays are not modified. Throws Error for an invalid surface (open,
// non-manifold, degenerate), naming the elements.
//
// Θ is checked first (topology): out-of-range, degenerate or duplicate
// triangles, border edges (open_surface), non-manifold edges and inconsistent
// orientation throw, as does a Θ vertex that no tet uses (unmatched_vertex) and
// a tet index out of range (invalid_argument). Self-intersecting triangles are
// not refused: they are left out of the recovery and reported in `unrecovered`
// (intersecting_input) when missing; the rest is recovered. A shell (an
// edge-connected part of Θ) oriented inward as a whole, found exactly by the
// winding number of its triangles at a tet beside it, is reversed and listed
// in `reversed_faces`.
//
// Hull path: flat hull facets get temporary ghost apexes outside the hull so
// that Θ triangles lying on the hull are interior faces too; every tet using a
// ghost point is exterior and dropped. Regions (hull path) touching the hull
// boundary through a non-Θ face, and regions with no tet on the inner side of
// a Θ triangle, are exterior. Carved path: only the latter are dropped. A
// region that is both (Θ leaks through unrecovered triangles) is split tet by
// tet with the exact ray test of carve_by_centroid.
//
// Carved path: a missing triangle on the mesh boundary gets the paper's open
// cavity: the tets around its edges (then its vertices, then layers) are
// removed, the hole is capped with the triangle, the other missing Θ triangles
// the rim allows and the old boundary faces that still fit, and what is left
// is stitched with ear triangles (each addition checked exactly: oriented,
// edge-manifold, crossing neither the shell nor nearby boundary faces); the
// closed shell is then filled. Interior and interface triangles use closed
// cavities as in the hull path.
//
// Each cavity is filled by fill_cavity (LAST RESORT) with the cavity's vertices
// only; Θ triangles already inside it are constraints, and so are other
// missing Θ triangles spanned by its vertices and lying inside it.
RecoveryResult recover_boundary(PointsView points, TetsView tets,
                                const std::vector<Tri>& surface,
                                const std::vector<Index>& materials = {},
                                const RecoveryOptions& options = {});

// Delaunay tetrahedralization of `points` (delaunay.h) and recovery of
// `surface` in it, in one call: the same result as
// recover_boundary(points, delaunay(points, delaunay_options).tets, surface,
// {}, options), in less time. The triangulation is valid by construction and
// knows its adjacency, so the mesh check is not needed, and Θ triangles that
// are faces of it (faces of one valid mesh meet only where they share) are
// not tested for intersections with each other; the output is validated as
// always. Throws what delaunay() and recover_boundary() throw (a surface error
// first). Regions are numbered 1, 2, ... (no input materials).
RecoveryResult recover_delaunay(PointsView points, const std::vector<Tri>& surface,
                                const RecoveryOptions& options = {},
                                const DelaunayOptions& delaunay_options = {});

// The paper's preliminary carve (§3.2) made exact: keeps the tets inside Θ. The
// centroid itself is not representable, so each tet is classified from a
// representable point checked (exactly) to be strictly inside it, by the signed
// count of Θ triangles crossed by a ray to beyond the bounding box (exact
// segment/triangle tests; a ray touching an edge or vertex of Θ is replaced by
// another). Inside means a positive count, which handles nested shells and
// interface triangles given once. Returns the kept tets in input order.
std::vector<Tet> carve_by_centroid(PointsView points, TetsView tets,
                                   const std::vector<Tri>& surface);

}  // namespace lastresort
