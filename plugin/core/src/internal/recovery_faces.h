// Recovery of one missing Θ triangle as a constrained face of a closed cavity
// (the cavity step of Algorithm 2 for faces strictly inside the mesh).
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "internal/carving.h"
#include "internal/recovery_contacts.h"
#include "lastresort/boundary_recovery.h"
#include "lastresort/cavity_search.h"

namespace lastresort::internal {

enum class FaceOutcome { recovered, infeasible, budget, stopped };

struct RecoveryBudget {
  std::int64_t total_nodes = 0;  // <= 0 unlimited
  double seconds = 0;            // <= 0 unlimited
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::int64_t nodes_used = 0;
  Index cavities = 0;
  bool exhausted = false;
  bool spent();  // sets `exhausted` when a whole-run budget is used up
};

class FaceRecoverer {
 public:
  FaceRecoverer(WorkMesh& mesh, const std::vector<Tri>& surface, const FaceIndex& faces,
                std::vector<char>& present, const std::vector<char>& excluded,
                const RecoveryOptions& options, RecoveryBudget& budget);

  // Tries cavities of growing size around Θ triangle f; on success the mesh has
  // f (and possibly other Θ triangles) as faces and `present` is updated.
  FaceOutcome recover(Index f);

  Index steiner_points() const { return steiner_; }
  // Carved path: a triangle on the mesh boundary is recovered by an open cavity
  // capped with Θ triangles and stitch faces (recovery_open.cpp).
  void enable_open_cavities(bool on) { open_cavities_ = on; }
  // Nodes each cavity search may use (<= 0: unlimited); the run raises it pass by pass.
  void set_cavity_node_budget(std::int64_t nodes) { options_.cavity_node_budget = nodes; }
  // Layers beyond the paper's cavity; the run raises it pass by pass too.
  void set_max_growth(int layers) { options_.max_growth = layers; }

 private:
  // Adds the tets across shell faces that the triangle crosses until it lies in
  // the closed cavity; returns false when it would have to leave the mesh.
  bool enclose(CavityBuilder& builder, const Tri& tri, Cavity& cavity);
  // Like enclose, but crossing the mesh boundary is allowed (the open cavity case).
  void enclose_open(CavityBuilder& builder, const Tri& tri, Cavity& cavity);
  FaceOutcome recover_open(Index f);
  std::vector<Tri> constraints_for(const Cavity& cavity, Index f, bool with_extra_missing) const;
  bool vertex_in(const Cavity& cavity, Index v) const;
  CavityResult fill(const Cavity& cavity, const std::vector<Tri>& constraints,
                    const std::vector<Index>& free_points);
  bool commit(const Cavity& cavity, const std::vector<Tet>& fill_tets);

  WorkMesh& mesh_;
  const std::vector<Tri>& surface_;
  const FaceIndex& faces_;
  std::vector<char>& present_;
  const std::vector<char>& excluded_;
  RecoveryOptions options_;
  RecoveryBudget& budget_;
  CavityBuilder builder_;
  PlaneSides plane_sides_;  // scratch of the seed search
  // Θ triangles incident to each point (CSR), for the extra missing faces a cavity may take.
  std::vector<Index> vt_offsets_, vt_faces_;
  Index steiner_ = 0;
  bool open_cavities_ = false;
};

}  // namespace lastresort::internal
