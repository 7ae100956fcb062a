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
// Storage is struct-of-arrays over tet slots: 4 vertex ids and 4 neighbour
// codes (4 * neighbour + index of the shared face in the neighbour) per slot;
// slots freed by a cavity are reused. Marks use generation counters, so no
// per-insertion clearing, and all per-insertion buffers are reused.
#pragma once

#include <cstdint>
#include <vector>

#include "lastresort/types.h"

namespace lastresort::internal {

class DelaunayTriangulation {
 public:
  static constexpr Index kInfinite = -1;
  static constexpr Index kDead = -2;  // vertex ids of a free slot

  // coords: #V×3, vertices in insertion order; ids[v]: the distinct id used by
  // the symbolic perturbation and in the output (the input point index).
  // Vertices 0..3 must not be coplanar. The arrays must outlive the object.
  DelaunayTriangulation(const double* coords, const Index* ids, Index vertex_count,
                        bool use_filters);

  // Inserts every vertex (0..3 form the first tet, the others in order).
  void build();

  // The finite tets, vertices given by their ids, positively oriented.
  std::vector<Tet> finite_tets() const;

  Index slot_count() const { return static_cast<Index>(verts_.size() / 4); }

 private:
  struct BoundaryFace {
    Index v[4];          // vertices of the new tet
    std::uint32_t outer;  // code of the face of the tet outside the cavity
    int face;            // local index of that face in the new tet
  };

  // Open-addressing table matching the faces through the new vertex by their
  // other two vertices (each such edge is shared by exactly two new tets).
  class EdgeTable {
   public:
    static constexpr std::uint32_t kNone = 0xffffffffu;
    void begin(std::size_t inserts);
    // Stores (key, code) and returns kNone, or returns the code stored with key.
    std::uint32_t match(std::uint64_t key, std::uint32_t code);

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
  bool in_conflict(Index t, const double* p, Index id_p);
  template <bool Filtered>
  bool finite_in_conflict(Index t, const double* p, Index id_p);
  template <bool Filtered>
  void insert(Index v);
  void make_first_tet();
  Index new_slot();

  const double* point(Index v) const { return coords_ + 3 * static_cast<std::int64_t>(v); }
  bool is_ghost(Index t) const {
    const Index* v = &verts_[4 * static_cast<std::size_t>(t)];
    return (v[0] | v[1] | v[2] | v[3]) < 0;
  }
  int infinite_position(Index t) const;

  const double* coords_;
  const Index* ids_;
  Index vertex_count_;
  bool use_filters_;

  std::vector<Index> verts_;
  std::vector<std::uint32_t> nbrs_;
  std::vector<std::uint32_t> mark_;
  std::vector<Index> free_;
  std::uint32_t generation_ = 0;
  Index hint_ = 0;
  std::uint32_t walk_rng_ = 12345u;

  std::vector<Index> cavity_;
  std::vector<BoundaryFace> boundary_;
  std::vector<Index> slots_;
  EdgeTable edges_;
};

}  // namespace lastresort::internal
