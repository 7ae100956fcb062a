// The paper's open cavity (Algorithm 2, lines 8-16) for a Θ triangle on the
// boundary of a carved mesh.
#include <algorithm>

#include "internal/recovery_cap.h"
#include "internal/recovery_contacts.h"
#include "internal/recovery_faces.h"
#include "lastresort/intersections.h"
#include "lastresort/tet_mesh.h"

namespace lastresort::internal {

namespace {

Tri tet_face(const Tet& t, int i) {
  return {t[kTetFaces[i][0]], t[kTetFaces[i][1]], t[kTetFaces[i][2]]};
}

}  // namespace

void FaceRecoverer::enclose_open(CavityBuilder& builder, const Tri& tri, Cavity& cavity) {
  for (int round = 0; round < 64; ++round) {
    cavity = builder.extract_manifold();
    bool added = false;
    for (std::size_t i = 0; i < cavity.shell.size(); ++i) {
      const FaceRef& out = cavity.shell_outside[i];
      if (out.tet < 0) continue;
      const Tri& s = cavity.shell[i];
      if (triangle_contact(mesh_, tri, s) == Contact::crossing) {
        builder.add(out.tet);
        added = true;
      }
    }
    if (!added) return;
  }
}

FaceOutcome FaceRecoverer::recover_open(Index f) {
  const Tri tri = surface_[f];
  // Smallest first: the tets around the triangle's edges; then the paper's
  // cavity (the vertex stars); then layers.
  builder_.clear();
  for (int k = 0; k < 3; ++k) builder_.add_edge_ring(tri[k], tri[(k + 1) % 3]);
  CavityStatus last = CavityStatus::budget;
  for (int level = 0; level <= std::max(0, options_.max_growth) + 1; ++level) {
    if (level == 1)
      for (Index v : tri) builder_.add_vertex_star(v);
    else if (level > 1)
      builder_.grow_layer();
    if (builder_.members().empty()) continue;
    Cavity cavity;
    enclose_open(builder_, tri, cavity);
    // Non-manifold shell edges are fine here when the old boundary faces cause
    // them (a pinched carve): the new shell is checked face by face below.
    if (budget_.spent()) return FaceOutcome::stopped;

    // Mesh boundary faces near the cavity but outside it: a cap must not meet them.
    std::vector<Tri> obstacles;
    for (Index v : cavity.shell_vertices)
      for (Index t : mesh_.vertex_tets[v]) {
        if (builder_.contains(t)) continue;
        for (int i = 0; i < 4; ++i)
          if (mesh_.adjacent[t][i] < 0) obstacles.push_back(tet_face(mesh_.tets[t], i));
      }
    std::sort(obstacles.begin(), obstacles.end());
    obstacles.erase(std::unique(obstacles.begin(), obstacles.end()), obstacles.end());

    // Shell: the fixed faces, then the missing triangle, the other missing Θ
    // triangles the rim allows, the old boundary faces that still fit, stitches.
    // When the holes cannot be stitched, simpler caps are tried (without the
    // old boundary faces, then without the other Θ triangles).
    std::vector<Tri> open_faces;
    for (std::size_t i = 0; i < cavity.shell.size(); ++i)
      if (cavity.shell_outside[i].tet < 0) open_faces.push_back(cavity.shell[i]);
    if (open_faces.empty()) continue;  // closed: the closed path's business
    const std::vector<Index> extra = missing_spanned_by(cavity, f);
    auto build_shell = [&](bool with_extra, bool with_old, ShellBuilder& shell) {
      for (std::size_t i = 0; i < cavity.shell.size(); ++i)
        if (cavity.shell_outside[i].tet >= 0 &&
            !shell.try_add(cavity.shell[i], cavity.shell_outside[i], false))
          return false;
      // Θ triangles already on the open part stay.
      for (const Tri& o : open_faces)
        if (faces_.contains(o) && !shell.try_add(o, {})) return false;
      if (!shell.try_add_avoiding(tri, obstacles)) return false;
      if (with_extra)
        for (Index g : extra) shell.try_add_avoiding(surface_[g], obstacles);
      if (with_old)
        for (const Tri& o : open_faces) shell.try_add(o, {});
      return shell.stitch_holes(obstacles);
    };
    int fills = 0;
    for (int variant = 0; variant < 4 && fills < 2; ++variant) {
      ShellBuilder shell(mesh_);
      if (!build_shell(variant == 0 || variant == 2, variant <= 1, shell)) continue;
      ++fills;
      // Vertices of the removed tets that are not on the new shell must be used inside.
      std::vector<Index> on_shell;
      for (const Tri& t : shell.faces()) on_shell.insert(on_shell.end(), t.begin(), t.end());
      std::sort(on_shell.begin(), on_shell.end());
      on_shell.erase(std::unique(on_shell.begin(), on_shell.end()), on_shell.end());
      std::vector<Index> free_points;
      std::set_difference(cavity.vertices.begin(), cavity.vertices.end(), on_shell.begin(),
                          on_shell.end(), std::back_inserter(free_points));
      std::vector<Tri> constraints;
      for (const Tri& face : cavity.interior_faces) {
        const Index g = faces_.find(face);
        if (g >= 0) constraints.push_back(surface_[g]);
      }
      // An interior Θ face that became a shell face is no constraint.
      std::set<Tri> shell_keys;
      for (const Tri& t : shell.faces()) shell_keys.insert(sorted_face(t));
      constraints.erase(std::remove_if(constraints.begin(), constraints.end(),
                                       [&](const Tri& t) {
                                         return shell_keys.count(sorted_face(t)) > 0;
                                       }),
                        constraints.end());

      CavityResult r = fill(Cavity{cavity.tets, shell.faces(), shell.outside(), {}, {}, {}, {}, {}},
                            constraints, free_points);
      if (r.status == CavityStatus::optimal || r.status == CavityStatus::feasible) {
        Cavity capped = cavity;
        capped.shell = shell.faces();
        capped.shell_outside = shell.outside();
        if (commit(capped, r.tets)) return present_[f] ? FaceOutcome::recovered : FaceOutcome::budget;
      }
      last = r.status;
    }
  }
  return last == CavityStatus::infeasible ? FaceOutcome::infeasible : FaceOutcome::budget;
}

}  // namespace lastresort::internal
