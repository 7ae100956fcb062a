#include "internal/mesh_faces.h"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

#include "internal/huge_pages.h"
#include "internal/parallel.h"
#include "internal/release.h"
#include "lastresort/errors.h"

namespace lastresort::internal {

namespace {

// Exclusive prefix sum of per-vertex counts, in place, into offsets of size n+1.
void counts_to_offsets(std::vector<std::size_t>& offsets) {
  std::size_t sum = 0;
  for (auto& o : offsets) {
    const std::size_t count = o;
    o = sum;
    sum += count;
  }
}

// A few tets with ids from a huge range would make the per-vertex buckets cost
// O(#P) per call: then renumber the used vertices compactly (see VertexIds).
// Returns the tets to index (the input itself, or `local` filled with local ids).
TetsView compact_if_sparse(TetsView tets, const std::vector<char>& skip, Index& vertex_bound,
                           VertexIds& ids, std::vector<Tet>& local) {
  const std::size_t slack = 64;
  if (static_cast<std::size_t>(vertex_bound) <= 8 * tets.size() + slack) return tets;
  ids.remapped = true;
  std::vector<Index>& global = ids.global;
  global.reserve(4 * tets.size());
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (skip.empty() || !skip[t]) global.insert(global.end(), tets[t].begin(), tets[t].end());
  std::sort(global.begin(), global.end());
  global.erase(std::unique(global.begin(), global.end()), global.end());
  local.resize(tets.size());
  for (std::size_t t = 0; t < tets.size(); ++t) {
    if (!skip.empty() && skip[t]) continue;
    for (int k = 0; k < 4; ++k) local[t][k] = ids.to_local(tets[t][k]);
  }
  vertex_bound = static_cast<Index>(global.size());
  return local;
}

// Sorts a bucket by (b, c, tet, local); buckets are small (about 24 uses in a
// Delaunay mesh), so an insertion sort on the packed pair does most of them.
void sort_bucket(FaceUse* first, FaceUse* last) {
  auto less = [](const FaceUse& x, const FaceUse& y) {
    const std::uint64_t kx = std::uint64_t{x.b} << 32 | x.c, ky = std::uint64_t{y.b} << 32 | y.c;
    return kx != ky ? kx < ky : x.code < y.code;
  };
  if (last - first > 32) {
    std::sort(first, last, less);
    return;
  }
  for (FaceUse* i = first + 1; i < last; ++i) {
    const FaceUse item = *i;
    FaceUse* j = i;
    for (; j > first && less(item, j[-1]); --j) *j = j[-1];
    *j = item;
  }
}

}  // namespace

Index VertexIds::to_local(Index v) const {
  if (!remapped) return v;
  const auto it = std::lower_bound(global.begin(), global.end(), v);
  return it != global.end() && *it == v ? static_cast<Index>(it - global.begin()) : -1;
}

FaceTable build_face_table(TetsView input, Index vertex_bound,
                           const std::vector<char>& skip, int threads) {
  if (input.size() > kMaxTableTets)
    throw Error(ErrorCode::invalid_argument,
                "face table: " + std::to_string(input.size()) + " tets, more than the " +
                    std::to_string(kMaxTableTets) + " supported");
  FaceTable table;
  std::vector<Tet> local;
  TetsView tets = compact_if_sparse(input, skip, vertex_bound, table.ids, local);
  const std::size_t V = static_cast<std::size_t>(vertex_bound);
  auto included = [&](std::size_t t) { return skip.empty() || !skip[t]; };
  // The tets in one range per worker, each counted and scattered on its own:
  // the order inside a bucket then depends on the split, but the buckets are
  // sorted by a total order afterwards, so the table does not.
  constexpr std::size_t kTetsPerWorker = std::size_t{1} << 16;
  const int workers = worker_count(static_cast<int>(std::min<std::size_t>(
                                       tets.size() / kTetsPerWorker + 1, 64)),
                                   threads);
  const std::size_t per_range = (tets.size() + workers - 1) / workers;
  // cursor[w * V + a]: worker w's uses of bucket a, then where it writes them in `uses`.
  PageVector<std::uint32_t> cursor;
  reserve_huge(cursor, static_cast<std::size_t>(workers) * V);
  cursor.assign(static_cast<std::size_t>(workers) * V, 0);
  // body(t, worker's cursor row) for the included tets of each worker's range.
  auto per_worker = [&](auto&& body) {
    parallel_for(workers, workers, [&](int w, int) {
      std::uint32_t* row = cursor.data() + static_cast<std::size_t>(w) * V;
      const std::size_t end = std::min(tets.size(), (static_cast<std::size_t>(w) + 1) * per_range);
      for (std::size_t t = static_cast<std::size_t>(w) * per_range; t < end; ++t)
        if (included(t)) body(t, row);
    });
  };
  per_worker([&](std::size_t t, std::uint32_t* count) {
    const Tet& v = tets[t];
    // Smallest vertex of each face: the smallest of the tet, except for the face opposite it.
    const int lowest = static_cast<int>(std::min_element(v.begin(), v.end()) - v.begin());
    Index second = -1;
    for (int i = 0; i < 4; ++i)
      if (i != lowest && (second < 0 || v[i] < second)) second = v[i];
    count[v[lowest]] += 3;
    count[second] += 1;
  });
  table.offsets.assign(V + 1, 0);
  std::size_t total = 0;
  for (std::size_t a = 0; a < V; ++a) {
    table.offsets[a] = total;
    for (int w = 0; w < workers; ++w) {
      std::uint32_t& c = cursor[static_cast<std::size_t>(w) * V + a];
      const std::uint32_t count = c;
      c = static_cast<std::uint32_t>(total);  // where this worker writes: < 2^31 (kMaxTableTets)
      total += count;
    }
  }
  table.offsets[V] = total;
  reserve_huge(table.uses, total);
  table.uses.resize(total);
  per_worker([&](std::size_t t, std::uint32_t* fill) {
    const Tet& v = tets[t];
    for (int i = 0; i < 4; ++i) {
      const auto& f = kTetFaces[i];
      Index a = v[f[0]], b = v[f[1]], c = v[f[2]];
      const bool odd = sort_triple(a, b, c);
      table.uses[fill[a]++] = FaceUse(b, c, static_cast<Index>(t), i, odd);
    }
  });
  release(cursor);
  // Each bucket is sorted on its own, so any split over threads gives the same table.
  constexpr Index kVerticesPerChunk = 1 << 14;
  const int chunks = static_cast<int>((vertex_bound + kVerticesPerChunk - 1) / kVerticesPerChunk);
  parallel_for(chunks, worker_count(chunks, threads), [&](int chunk, int) {
    const Index first = static_cast<Index>(chunk) * kVerticesPerChunk;
    const Index last = std::min(vertex_bound, first + kVerticesPerChunk);
    for (Index a = first; a < last; ++a)
      sort_bucket(table.uses.data() + table.offsets[a], table.uses.data() + table.offsets[a + 1]);
  });
  return table;
}

std::pair<const FaceUse*, const FaceUse*> FaceTable::find(const Tri& global_key) const {
  const Index a = ids.to_local(global_key[0]);
  const Index b = ids.to_local(global_key[1]), c = ids.to_local(global_key[2]);
  if (a < 0 || static_cast<std::size_t>(a) + 1 >= offsets.size() || b < 0 || c < 0)
    return {nullptr, nullptr};
  const FaceUse key(b, c, 0, 0, false);
  const FaceUse* first = uses.data() + offsets[a];
  const FaceUse* last = uses.data() + offsets[a + 1];
  const FaceUse* lo = std::lower_bound(first, last, key, [](const FaceUse& u, const FaceUse& k) {
    return u.b != k.b ? u.b < k.b : u.c < k.c;
  });
  const FaceUse* hi = lo;
  while (hi != last && hi->same_face(key)) ++hi;
  return {lo, hi};
}

EdgeTable build_edge_table(TetsView input, Index vertex_bound) {
  static constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  VertexIds ids;
  std::vector<Tet> local;
  TetsView tets = compact_if_sparse(input, {}, vertex_bound, ids, local);
  std::vector<std::size_t> offsets(static_cast<std::size_t>(vertex_bound) + 1, 0);
  for (const Tet& v : tets)
    for (const auto& e : kEdges) ++offsets[std::min(v[e[0]], v[e[1]])];
  counts_to_offsets(offsets);
  std::vector<Index> others(offsets.back());
  std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
  for (const Tet& v : tets)
    for (const auto& e : kEdges) {
      const Index a = std::min(v[e[0]], v[e[1]]), b = std::max(v[e[0]], v[e[1]]);
      others[fill[a]++] = b;
    }
  // Sort and deduplicate each bucket, compacting the array as we go.
  EdgeTable table;
  table.offsets.assign(offsets.size(), 0);
  std::size_t out = 0;
  for (Index a = 0; a < vertex_bound; ++a) {
    auto first = others.begin() + offsets[a], last = others.begin() + offsets[a + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    table.offsets[a] = out;
    for (auto it = first; it != last; ++it)
      if (*it != a) others[out++] = *it;  // a repeated-vertex tet's degenerate edge is no edge
  }
  table.offsets[vertex_bound] = out;
  others.resize(out);
  table.others = std::move(others);
  table.ids = std::move(ids);
  return table;
}

bool EdgeTable::contains(Index a, Index b) const {
  a = ids.to_local(a);
  b = ids.to_local(b);
  if (a > b) std::swap(a, b);
  if (a < 0 || static_cast<std::size_t>(a) + 1 >= offsets.size()) return false;
  const auto first = others.begin() + offsets[a], last = others.begin() + offsets[a + 1];
  return std::binary_search(first, last, b);
}

Index vertex_bound_of(TetsView tets) {
  Index bound = 0;
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (Index v : tets[t]) {
      if (v < 0)
        throw Error(ErrorCode::invalid_argument,
                    "tet " + std::to_string(t) + " has negative vertex index " + std::to_string(v),
                    ElementKind::tet, {{static_cast<Index>(t)}});
      if (v == std::numeric_limits<Index>::max())
        throw Error(ErrorCode::invalid_argument,
                    "tet " + std::to_string(t) + " has vertex index " + std::to_string(v) +
                        ", too large for a vertex count",
                    ElementKind::tet, {{static_cast<Index>(t)}});
      bound = std::max(bound, v + 1);
    }
  return bound;
}

}  // namespace lastresort::internal
