// Capping an open cavity (§3.2): the cavity's faces on the mesh boundary are
// replaced by the missing Θ triangles the rim allows, the old boundary faces
// that still fit, and small stitch triangles over the remaining holes, so that
// the result is a closed, oriented, edge-manifold, self-intersection-free shell.
#pragma once

#include <map>
#include <set>
#include <vector>

#include "internal/carving.h"

namespace lastresort::internal {

// A closed surface under construction, with exact checks on every addition.
class ShellBuilder {
 public:
  explicit ShellBuilder(const WorkMesh& mesh) : mesh_(mesh) {}

  // Adds t (oriented outward) when it keeps the surface oriented and
  // edge-manifold and does not cross a face already there (exact); else false.
  bool try_add(const Tri& t, const FaceRef& outside, bool check_crossings = true);
  // Also refuses t when it meets one of `obstacles` (other than along shared vertices).
  bool try_add_avoiding(const Tri& t, const std::vector<Tri>& obstacles);
  // Closes every border loop with ear triangles (exact validity per ear, and
  // none may meet `obstacles`).
  bool stitch_holes(const std::vector<Tri>& obstacles);
  bool closed() const;

  const std::vector<Tri>& faces() const { return faces_; }
  const std::vector<FaceRef>& outside() const { return outside_; }

 private:
  bool crosses(const Tri& t, const Tri& s) const;
  bool usable(const Tri& t) const;
  void insert(const Tri& t, const FaceRef& outside);
  const WorkMesh& mesh_;
  std::vector<Tri> faces_;
  std::vector<FaceRef> outside_;
  std::set<Tri> keys_;                        // sorted triples
  std::map<std::pair<Index, Index>, int> half_edges_;  // directed edge → use count
  std::map<Edge, int> edges_;                 // undirected edge → use count
};

}  // namespace lastresort::internal
