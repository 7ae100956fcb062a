// Quality improvement over LAST RESORT cavities (the seed paper, §3.1).
#include "lastresort/improve.h"

#include <algorithm>
#include <limits>

#include "internal/background.h"
#include "internal/batches.h"
#include "internal/exact_range.h"
#include "internal/face_index.h"
#include "internal/flat_key_map.h"
#include "internal/improve_checked.h"
#include "internal/input_mesh.h"
#include "internal/mesh_cavity.h"
#include "internal/mix64.h"
#include "internal/stopwatch.h"
#include "internal/carving.h"
#include "lastresort/cavity_search.h"
#include "lastresort/errors.h"
#include "lastresort/tet_mesh.h"
#include "lastresort/validate.h"

namespace lastresort {

const char* to_string(UnimprovedReason r) {
  switch (r) {
    case UnimprovedReason::no_better_fill: return "no_better_fill";
    case UnimprovedReason::budget: return "budget";
  }
  return "unknown";
}

namespace {

using internal::Cavity;
using internal::CavityBuilder;
using internal::WorkMesh;

void check_input(PointsView points, TetsView tets, const std::vector<Tri>& surface,
                 const std::vector<Index>& materials) {
  std::vector<std::vector<Index>> bad;
  for (Index t = 0; t < static_cast<Index>(tets.size()); ++t)
    for (Index v : tets[t])
      if (v < 0 || v >= points.count) {
        bad.push_back({t});
        break;
      }
  if (!bad.empty())
    throw Error(ErrorCode::invalid_argument, "improve_quality: tet vertex index out of range",
                ElementKind::tet, bad);
  for (Index f = 0; f < static_cast<Index>(surface.size()); ++f)
    for (Index v : surface[f])
      if (v < 0 || v >= points.count)
        throw Error(ErrorCode::invalid_argument,
                    "improve_quality: surface vertex index out of range", ElementKind::face,
                    {{f}});
  if (!materials.empty() && materials.size() != tets.size())
    throw Error(ErrorCode::invalid_argument,
                "improve_quality: materials must have one entry per tet");
}

double quality_of(const WorkMesh& m, const Tet& t, QualityMeasure measure) {
  return tet_quality(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3]), measure);
}

bool is_sliver(const WorkMesh& m, const Tet& t) {
  return lastresort::is_sliver(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3]));
}

// A search's exact input (the cavity's tets in their slots, which fix its
// shell, constraints and threshold, whether it is a star cavity, and the node
// budget) as two independent 64-bit hashes, as the search's own table of dead
// fronts keeps them: equal inputs give equal keys, and different inputs the
// same pair with probability about 2^-125 (the bits kept).
struct SearchKey {
  std::uint64_t hash = 0;  // nonzero: FlatKeyMap's key
  std::uint64_t check = 0;
};

// A remembered search in 8 bytes: its check word, whose two low bits hold the
// status instead (the table holds hundreds of thousands on large meshes).
class RememberedSearch {
 public:
  RememberedSearch() = default;
  RememberedSearch(const SearchKey& key, CavityStatus status)
      : word_((key.check & ~kStatusBits) | static_cast<std::uint64_t>(status)) {}
  bool matches(const SearchKey& key) const {
    return (word_ & ~kStatusBits) == (key.check & ~kStatusBits);
  }
  CavityStatus status() const { return static_cast<CavityStatus>(word_ & kStatusBits); }

 private:
  static constexpr std::uint64_t kStatusBits = 3;
  static_assert(static_cast<int>(CavityStatus::budget) == 3, "CavityStatus fits in two bits");
  std::uint64_t word_ = 0;
};

SearchKey search_key(const WorkMesh& mesh, const Cavity& cavity, bool star,
                     std::int64_t node_budget) {
  SearchKey key{0x6a09e667f3bcc909ULL, 0xbb67ae8584caa73bULL};
  auto add = [&](std::uint64_t x) {
    key.hash = internal::mix64(key.hash ^ x);
    key.check = internal::mix64(key.check ^ (x * 0xff51afd7ed558ccdULL));
  };
  add(star);
  add(static_cast<std::uint64_t>(node_budget));
  for (Index c : cavity.tets) {
    add(static_cast<std::uint32_t>(c));
    const Tet& t = mesh.tets[c];
    add(static_cast<std::uint64_t>(static_cast<std::uint32_t>(t[0])) << 32 |
        static_cast<std::uint32_t>(t[1]));
    add(static_cast<std::uint64_t>(static_cast<std::uint32_t>(t[2])) << 32 |
        static_cast<std::uint32_t>(t[3]));
  }
  key.hash |= 1;
  return key;
}

}  // namespace

