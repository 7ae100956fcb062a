// The live tets around each vertex of a mesh under modification, in one pool
// instead of one heap block per vertex (a million vertices cost a million
// allocations to build and to free). Each star is a run of the pool with some
// room to grow; a star that outgrows its run moves to a larger one taken from
// the pool's newest block. Blocks never move, so a star stays where it is
// while others grow; the runs a star leaves are not reused (growth doubles, so
// they cost at most as much as the stars themselves).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "lastresort/types.h"

namespace lastresort::internal {

class StarLists {
 public:
  // The tets of one star, in no particular order.
  struct Span {
    const Index* first;
    const Index* last;
    const Index* begin() const { return first; }
    const Index* end() const { return last; }
    std::size_t size() const { return static_cast<std::size_t>(last - first); }
    bool empty() const { return first == last; }
  };

  StarLists() = default;
  // The stars of `tets` over vertices [0, vertex_count), each tet listed in
  // the star of each of its vertices, in tet order.
  StarLists(TetsView tets, std::size_t vertex_count);
  // Copies hold the same stars, packed into one block.
  StarLists(const StarLists& other);
  StarLists& operator=(const StarLists& other);
  StarLists(StarLists&&) = default;
  StarLists& operator=(StarLists&&) = default;

  std::size_t size() const { return stars_.size(); }  // vertices
  Span operator[](Index v) const {
    const Star& s = stars_[static_cast<std::size_t>(v)];
    return {s.data, s.data + s.size};
  }

  void add(Index v, Index tet);
  // Removes `tet` from v's star (it must be there); the last entry takes its place.
  void remove(Index v, Index tet);
  void add_vertex() { stars_.push_back({}); }
  void remove_last_vertex() { stars_.pop_back(); }  // its star must be empty
  void clear();  // frees everything

 private:
  struct Star {
    Index* data = nullptr;
    std::uint32_t size = 0, capacity = 0;
  };
  Index* take(std::size_t count);  // room for `count` entries from the newest block
  // One block for stars of these sizes, each with room to grow; sizes kept.
  void lay_out(std::size_t total_room);

  std::vector<Star> stars_;
  std::vector<std::unique_ptr<Index[]>> blocks_;
  std::size_t block_used_ = 0, block_size_ = 0;  // of the newest block
  std::size_t growth_block_ = 1024;              // least size of a block for moved stars
};

}  // namespace lastresort::internal
