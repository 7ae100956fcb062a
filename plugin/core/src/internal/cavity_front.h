// The advancing front of the cavity search: the active faces (oriented
// triangles whose positive side is still unfilled), the valid candidate apices
// of each, and an undo stack so the search can backtrack.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "internal/cavity_geometry.h"
#include "internal/cavity_input.h"
#include "internal/flat_key_map.h"

namespace lastresort::internal {

struct Candidate {
  Index apex;
  bool alive;        // false while a placed tet conflicts with it
  int killed_level;  // the placement that killed it, when not alive
  double quality;    // of the tet (face, apex)
};

struct FrontFace {
  std::array<Index, 3> v;  // unfilled region on the positive side
  std::uint64_t key;       // oriented key (rotation with the smallest id first)
  Box box;
  Box reach;  // contains every candidate tet: placements outside it kill none
  const std::int8_t* side;  // orient3d of (v, p) for every cavity point p
  bool active;
  bool two_sided;     // an initial constraint side whose reverse is also a front face
  int created_level;  // the placement (1-based) that created it; 0 for the initial front
  // Whether `candidates` (and the fields about it below) are built, and at
  // which placement. The initial front's faces, and those made by placements
  // while the front builds lazily (set_lazy_new_faces), are built only when
  // the search needs their exact candidates (see Front::start), and such a
  // build is undone with its placement; other faces are built at once.
  bool built;
  int built_level;
  // Until built: every apex strictly on the positive side whose tet has
  // quality above the bound when the face was made, best first; the
  // candidates are those of these that no front face blocks and no point
  // spoils, so the count is an upper bound on theirs.
  std::vector<Candidate> usable;
  // Why apices were excluded at the build: levels of the faces that blocked them
  // (a conflict with a face persists while the tet that created it stays), or
  // every level up to built_level when the reason depends on the whole front.
  std::vector<int> blockers;
  bool blocked_by_all;
  // Every apex forming a valid tet with this face when it was built, best
  // quality first (ties by apex id); entries die as tets are placed.
  std::vector<Candidate> candidates;
};

struct PlacedTet {
  Tet tet;  // positively oriented: the face's vertices, then the apex
  double quality;
};

class Front {
 public:
  Front(const CavityProblem& problem, CavityGeometry& geometry);
  // Empties the front for the problem's new contents (the same CavityProblem
  // object, refilled; the geometry reset first), keeping its memory.
  void reset();

  // Builds the initial front: each face's usable apices above `bound`, and the
  // candidates of the constraint sides (the likeliest to have none); the other
  // faces are built by build() when the search asks. A cavity of 150 faces
  // spent most of its first fill building candidate lists of faces that a
  // neighbour's tet closed before they were ever expanded. False when some
  // face has none (then no fill exists), its slot in `failed`.
  bool start(double bound, int* failed);
  // Builds the candidates of an initial face not built yet, against the front
  // as it is now: undone with the last placement (none: for good). Whether it
  // has a candidate above `bound`.
  bool build(int slot, double bound);
  // Builds every face of the initial front still unbuilt (with no tet placed),
  // fewest usable apices first; false at the first without a candidate above
  // `bound`, its slot in `failed`.
  bool build_all(double bound, int* failed);

  // Places the tet (face, apex): retires each of its faces whose reverse is
  // active and activates the others. Only the face set and hash change here;
  // call refresh() before using candidates. Undo with undo().
  void place(int face, Index apex, double quality);
  // Brings candidates up to date after place(): kills those that conflict with
  // the new tet and builds those of the new faces. False when the new front is
  // dead (a face has no candidate above `bound`); undo() still applies.
  // `failed` receives the slot of the face found without candidates.
  bool refresh(double bound, int* failed);
  void undo();
  // Whether refresh() leaves the new faces unbuilt (their usable apices only).
  void set_lazy_new_faces(bool lazy) { lazy_new_faces_ = lazy; }

  // The active faces in slot order with their boxes, packed: scans of the
  // front read these instead of every slot (most slots of a deep search are
  // retired, and a slot is several cache lines).
  struct ActiveFace {
    Box box;
    int slot;
  };
  const std::vector<ActiveFace>& active_faces() const { return active_list_; }

  int face_slots() const { return face_count_; }
  const FrontFace& face(int slot) const { return faces_[slot]; }
  int active_count() const { return static_cast<int>(active_.size()); }
  const std::vector<PlacedTet>& placed() const { return placed_; }
  // Tets placed that use vertex v (0 for a free point still to be reached).
  int uses(Index v) const { return uses_[v]; }
  // Zobrist hash of the active face set and an independent check word.
  std::uint64_t hash() const { return hash_; }
  std::uint64_t check() const { return check_; }

 private:
  struct Level {
    int first_new_face;
    std::size_t first_lazy_build;  // in lazy_builds_
    std::array<int, 4> retired;
    int retired_count;
    std::size_t first_kill;
    std::uint64_t hash, check;
  };

  int add_face(const std::array<Index, 3>& v, int level);
  void toggle_hash(std::uint64_t key);
  void build_candidates(int slot, double bound);
  // Every apex strictly on f's positive side whose tet has quality above `bound`, best first.
  void fill_usable(FrontFace& f, double bound);
  bool has_candidate_above(const FrontFace& f, double bound) const;
  // The tet on `tet` (base face first) may not be placed next to the new faces.
  bool conflicts_with_new_faces(TetProbe& probe, const Level& level);
  enum class Block { none, by_face, by_front };
  Block tet_conflicts_with_face(TetProbe& probe, const FrontFace& h);

  const CavityProblem& problem_;
  CavityGeometry& geometry_;
  std::vector<FrontFace> faces_;  // slots [0, face_count_) in use; the rest keep their memory
  int face_count_ = 0;
  // Oriented key (never 0) → slot: erasing and clearing allocate nothing, so a
  // search allocates nothing per placement and the next reuses the table.
  FlatKeyMap<int> active_{6};
  std::vector<ActiveFace> active_list_;
  // A face ahead of the face whose candidates are being built, with what its
  // plane says of that face's vertices: then one sign per apex tells whether
  // the face can block the apex's tet at all (see build_candidates).
  struct AheadFace {
    Box box;
    int slot;
    const std::int8_t* side;  // the ahead face's sides() row
    bool base_above, base_below;  // a base vertex strictly on the positive / negative side
    bool base_coplanar_edge;      // exactly two base vertices in its plane, the third off it
    Index lone;                   // its only vertex not on the base, or -1 (none or several)
  };
  std::vector<AheadFace> ahead_scratch_;
  void deactivate(int slot);
  void reactivate(int slot);
  std::vector<Level> levels_;
  std::vector<PlacedTet> placed_;
  std::vector<std::pair<int, int>> kills_;  // (slot, candidate index), undone per level
  std::vector<int> lazy_builds_;            // slots built by build(), undone per level
  std::vector<int> uses_;
  std::uint64_t hash_ = 0, check_ = 0;
  bool lazy_new_faces_ = false;
};

// Oriented face key: the rotation with the smallest id first, 21 bits per id.
std::uint64_t oriented_key(Index a, Index b, Index c);

}  // namespace lastresort::internal