namespace internal {

ImproveResult improve_checked(PointsView points, PointsView caller_points,
                              TetsView tets,
                              std::vector<std::array<Index, 4>> adjacency,
                              const KnownCrossings& boundary, const std::vector<Tri>& surface,
                              const std::vector<Index>& materials, const ImproveOptions& options) {
  const internal::Stopwatch stopwatch;
  auto elapsed = [&] { return stopwatch.total(); };
  ImproveResult result;
  // The input's statistics on a second thread while the improvement runs
  // (joined before any return; on an exception, the future's destructor waits).
  auto stats_before =
      internal::stats_in_background(caller_points, tets, options.measure, options.threshold);
  WorkMesh mesh(points, tets, materials, std::move(adjacency));  // labels: materials, or -1 everywhere
  const internal::FaceIndex faces(surface);

  std::vector<double> quality(mesh.tets.size());
  double sum = 0;
  result.min_quality_before = tets.empty() ? 0 : 1e300;
  for (Index t = 0; t < static_cast<Index>(tets.size()); ++t) {
    quality[t] = quality_of(mesh, mesh.tets[t], options.measure);
    result.min_quality_before = std::min(result.min_quality_before, quality[t]);
    sum += quality[t];
  }
  result.mean_quality_before = tets.empty() ? 0 : sum / static_cast<double>(tets.size());

  auto spent = [&] {
    return (options.total_node_budget > 0 && result.nodes >= options.total_node_budget) ||
           (options.time_budget_seconds > 0 && elapsed() >= options.time_budget_seconds);
  };

  // By slot: why its tet's last search was not accepted, or kNoReason (a slot
  // given a new tet starts again).
  constexpr std::int8_t kNoReason = -1;
  std::vector<std::int8_t> last_reason(tets.size(), kNoReason);
  // Searches that were not accepted, by their exact input: a later pass meeting
  // the same cavity (same tets in the same slots, so the same shell, constraints
  // and threshold) and the same node budget would get the same answer. A time
  // budget makes answers depend on the clock, so then nothing is remembered.
  // The inputs are kept as fingerprints (SearchKey): hundreds of thousands of
  // searches are remembered on large meshes, and the inputs themselves took
  // 5 ints per tet and a tree look-up each; the table fills to three quarters
  // (one look-up per search, where the search costs microseconds). It starts
  // small and doubles as it fills: made at 2^16 slots (1 MB, zeroed and paged
  // in at once), it took 0.85 ms, most of the setup of a small mesh's run.
  internal::FlatKeyMap<RememberedSearch> rejected_status(10, 75);
  const bool remember = options.time_budget_seconds <= 0;

  // What the cavities around one target gave, found on the mesh as it was:
  // planning only reads (the mesh, the qualities, the memo), so targets far
  // apart plan on several threads; refills are inserted in target order.
  struct Plan {
    Index target = -1;
    bool accepted = false;
    Cavity cavity;
    std::vector<Tet> fill;
    CavityStatus status = CavityStatus::infeasible;
    std::int64_t nodes = 0;
    Index cavities = 0;
    int levels = 0;  // cavity levels tried (the cavity above is the largest when not accepted)
    std::vector<std::pair<SearchKey, CavityStatus>> rejected;
  };
  // Level 0: the element and its face neighbours (cheap, like a flip);
  // level 1: one more layer of face neighbours; level 2, for the worst
  // elements only: the paper's cavity (every tet sharing a vertex with it),
  // grown by `grow` layers. Its searches cost milliseconds each, ten to a
  // hundred times the smaller ones, and most targets need no more.
  auto levels_for = [&](double q0, bool small_only) {
    return q0 <= options.star_cavity_threshold && !small_only ? 3 : 2;
  };
  auto plan_target = [&](Index t, CavityBuilder& builder, bool small_only) {
    Plan p;
    p.target = t;
    const Tet target = mesh.tets[t];
    const double q0 = quality[t];
    builder.clear();
    builder.restrict_to_label(mesh.label(t));
    builder.add(t);
    for (int i = 0; i < 4; ++i) builder.add(mesh.adjacent[t][i]);
    const int levels = levels_for(q0, small_only);
    for (int level = 0; level < levels && !spent(); ++level) {
      if (level == 1) {
        builder.grow_layer();
      } else if (level == 2) {
        for (Index v : target) builder.add_vertex_star(v);
        for (int g = 0; g < options.grow; ++g) builder.grow_layer();
      }
      p.levels = level + 1;
      // Each level's tets contain the last's: the largest tried says, for a
      // target left as it is, whether its surroundings changed since.
      p.cavity = builder.extract_manifold();
      Cavity& cavity = p.cavity;
      if (!cavity.nonmanifold_edges.empty()) continue;
      double worst = 1e300, mean = 0;
      for (Index c : cavity.tets) {
        worst = std::min(worst, quality[c]);
        mean += quality[c];
      }
      mean /= static_cast<double>(cavity.tets.size());
      // Θ triangles inside the cavity stay (interfaces are on the shell already).
      std::vector<Tri> constraints;
      for (const Tri& f : cavity.interior_faces) {
        const Index g = faces.find(f);
        if (g >= 0) constraints.push_back(surface[g]);
      }
      CavityOptions co;
      co.threshold = worst;  // strictly better worst element, or nothing
      const bool star = level == 2;
      if (star) co.threshold = std::max(worst, options.star_cavity_floor);
      co.measure = options.measure;
      co.optimize = true;
      co.top_probes = false;  // most searches here have no fill far above the threshold
      co.node_budget = options.cavity_node_budget;
      // A search with no fill after a quarter of its budget seldom finds one.
      co.first_fill_node_budget = co.node_budget / 4;
      if (options.total_node_budget > 0) {
        std::int64_t left = std::max<std::int64_t>(1, options.total_node_budget - result.nodes);
        co.node_budget = co.node_budget > 0 ? std::min(co.node_budget, left) : left;
      }
      if (options.time_budget_seconds > 0)
        co.time_budget_seconds = std::max(1e-6, options.time_budget_seconds - elapsed());
      SearchKey key;
      if (remember) {
        key = search_key(mesh, cavity, star, co.node_budget);
        const RememberedSearch* seen = rejected_status.find(key.hash);
        if (seen != nullptr && seen->matches(key)) {
          p.status = seen->status();
          continue;
        }
      }
      CavityResult r;
      try {
        r = internal::fill_mesh_cavity(mesh.view(), cavity.shell, constraints,
                                       cavity.free_points, co);
      } catch (const Error& e) {
        if (e.code() != ErrorCode::invalid_argument) throw;
        r = CavityResult{};
        r.status = CavityStatus::infeasible;
      }
      p.nodes += r.nodes;
      ++p.cavities;
      p.status = r.status;
      const bool found = r.status == CavityStatus::optimal || r.status == CavityStatus::feasible;
      // Accept a strictly better worst element (the worst element first), unless
      // the refill trades it for many mediocre ones: when its mean is lower, it
      // must not have more slivers than the tets it replaces. (Requiring the
      // mean not to drop kept the worst elements of folded surfaces a tenth of
      // what their own vertex stars allow.)
      auto slivers_in_fill = [&] {
        return std::count_if(r.tets.begin(), r.tets.end(),
                             [&](const Tet& x) { return is_sliver(mesh, x); });
      };
      auto slivers_in_cavity = [&] {
        return std::count_if(cavity.tets.begin(), cavity.tets.end(),
                             [&](Index c) { return is_sliver(mesh, mesh.tets[c]); });
      };
      // The search's qualities are the mesh's bit for bit, but for a near-flat
      // tet (computed 0), which it counts as the smallest positive double: a
      // fill with one is no better than a cavity whose worst is 0 (else flat
      // tets could replace flat tets forever).
      const double flat = std::numeric_limits<double>::denorm_min();
      if (found && r.min_quality > std::max(worst, flat) &&
          (r.mean_quality >= mean || slivers_in_fill() <= slivers_in_cavity())) {
        p.accepted = true;
        p.fill = std::move(r.tets);
        return p;
      }
      if (remember) p.rejected.emplace_back(key, r.status);
    }
    return p;
  };

  constexpr int kBatch = 64;
  const int threads = internal::worker_count(kBatch, options.threads);
  std::vector<CavityBuilder> builders;
  for (int w = 0; w < threads; ++w) builders.emplace_back(mesh);
  internal::BatchSeparation separation(mesh);
  internal::ReplacementClock clock;  // for plans made before an earlier refill of their batch
  // Targets whose searches found nothing to accept, with their largest cavity
  // and when it was read: while no tet of it or across its shell is replaced,
  // the same searches would give the same answers (the memo of rejected
  // searches says so too, but only after the cavities are cut out again), so a
  // later sweep passes over them. Only for answers the clock cannot change.
  struct Unimproved {
    std::uint64_t at;
    int levels;
    std::vector<Index> watched;  // ReplacementClock::watched_tets of the largest cavity
  };
  std::vector<Unimproved> unimproved;
  std::vector<int> unimproved_of;  // by slot: its entry in `unimproved`, or -1
  auto still_unimproved = [&](Index t, double q0, bool small_only) {
    if (static_cast<std::size_t>(t) >= unimproved_of.size() || unimproved_of[t] < 0) return false;
    const Unimproved& u = unimproved[unimproved_of[t]];
    return u.levels >= levels_for(q0, small_only) && !clock.changed_since(u.watched, u.at);
  };
  auto remember_unimproved = [&](Index t, Unimproved u) {
    if (static_cast<std::size_t>(t) >= unimproved_of.size())
      unimproved_of.resize(mesh.tets.size(), -1);
    if (unimproved_of[t] < 0) {
      unimproved_of[t] = static_cast<int>(unimproved.size());
      unimproved.push_back(std::move(u));
    } else {
      unimproved[unimproved_of[t]] = std::move(u);
    }
  };
  // First sweeps with the small cavities only, until they improve nothing:
  // they fix most of the worst elements in microseconds, where one star
  // cavity's search takes milliseconds (on a 20k-triangle folded surface,
  // tens), so a budgeted run raises the worst element sooner. Then the passes
  // with every cavity level. (Each sweep kind at most max_passes times.)
  const int max_passes = std::max(1, options.max_passes);
  bool small_only = true;
  for (int small_sweeps = 0, passes = 0; !spent();) {
    // Targets, worst first (ties by slot, so the order is deterministic).
    std::vector<std::pair<double, Index>> pending;
    for (Index t = 0; t < static_cast<Index>(mesh.tets.size()); ++t)
      if (mesh.alive(t) && quality[t] <= options.threshold) pending.push_back({quality[t], t});
    std::sort(pending.begin(), pending.end());
    internal::TargetQueue queue;
    queue.reset(std::move(pending));
    bool improved_any = false;
    while (!spent()) {
      // A batch: targets in order whose vertices' stars meet no batch member's.
      separation.start_batch();
      std::vector<Index> batch;
      std::vector<internal::TargetQueue::Entry> skipped;
      internal::TargetQueue::Entry next;
      while (static_cast<int>(batch.size()) < kBatch && queue.pop(&next)) {
        const auto [q0, t] = next;
        if (!mesh.alive(t) || quality[t] != q0 || quality[t] > options.threshold) continue;
        if (still_unimproved(t, q0, small_only)) continue;
        if (separation.take(mesh.tets[t].data(), 4))
          batch.push_back(t);
        else
          skipped.push_back(next);
      }
      for (const auto& e : skipped) queue.push(e);
      if (batch.empty()) break;  // the pass is done
      const std::uint64_t planned_at = clock.now();
      std::vector<Plan> plans(batch.size());
      internal::parallel_for(static_cast<int>(batch.size()), std::min<int>(threads, batch.size()),
                             [&](int i, int w) {
                               plans[i] = plan_target(batch[i], builders[w], small_only);
                             });
      for (Plan& p : plans) {
        const Index t = p.target;
        result.nodes += p.nodes;
        result.cavities += p.cavities;
        for (const auto& [key, status] : p.rejected)
          rejected_status.insert(key.hash, RememberedSearch(key, status));
        bool accepted = false;
        if (p.accepted) {
          if (clock.changed_since(p.cavity, planned_at)) {  // an earlier refill did: plan again
            queue.push({quality[t], t});
            continue;
          }
          std::vector<Index> ids;
          if (internal::replace_cavity(mesh, p.cavity, p.fill, mesh.label(t), &ids)) {
            clock.replaced(p.cavity, ids);
            if (quality.size() < mesh.tets.size()) quality.resize(mesh.tets.size());
            // The refill's own poor tets join this pass, in quality order: the
            // worst element now is always the next target.
            if (last_reason.size() < mesh.tets.size())
              last_reason.resize(mesh.tets.size(), kNoReason);
            for (Index id : ids) {
              last_reason[id] = kNoReason;
              quality[id] = quality_of(mesh, mesh.tets[id], options.measure);
              if (quality[id] <= options.threshold) queue.push({quality[id], id});
            }
            accepted = true;
          }
        }
        if (accepted) {
          ++result.improved_elements;
          improved_any = true;
        } else {
          last_reason[t] = static_cast<std::int8_t>(p.status == CavityStatus::budget
                                                        ? UnimprovedReason::budget
                                                        : UnimprovedReason::no_better_fill);
          const bool settled = p.status == CavityStatus::optimal ||
                               p.status == CavityStatus::infeasible;  // not cut by the clock
          if (remember || settled)
            remember_unimproved(t, Unimproved{planned_at, p.levels,
                                              internal::ReplacementClock::watched_tets(p.cavity)});
        }
      }
    }
    if (small_only) {
      small_only = improved_any && ++small_sweeps < max_passes;
    } else if (!improved_any || ++passes >= max_passes) {
      break;
    }
  }

  std::vector<char> on_surface(static_cast<std::size_t>(points.count), 0);
  for (const Tri& f : surface)
    for (Index v : f) on_surface[v] = 1;
  std::vector<Index> slots;
  result.tets = mesh.live_tets(&slots);
  if (!materials.empty())
    for (Index s : slots) result.materials.push_back(mesh.label(s));
  sum = 0;
  result.min_quality_after = result.tets.empty() ? 0 : 1e300;
  for (Index s : slots) {
    result.min_quality_after = std::min(result.min_quality_after, quality[s]);
    sum += quality[s];
    if (quality[s] <= options.threshold) {
      UnimprovedReason why = spent() ? UnimprovedReason::budget : UnimprovedReason::no_better_fill;
      if (last_reason[s] != kNoReason) why = static_cast<UnimprovedReason>(last_reason[s]);
      const Tet& t = mesh.tets[s];
      const bool all_on_surface =
          std::all_of(t.begin(), t.end(), [&](Index v) { return on_surface[v] != 0; });
      result.unimproved.push_back({t, quality[s], why, all_on_surface});
    }
  }
  result.mean_quality_after =
      result.tets.empty() ? 0 : sum / static_cast<double>(result.tets.size());
  // The output's statistics beside its validation (which reads only the result).
  auto stats_after =
      internal::stats_in_background(caller_points, result.tets, options.measure, options.threshold);
  result.valid = internal::validate_with_adjacency(points, result.tets, surface, result.materials,
                                                  nullptr, &boundary)
                     .valid();
  result.quality_before = stats_before.get();
  result.quality_after = stats_after.get();
  result.seconds = elapsed();
  return result;
}

}  // namespace internal

ImproveResult improve_quality(PointsView points, TetsView tets,
                              const std::vector<Tri>& surface,
                              const std::vector<Index>& materials,
                              const ImproveOptions& options) {
  const internal::Stopwatch clock;
  check_input(points, tets, surface, materials);
  const internal::ExactRangePoints in_range(points, "improve_quality");
  std::vector<std::array<Index, 4>> adjacency;
  // The boundary stays as it is: its crossings, found here, serve the final validation.
  internal::KnownCrossings boundary;
  internal::require_conforming_mesh(in_range.view(), tets, "improve_quality", &adjacency,
                                    &boundary);
  ImproveResult result = internal::improve_checked(in_range.view(), points, tets,
                                                   std::move(adjacency), boundary, surface,
                                                   materials, options);
  result.seconds = clock.total();
  return result;
}

}  // namespace lastresort
