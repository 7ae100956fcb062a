// Recovery of one missing Θ triangle as a constrained face of a closed cavity
// (the cavity step of Algorithm 2 for faces strictly inside the mesh).
#pragma once

#include <chrono>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "internal/batches.h"
#include "internal/carving.h"
#include "internal/face_index.h"
#include "internal/recovery_contacts.h"
#include "lastresort/boundary_recovery.h"
#include "lastresort/cavity_search.h"

namespace lastresort::internal {

// `deferred`: the closed cavities of the levels allowed so far failed; larger
// ones remain (FaceRecoverer::set_levels).
enum class FaceOutcome { recovered, infeasible, budget, stopped, deferred };

struct RecoveryBudget {
  std::int64_t total_nodes = 0;  // <= 0 unlimited
  double seconds = 0;            // <= 0 unlimited
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::int64_t nodes_used = 0;
  Index cavities = 0;
  Index flips = 0;
  bool exhausted = false;
  bool spent();  // sets `exhausted` when a whole-run budget is used up
};

// Scratch of one planning thread.
struct PlanScratch {
  explicit PlanScratch(const WorkMesh& mesh) : builder(mesh), part(mesh) {}
  CavityBuilder builder;
  CavityBuilder part;  // the walled-off part of a cavity (seed_side)
  PlaneSides sides;  // of the seed search
  std::vector<Index> flood;  // the part's tets, in seed_side
};

// What the closed cavities around one missing triangle gave, found on the mesh
// as it was (planning only reads the mesh, so faces plan in parallel).
struct FacePlan {
  Index face = -1;
  bool found = false;      // `cavity` and `fill` are ready to insert
  bool have_cavity = false;  // some closed cavity was searched (the last is `cavity`)
  bool stopped = false;    // a whole-run budget ended
  bool final = true;       // no larger closed cavity is left to try
  CavityStatus last = CavityStatus::budget;
  Cavity cavity;
  std::vector<Tet> fill;
  std::int64_t nodes = 0;
  Index cavities = 0;
  std::uint64_t epoch = 0;  // the mesh's commit count when planned
  bool remembered = false;  // a stored failure, reused: nothing was searched
  bool flip = false;        // `fill` is a 2-3 or 3-2 flip of `cavity`, found without a search
};

class FaceRecoverer {
 public:
  FaceRecoverer(WorkMesh& mesh, const std::vector<Tri>& surface, const FaceIndex& faces,
                std::vector<char>& present, const std::vector<char>& excluded,
                const RecoveryOptions& options, RecoveryBudget& budget);

  // Tries cavities of growing size around each Θ triangle of `batch` (faces in
  // queue order); on success the mesh has it (and possibly other Θ triangles)
  // as faces and `present` is updated. Planned on up to `threads`
  // threads against the mesh as it is, then inserted one by one in order. A
  // plan whose tets (or the tets across its shell) an earlier insertion of the
  // batch replaced is not used: its face is returned in `conflicted` for a
  // later batch. The result depends on the batch, never on the thread count.
  std::vector<FaceOutcome> recover_batch(const std::vector<Index>& batch, int threads,
                                         std::vector<Index>& conflicted);

  Index steiner_points() const { return steiner_; }
  // Carved path: a triangle on the mesh boundary is recovered by an open cavity
  // capped with Θ triangles and stitch faces (recovery_open.cpp).
  void enable_open_cavities(bool on) { open_cavities_ = on; }
  // Nodes each cavity search may use (<= 0: unlimited); the run raises it pass by pass.
  void set_cavity_node_budget(std::int64_t nodes) { options_.cavity_node_budget = nodes; }
  // Layers beyond the paper's cavity; the run raises it pass by pass too.
  void set_max_growth(int layers) { options_.max_growth = layers; }
  // Cavity levels searched (0: the crossed tets, 1-2: layers, 3: the vertex
  // stars, then growth): smaller levels are only built. A face whose levels up
  // to `last` fail comes back `deferred`, without fallbacks.
  void set_levels(int first, int last) { first_level_ = first, last_level_ = last; }
  static constexpr int kStarLevel = 3;
  // Growth by the tet across a face proven dead, per level, before the next.
  static constexpr int kTargetedSteps = 4;

