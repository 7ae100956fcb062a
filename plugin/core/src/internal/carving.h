// Shared machinery of boundary recovery and quality improvement: a mutable tet
// mesh with local updates (free list, face adjacency, vertex→tet incidence), the
// extraction of a cavity's shell, and the insertion of a cavity fill.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "internal/flat_key_map.h"
#include "internal/star_lists.h"
#include "lastresort/types.h"

namespace lastresort::internal {

inline bool tet_has(const Tet& t, Index v) {
  return t[0] == v || t[1] == v || t[2] == v || t[3] == v;
}

struct FaceRef {
  Index tet = -1;
  int local = -1;
};

// Slots reserved for a WorkMesh made from `tets` tets: room for the hull's
// ghost tets and for refills larger than their cavities, so the arrays rarely
// reallocate (each reallocation briefly holds the old and the doubled array).
inline std::size_t work_mesh_capacity(std::size_t tets) { return tets + tets / 16 + 1024; }

// Hands memory freed by large phases back to the system where the allocator
// keeps it (glibc keeps freed blocks below its mmap threshold, up to 32 MB,
// in the heap), so that the next phase's allocations do not raise the peak.
void return_free_memory();

// A tet mesh under local modification. Removed tets are kept in the array as
// dead slots (vertex 0 == -1) and reused through a free list, so tet ids stay
// stable and every update is local.
class WorkMesh {
 public:
  // `adjacency` as require_conforming_mesh returns it (the mesh already validated).
  WorkMesh(PointsView points, TetsView tets, const std::vector<Index>& labels,
           std::vector<std::array<Index, 4>> adjacency);

  std::vector<Point> points;                  // input points, then any appended (ghost/Steiner)
  std::vector<Tet> tets;                      // positively oriented; dead slots have [0] == -1
  std::vector<std::array<Index, 4>> adjacent;  // across the face opposite local vertex i, -1 none
  // Per tet slot: input material, or -1 for new tets; empty while every label
  // is -1 (a mesh without materials: 4 bytes a slot saved). Read with label().
  std::vector<Index> labels;
  Index label(Index t) const { return labels.empty() ? -1 : labels[static_cast<std::size_t>(t)]; }
  StarLists vertex_tets;                      // live tets incident to each point

  PointsView view() const { return lastresort::view(points); }
  bool alive(Index t) const { return tets[t][0] >= 0; }
  Index live_count() const { return live_; }
  const double* point(Index v) const { return points[v].data(); }

  Index add_point(const Point& p);
  // A live tet with the face {a,b,c} (any orientation), or {-1,-1}.
  FaceRef find_face(Index a, Index b, Index c) const;
  // The live slots in slot order (the deterministic output order), and their tets.
  std::vector<Index> live_slots() const;
  std::vector<Tet> live_tets(std::vector<Index>* slot_ids = nullptr) const;

  // Frees the adjacency and the vertex stars once only the tets, labels and
  // points are still read (the output stage); nothing may modify the mesh after.
  void release_topology();

  // Low-level: used by replace_cavity.
  Index add_tet(const Tet& t, Index label);
  void remove_tet(Index t);

 private:
  std::vector<Index> free_;
  Index live_ = 0;
};

// The cavity made of a set of live tets.
struct Cavity {
  std::vector<Index> tets;            // sorted ascending
  std::vector<Tri> shell;             // boundary faces, oriented outward from the cavity
  std::vector<FaceRef> shell_outside;  // the tet face across each shell face ({-1,-1}: mesh boundary)
  std::vector<Tri> interior_faces;    // faces shared by two cavity tets, each once
  std::vector<Index> vertices;        // sorted
  std::vector<Index> shell_vertices;  // sorted
  std::vector<Index> free_points;     // vertices not on the shell, sorted
  std::vector<Edge> nonmanifold_edges;  // shell edges in more than two shell faces
  // Set by CavityBuilder::extract when no shell edge is in more than two shell
  // faces: the boundary of tets of a valid mesh is then closed, edge-manifold
  // and consistently oriented, and no triangle repeats (fill_mesh_cavity).
  bool closed_manifold = false;
};

// Scratch marks reused across cavities so that extraction is O(cavity size).
class CavityBuilder {
 public:
  explicit CavityBuilder(const WorkMesh& mesh) : mesh_(&mesh) {}

  void clear();
  // Only tets with this label are taken (improvement keeps each cavity inside
  // one material); `any` (the default) takes every tet.
  static constexpr Index kAnyLabel = -2;
  void restrict_to_label(Index label) { label_ = label; }
  bool contains(Index t) const;
  void add(Index t);                       // a live tet, ignored if already in
  void add_vertex_star(Index v);           // every live tet incident to v
  void add_edge_ring(Index a, Index b);    // every live tet with the edge ab
  // One layer: every live tet across a shell face of the current set.
  void grow_layer();
  const std::vector<Index>& members() const { return members_; }
  // Builds the shell and the other cavity sets from the current members.
  Cavity extract() const;
  // Adds the rings of non-manifold shell edges until the shell is edge-manifold
  // (at most `rounds` times); returns the final cavity.
  Cavity extract_manifold(int rounds = 16);

 private:
  static std::uint64_t member_key(Index t) { return static_cast<std::uint64_t>(t) + 1; }  // nonzero
  const WorkMesh* mesh_;
  std::vector<Index> members_;
  // The members again, for membership tests: a table the cavity's size. (A
  // mark per mesh slot cost each builder 4 bytes per tet, with slack: a fifth
  // of the peak memory of a large recovery, which keeps four builders.)
  FlatKeyMap<char> member_set_{6};
  Index label_ = kAnyLabel;
};

// Replaces the cavity's tets by `fill` (which must have every shell face as a
// face, with the same orientation, and be conforming inside). Links adjacency
// locally. Returns false, leaving the mesh unchanged, when `fill` does not match
// the shell (a safety net: the caller's fill is trusted to be valid otherwise).
// New tets take `label`. The ids of the new tets are written to `new_tets`.
bool replace_cavity(WorkMesh& mesh, const Cavity& cavity, TetsView fill,
                    Index label, std::vector<Index>* new_tets = nullptr);

}  // namespace lastresort::internal
