#include "internal/star_lists.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "internal/huge_pages.h"
#include "internal/release.h"
#include "lastresort/errors.h"

namespace lastresort::internal {
namespace {

// Room each star gets beyond its initial size: refills change stars by a few
// tets, so most never move.
std::uint32_t room_for(std::uint32_t size) { return size + size / 8 + 2; }

// Blocks for stars that move: a sixteenth of the initial layout, within these
// bounds (a fixed 256 KB was a tenth of a 5k-triangle recovery's memory).
constexpr std::size_t kMinGrowthBlock = std::size_t{1} << 10;
constexpr std::size_t kMaxGrowthBlock = std::size_t{1} << 16;

}  // namespace

StarLists::StarLists(TetsView tets, std::size_t vertex_count) {
  reserve_huge(stars_, vertex_count);
  stars_.resize(vertex_count);
  for (const Tet& t : tets)
    for (Index v : t) ++stars_[static_cast<std::size_t>(v)].size;
  std::size_t total = 0;
  for (const Star& s : stars_) total += room_for(s.size);
  lay_out(total);
  for (Star& s : stars_) s.size = 0;
  for (Index t = 0; t < static_cast<Index>(tets.size()); ++t)
    for (Index v : tets[t]) {
      Star& s = stars_[static_cast<std::size_t>(v)];
      s.data[s.size++] = t;
    }
}

StarLists::StarLists(const StarLists& other) : stars_(other.stars_) {
  std::size_t total = 0;
  for (const Star& s : stars_) total += room_for(s.size);
  lay_out(total);
  for (std::size_t v = 0; v < stars_.size(); ++v)
    if (stars_[v].size > 0)
      std::memcpy(stars_[v].data, other.stars_[v].data, sizeof(Index) * stars_[v].size);
}

StarLists& StarLists::operator=(const StarLists& other) {
  if (this != &other) *this = StarLists(other);
  return *this;
}

void StarLists::lay_out(std::size_t total_room) {
  blocks_.clear();
  block_size_ = std::max<std::size_t>(total_room, 1);
  growth_block_ = std::clamp(total_room / 16, kMinGrowthBlock, kMaxGrowthBlock);
  blocks_.emplace_back(new Index[block_size_]);
  advise_huge_pages(blocks_.back().get(), sizeof(Index) * block_size_);
  Index* next = blocks_.back().get();
  for (Star& s : stars_) {
    s.data = next;
    s.capacity = room_for(s.size);
    next += s.capacity;
  }
  block_used_ = total_room;
}

Index* StarLists::take(std::size_t count) {
  if (blocks_.empty() || block_used_ + count > block_size_) {
    block_size_ = std::max(growth_block_, 2 * count);
    blocks_.emplace_back(new Index[block_size_]);
    block_used_ = 0;
  }
  Index* room = blocks_.back().get() + block_used_;
  block_used_ += count;
  return room;
}

void StarLists::add(Index v, Index tet) {
  Star& s = stars_[static_cast<std::size_t>(v)];
  if (s.size == s.capacity) {
    const std::uint32_t capacity = 2 * s.capacity + 4;
    Index* moved = take(capacity);
    if (s.size > 0) std::memcpy(moved, s.data, sizeof(Index) * s.size);
    s.data = moved;
    s.capacity = capacity;
  }
  s.data[s.size++] = tet;
}

void StarLists::remove(Index v, Index tet) {
  Star& s = stars_[static_cast<std::size_t>(v)];
  Index* end = s.data + s.size;
  Index* it = std::find(s.data, end, tet);
  if (it == end)
    throw Error(ErrorCode::internal, "star of vertex " + std::to_string(v) + " lacks tet " +
                                         std::to_string(tet));
  *it = end[-1];
  --s.size;
}

void StarLists::clear() {
  release(stars_);
  release(blocks_);
  block_used_ = block_size_ = 0;
}

}  // namespace lastresort::internal
