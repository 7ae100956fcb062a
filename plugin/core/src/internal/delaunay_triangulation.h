// Incremental 3D Delaunay triangulation (Bowyer-Watson cavity insertion).
//
// The convex hull is closed by an infinite vertex: every hull face (a,b,c),
// oriented outward, carries a "ghost" tet (a,b,c,kInfinite), so every tet has
// four neighbours. A ghost is positive in the sense that replacing the
// infinite vertex by a point beyond its hull face gives a positive tet.
//
// Conflicts: a finite tet conflicts with p when p is inside its circumsphere
// (insphere_sos, perturbed by the vertex ids); a ghost conflicts with p when p
// is strictly beyond its hull face, or on the face's plane and in conflict
// with the finite tet behind the face (this is the same symbolic perturbation
// restricted to the hull plane, so points on hull faces/edges are inserted
// consistently). The conflict region is star-shaped from p, and each of its
// boundary faces (t, i) gives the new tet "t with vertex i replaced by p",
// which keeps t's orientation.
//
// Storage: one 32-byte cell per tet slot (4 vertex ids and 4 neighbour codes,
// 4 * neighbour + index of the shared face in the neighbour); slots freed by a
// cavity are reused. Cavity marks are bytes reset right after each insertion
// (only the cells touched), and every per-insertion buffer is reused, so an
// insertion allocates nothing. The faces of the new tets through p are matched
// by their directed edges in a small matrix over the boundary vertices (a hash
// table for very large cavities). Point location is a visibility walk from the
// last new tet. The hot paths avoid data-dependent branches where the outcome
// is random (which face, new or old vertex), since mispredictions cost more
// than the extra stores.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "internal/page_allocator.h"
#include "lastresort/types.h"

namespace lastresort::internal {

class DelaunayTriangulation {
 public:
  static constexpr Index kInfinite = -1;
  static constexpr Index kDead = -2;  // vertex ids of a free slot

  // Vertex v is points[order[v]]; order[v] is also its id in the symbolic
  // perturbation and in the output. Vertices 0..3 must not be coplanar.
  DelaunayTriangulation(PointsView points, const std::vector<Index>& order, bool use_filters);

  // Inserts every vertex (0..3 form the first tet, the others in order).
  void build();

  // The finite tets, vertices given by their ids, positively oriented. With
  // `adjacency`, also each tet's neighbours: entry i is the finite tet across
  // the face opposite vertex i, or -1 on the convex hull.
  std::vector<Tet> finite_tets(std::vector<std::array<Index, 4>>* adjacency = nullptr) const;

  Index slot_count() const { return static_cast<Index>(cells_.size()); }

 private:
  // One tet slot: vertices and neighbour codes (4 * neighbour + index of the
  // shared face in the neighbour), in one half cache line.
  struct Cell {
    Index v[4];
    std::uint32_t n[4];
  };
  enum Mark : std::uint8_t { kUntested = 0, kInCavity = 1, kOutside = 2 };

  struct BoundaryFace {
    Index v[4];           // vertices of the new tet (v[face] is the new point)
    std::uint32_t outer;  // code of the face of the tet outside the cavity
    int face;             // local index of that face in the new tet
    Index local[4];       // boundary-vertex numbers of v (scratch for linking)
  };

  // Fallback for very large cavities: open-addressing table matching the
  // faces through the new vertex by their directed edge.
  class EdgeTable {
   public:
    static constexpr std::uint32_t kNone = 0xffffffffu;
    void begin(std::size_t inserts);
    void put(std::uint64_t key, std::uint32_t code);
    std::uint32_t get(std::uint64_t key) const;

   private:
    struct Entry {
      std::uint64_t key;
      std::uint32_t code;
      std::uint32_t stamp;
    };
    std::vector<Entry> entries_;
    std::uint32_t stamp_ = 0;
    int shift_ = 64;
    std::size_t mask_ = 0;
  };

  template <bool Filtered>
  void build_impl();
  template <bool Filtered>
  Index locate(const double* p);
  Index locate_brute_force(const double* p);
  template <bool Filtered>
  __attribute__((always_inline)) bool in_conflict(Index t, const double* p, Index id_p) const;
  template <bool Filtered>
  __attribute__((noinline)) bool ghost_in_conflict(Index t, const double* p, Index id_p) const;
  template <bool Filtered>
  __attribute__((always_inline)) bool finite_in_conflict(Index t, const double* p,
                                                        Index id_p) const;
  // The exact (perturbed) insphere test, out of line: rarely needed.
  __attribute__((noinline)) bool exact_in_conflict(Index t, const double* p, Index id_p) const;
  template <bool Filtered>
  void insert(Index v);
  void link_new_cells();
  void make_first_tet();
  Index new_slot();

  const double* point(Index v) const { return vertices_[v].p; }
  static bool is_ghost(const Cell& c) { return (c.v[0] | c.v[1] | c.v[2] | c.v[3]) < 0; }
  static int infinite_position(const Cell& c) {
    return c.v[0] == kInfinite ? 0 : c.v[1] == kInfinite ? 1 : c.v[2] == kInfinite ? 2 : 3;
  }
  std::uint32_t& neighbour_slot(std::uint32_t code) { return cells_[code >> 2].n[code & 3]; }

  // Coordinates in insertion order (so the walk and the cavity search touch
  // memory in curve order), with the id and the scratch number used when
  // linking new tets in the same cache line.
  struct Vertex {
    double p[3];
    Index id;
    Index local;  // -1 except while linking new tets
  };
  PageVector<Vertex> vertices_;
  bool use_filters_;

  // Own mappings (page_allocator.h): the triangulation is the largest array
  // of its call, freed before the next phase.
  PageVector<Cell> cells_;
  PageVector<std::uint8_t> mark_;  // reset after each insertion
  std::vector<Index> free_;
  Index hint_ = 0;
  std::uint32_t walk_rng_ = 12345u;

  // Per-insertion buffers, reused.
  std::vector<Index> cavity_;
  std::vector<std::uint8_t> cavity_entry_;  // face of cavity_[k] the search came through
  std::vector<std::uint32_t> boundary_codes_;  // 4 * cavity tet + face
  std::vector<BoundaryFace> boundary_;  // the first boundary_count_ are in use
  std::size_t boundary_count_ = 0;
  std::vector<Index> slots_;
  // Linking the new tets: boundary vertices get small local numbers (the
  // infinite vertex is 0) and directed edges index a local square matrix.
  std::vector<Index> numbered_;
  std::vector<std::uint32_t> edge_matrix_;
  EdgeTable edges_;
};

}  // namespace lastresort::internal