 private:
  // Searches with at least this many nodes spend half on restarts (search);
  // recovery gives them only after a pass at 5,000 nodes and full growth.
  static constexpr std::int64_t kRestartBudget = 50000;
  static constexpr int kRestarts = 4;
  // Adds the tets across shell faces that the triangle crosses until it lies in
  // the closed cavity; returns false when it would have to leave the mesh.
  bool enclose(CavityBuilder& builder, const Tri& tri, Cavity& cavity) const;
  // Grows the builder on the side of each dead face (fill_cavity's
  // dead_faces): a dead shell face by the tet across it; a dead constraint side
  // by the tets across every shell face with a vertex strictly behind it
  // (exact orientation). False when there is none to add.
  bool grow_across(CavityBuilder& builder, const Cavity& cavity,
                   const std::vector<Tri>& dead_faces) const;
  // Like enclose, but crossing the mesh boundary is allowed (the open cavity case).
  void enclose_open(CavityBuilder& builder, const Tri& tri, Cavity& cavity);
  FacePlan plan(Index f, PlanScratch& scratch) const;
  // Level 0 without the search: when the tets the triangle crosses are the two
  // of a 2-3 flip or the three of a 3-2 flip that creates it, the flip is that
  // cavity's only fill with the triangle as a face (flips.h).
  bool plan_flip(Index f, CavityBuilder& builder, FacePlan& p) const;
  FaceOutcome apply(FacePlan& plan);
  bool over_budget() const;  // spent() without marking: safe while planning
  CavityOptions fill_options() const;
  FaceOutcome recover_open(Index f);
  std::vector<Tri> constraints_for(const Cavity& cavity, Index f, bool with_extra_missing) const;
  // The part of `cavity` that the tets `seeds` (those the triangle `tri`
  // meets) reach without crossing a Θ triangle inside it (walled_part), as a
  // closed cavity in `part`; false when that is the whole cavity.
  bool seed_side(const Cavity& cavity, const Tri& tri, const Index* seeds, std::size_t seed_count,
                 PlanScratch& scratch, Cavity& part) const;
  bool vertex_in(const Cavity& cavity, Index v) const;
  // Missing Θ triangles other than f (and not excluded) with every vertex in the
  // cavity, ascending.
  std::vector<Index> missing_spanned_by(const Cavity& cavity, Index f) const;
  // The search alone, on the mesh as it is (counts nothing).
  CavityResult search(const Cavity& cavity, const std::vector<Tri>& constraints,
                      const std::vector<Index>& free_points) const;
  // search, counted in the run budget.
  CavityResult fill(const Cavity& cavity, const std::vector<Tri>& constraints,
                    const std::vector<Index>& free_points);
  bool commit(const Cavity& cavity, TetsView fill_tets);

  WorkMesh& mesh_;
  const std::vector<Tri>& surface_;
  const FaceIndex& faces_;
  std::vector<char>& present_;
  const std::vector<char>& excluded_;
  RecoveryOptions options_;
  RecoveryBudget& budget_;
  CavityBuilder builder_;
  std::vector<PlanScratch> worker_scratch_;  // one per planning thread
  // A plan is stale when a tet it read was replaced after it was made (every
  // tet a plan read is in its last, largest, cavity or across its shell).
  ReplacementClock clock_;
  // The last failed plan of each face with the limits it ran under: planning
  // again on the same tets with the same limits gives the same failure, and
  // faces waiting for a hard neighbour are retried every pass.
  struct FailedPlan {
    FacePlan plan;
    std::int64_t node_budget;
    int growth, first_level, last_level;
  };
  // By face and phase (2f, 2f + 1), for the faces that failed only; looked up,
  // never iterated.
  std::unordered_map<std::size_t, FailedPlan> failed_;
  bool remember_failures_ = true;   // off under a time budget (answers depend on the clock)
  int first_level_ = 0, last_level_ = 1 << 20;
  // Θ triangles incident to each point (CSR), for the extra missing faces a cavity may take.
  std::vector<Index> vt_offsets_, vt_faces_;
  Index steiner_ = 0;
  bool open_cavities_ = false;
};

}  // namespace lastresort::internal
