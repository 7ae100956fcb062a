// LAST RESORT (seed paper §3.1, Algorithm 1): fill a cavity by an advancing
// front of tets on the cavity's own vertices, expanding the face with the fewest
// valid candidates first (fail-first), voiding a node as soon as one face has
// none, backtracking on failure. Beyond the paper: branch and bound on the worst
// element quality and a table of front states proven dead.
#include "lastresort/cavity_search.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "internal/cavity_front.h"
#include "internal/cavity_geometry.h"
#include "internal/cavity_input.h"
#include "internal/cavity_transposition.h"
#include "internal/mesh_cavity.h"
#include "internal/mix64.h"

namespace lastresort {

const char* to_string(CavityStatus s) {
  switch (s) {
    case CavityStatus::optimal: return "optimal";
    case CavityStatus::feasible: return "feasible";
    case CavityStatus::infeasible: return "infeasible";
    case CavityStatus::budget: return "budget";
  }
  return "unknown";
}

namespace {

using internal::Candidate;
using internal::FrontFace;

constexpr std::size_t kDeadStateCapacity = std::size_t{1} << 20;

// A set of placement levels (1-based positions in the stack of placed tets):
// the decisions a failure depends on.
class LevelSet {
 public:
  void clear() { std::fill(words_.begin(), words_.end(), 0); }
  void add(int level) {
    if (level <= 0) return;
    const std::size_t w = static_cast<std::size_t>(level) / 64;
    if (w >= words_.size()) words_.resize(w + 1, 0);
    words_[w] |= std::uint64_t{1} << (level % 64);
  }
  void add_all_up_to(int level) {
    for (int l = 1; l <= level; ++l) add(l);
  }
  bool has(int level) const {
    const std::size_t w = static_cast<std::size_t>(level) / 64;
    return w < words_.size() && (words_[w] >> (level % 64) & 1);
  }
  // this ∪ (other \ {level})
  void merge_except(const LevelSet& other, int level) {
    if (other.words_.size() > words_.size()) words_.resize(other.words_.size(), 0);
    const bool had = has(level);
    for (std::size_t w = 0; w < other.words_.size(); ++w) words_[w] |= other.words_[w];
    if (!had && level > 0 && has(level))
      words_[static_cast<std::size_t>(level) / 64] &= ~(std::uint64_t{1} << (level % 64));
  }
  void assign(const LevelSet& other) {
    clear();
    merge_except(other, 0);
  }

 private:
  std::vector<std::uint64_t> words_;
};

// What a search needs beyond its result, kept per thread so that a search
// reuses the memory of the last instead of allocating its own (recovery and
// improvement run thousands of small searches). Every part is reset before use.
struct Workspace {
  internal::CavityProblem problem;
  internal::CavityGeometry geometry{problem, QualityMeasure::volume_ratio, 0.0};
  internal::Front front{problem, geometry};
  internal::DeadStates dead_states{kDeadStateCapacity};
  std::vector<LevelSet> conflicts;  // by depth
  std::vector<std::vector<std::uint64_t>> orders;  // by depth: candidate orders (order_seed)
};

class Search {
 public:
  Search(Workspace& ws, const CavityOptions& options)
      : problem_(ws.problem),
        options_(options),
        geometry_(ws.geometry),
        front_(ws.front),
        dead_states_(ws.dead_states),
        conflicts_(ws.conflicts),
        orders_(ws.orders),
        shuffled_(options.order_seed != 0 && !options.optimize),
        bound_(options.threshold),
        start_time_(std::chrono::steady_clock::now()) {
    // (The conflict sets need no reset: each is cleared where a search level
    // starts using it.)
    geometry_.reset(options.measure, options.threshold);
    front_.reset();
    dead_states_.clear();
  }

  CavityResult run() {
    CavityResult result;
    int dead = -1;
    if (front_.start(bound_, &dead)) {
      lazy_nodes_ = std::min(kLazyNodesPerFace * front_.face_slots(), kLazyNodesMax);
      tighten_upper_bound();
      probing_ = options_.optimize && options_.probes;
      bool searching = true;
      if (probing_ && options_.top_probes) {
        // After these, bisecting the gap left cost more than it saved
        // (bench/cavity.py: 10% more nodes up to 40 points).
        probing_ = false;
        searching = probe_from_top(&dead);
      }
      const Outcome outcome = searching ? descend(&dead) : Outcome::exhausted;
      if (outcome == Outcome::restart && probe_now_) {
        probe_now_ = false;
        probe_above_incumbent();
        if (!proven_ && !budget_hit_ && restart_at(best_min_)) {
          int ignored = -1;
          descend(&ignored);
        }
      }
    }
    result.nodes = nodes_;
    if (found_) {
      const bool proven = proven_ || (options_.optimize && !budget_hit_);
      result.status = proven ? CavityStatus::optimal : CavityStatus::feasible;
      result.tets = best_tets_;
      result.min_quality = best_min_;
      result.mean_quality = best_mean_;
    } else {
      result.status = budget_hit_ ? CavityStatus::budget : CavityStatus::infeasible;
      if (dead < 0) dead = root_dead_;
      if (dead >= 0) {
        // Front faces face the unfilled side: a shell triangle is its reverse.
        const auto& v = front_.face(dead).v;
        result.dead_faces.push_back(
            {problem_.global[v[0]], problem_.global[v[2]], problem_.global[v[1]]});
      }
    }
    return result;
  }

 private:
  // restart: the search goes back to the root, after an improvement
  // (restart_due) or to build every face (eager_due_); nothing below was
  // proven dead.
  enum class Outcome { exhausted, stopped, restart };

  // Searches from the root until the search ends (exhausted, stopped by a
  // budget or by a fill when not optimizing, or leaving for the probes),
  // building every face at the root when a restart asks for it.
  Outcome descend(int* dead) {
    Outcome outcome;
    while ((outcome = expand(0, std::numeric_limits<double>::infinity())) == Outcome::restart) {
      if (probe_now_) return outcome;
      // Dead states stay valid: a front proven dead at a bound is dead at
      // any higher one.
      if (eager_due_ && !built_all_) {
        built_all_ = true;
        if (!front_.build_all(bound_, dead)) return Outcome::exhausted;
        tighten_upper_bound();
        if (found_ && best_min_ >= root_upper_bound_) {
          proven_ = true;
          return Outcome::exhausted;
        }
      }
    }
    return outcome;
  }

  // No fill beats the worst face's best tet: reaching it proves optimality.
  // (Built lists bound the optimum more tightly than usable apices: this runs
  // again once every face is built.)
  void tighten_upper_bound() {
    for (int s = 0; s < front_.face_slots(); ++s) {
      const FrontFace& f = front_.face(s);
      if (f.active)
        root_upper_bound_ =
            std::min(root_upper_bound_, (f.built ? f.candidates : f.usable).front().quality);
    }
  }

  // A fresh front at `bound` (maybe lower than the last one, whose lists lack
  // the candidates between). False when some face has no usable apex (its
  // slot in `dead` when given).
  bool restart_at(double bound, int* dead_face = nullptr) {
    front_.reset();
    bound_ = bound;
    restart_pending_ = false;
    // Lazy again, as at the first start (eager builds here cost more than the
    // probes saved: bench/cavity.py's median 2.7 -> 3.2 ms, against 2.1 lazy).
    eager_due_ = built_all_ = false;
    int dead = -1;
    if (!front_.start(bound_, dead_face != nullptr ? dead_face : &dead)) return false;
    lazy_nodes_ = nodes_ + std::min(kLazyNodesPerFace * front_.face_slots(), kLazyNodesMax);
    return true;
  }

  // Searches with the bound raised to the midpoint between the incumbent and
  // the upper bound: a fill there raises the incumbent at once (and the probe
  // goes on as branch and bound from it), a proof that none exists lowers the
  // upper bound; a probe out of its nodes only narrows the next one. Branch
  // and bound from the first fill climbs one fill at a time instead, each
  // barely better than the last.
  void probe_above_incumbent() {
    // Each probe may take as many nodes as the first fill did (at least two
    // per face): a probe that needs more is near the optimum, where the final
    // search does the same work anyway.
    const std::int64_t probe_nodes =
        std::max<std::int64_t>(first_fill_nodes_, 2 * static_cast<std::int64_t>(problem_.faces.size()));
    double hi = root_upper_bound_;
    for (int probe = 0; probe < kMaxProbes && !proven_ && !budget_hit_; ++probe) {
      const double eta = best_min_ + 0.5 * (hi - best_min_);
      if (!(eta > best_min_ && eta < hi)) break;
      const double before = best_min_;
      const bool complete = probe_at(eta, probe_nodes);
      if (budget_hit_ || proven_) break;
      const bool improved = best_min_ > before;  // by fills above eta
      if (!complete) {
        // Out of nodes: nothing proven above eta.
        if (!improved) hi = eta;  // look lower next
        continue;
      }
      if (improved) {
        // Branch and bound from the probe's fills ran out of better ones.
        proven_ = true;
        break;
      }
      // No fill has every tet above eta.
      hi = eta;
      root_upper_bound_ = std::min(root_upper_bound_, eta);
      proven_ = best_min_ >= root_upper_bound_;
    }
  }

  // One probe: branch and bound above `eta` (its fills raise the incumbent as
  // they come) within `nodes` more nodes. Whether it ran to its end, neither
  // out of those nodes nor stopped by a budget (no face with a tet above eta
  // ends it at once).
  bool probe_at(double eta, std::int64_t nodes) {
    probe_limit_ = nodes_ + nodes;
    probe_cut_ = false;
    Outcome outcome = Outcome::exhausted;
    int dead = -1;
    if (restart_at(eta)) outcome = descend(&dead);
    const bool complete = !probe_cut_ && outcome == Outcome::exhausted;
    probe_limit_ = 0;
    probe_cut_ = false;
    return complete;
  }

  // CavityOptions::top_probes. False when the search is over: optimality
  // proven, out of budget, or no face has a tet above the threshold (its slot
  // in `dead`: tets found unfillable meanwhile are gone); otherwise the front
  // is ready for branch and bound above the best fill found, or the threshold.
  bool probe_from_top(int* dead) {
    const double threshold = bound_;
    const std::int64_t probe_nodes =
        kTopProbeNodesPerFace * static_cast<std::int64_t>(problem_.faces.size());
    double hi = root_upper_bound_;
    for (int probe = 0; probe < kTopProbes && !found_; ++probe) {
      const double eta = threshold + kTopProbeRise * (hi - threshold);
      if (!(eta > threshold && eta < hi)) break;
      const bool complete = probe_at(eta, probe_nodes);
      if (budget_hit_ || proven_) break;
      if (found_) {
        // Branch and bound from the probe's fills ran out of better ones.
        proven_ = complete;
        break;
      }
      if (complete) root_upper_bound_ = std::min(root_upper_bound_, eta);  // none above eta
      hi = eta;
    }
    root_dead_ = -1;  // a face without tets above a probe's bound may have some above the threshold
    if (proven_ || budget_hit_) return false;
    return restart_at(found_ ? best_min_ : threshold, dead);
  }

  bool out_of_budget() {
    if (probe_limit_ > 0 && nodes_ >= probe_limit_) {
      probe_cut_ = true;
      return true;
    }
    if (options_.node_budget > 0 && nodes_ >= options_.node_budget) return true;
    if (!found_ && options_.first_fill_node_budget > 0 && nodes_ >= options_.first_fill_node_budget)
      return true;
    if (options_.time_budget_seconds > 0 && (nodes_ & 63) == 0) {
      const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_time_;
      if (elapsed.count() > options_.time_budget_seconds) return true;
    }
    return false;
  }

  // Whether to go back to the root, once per improvement, when the search
  // below the old choices has not improved again within a few fills' worth of
  // nodes. The faces near the root were chosen, and their candidates counted,
  // under the old bound; a fresh descent chooses them under the new one,
  // where the fewest-candidates rule now sees different faces. Improvements
  // often come in runs of a few dozen nodes, so an immediate restart cost more
  // than it saved; a search stuck in a poor subtree for thousands of nodes is
  // the case this serves (bench/cavity.py: p99 88 -> 39 ms up to 40 points).
  bool restart_due() const {
    constexpr std::int64_t kRestartAfterFills = 3;
    return restart_pending_ &&
           nodes_ - improved_at_node_ >
               kRestartAfterFills * static_cast<std::int64_t>(best_tets_.size());
  }

  // Whether to leave branch and bound for probes (probe_above_incumbent): once
  // per search, when it has gone half as many nodes past its first fill as
  // that took (at least one per face). Most searches end sooner, and probing
  // them only added restarts: probing right after every first fill cut
  // bench/cavity.py's median for <= 40 points 2.7 -> 2.1 ms but gave the
  // improvement of a 5k-triangle surface 25% more nodes; with this patience,
  // 2.4 ms and 3% (and the 20k surface's improvement 2% fewer).
  bool probe_due() const {
    if (!probing_ || !found_) return false;
    const std::int64_t patience = std::max<std::int64_t>(
        first_fill_nodes_ / 2, static_cast<std::int64_t>(problem_.faces.size()));
    return nodes_ - first_fill_nodes_ > patience;
  }

  // The face to expand, or -1 when the node is void: some face has no valid
  // candidate (its slot in `dead`). (A free point that no current front face
  // can take as an apex proves nothing: a face made by later tets may reach
  // it, e.g. once a nearer free point shielding it is used. Pruning on that
  // was unsound.) A face not built yet counts its usable apices, as many as
  // its candidates or more: when it would be chosen it is built and the choice
  // made again, so the face chosen is built, and no built face has fewer
  // candidates nor any other face fewer usable apices.
  int choose_face(LevelSet& conflict, int* dead) {
    for (;;) {
      int best = -1, best_count = 0;
      double best_top = 0;  // the chosen face's best candidate quality
      std::uint64_t best_key = 0;
      for (const internal::Front::ActiveFace& active : front_.active_faces()) {
        const int s = active.slot;
        const FrontFace& f = front_.face(s);
        // Counting past the best face's count cannot make this face the best.
        const int enough = best < 0 ? std::numeric_limits<int>::max() : best_count;
        int count = 0;
        double top = 0;
        for (const Candidate& c : f.built ? f.candidates : f.usable) {
          if (c.quality <= bound_) break;
          if (!c.alive) continue;
          if (count++ == 0) top = c.quality;
          if (count > enough) break;
        }
        if (count == 0) {
          add_reasons(f, conflict);
          *dead = s;
          return -1;
        }
        // Fewest candidates; among equals the face whose best tet is worst (the
        // bottleneck of branch and bound); then the key, for determinism.
        const bool better =
            options_.fail_first
                ? best < 0 || count < best_count ||
                      (count == best_count &&
                       (top < best_top || (top == best_top && f.key < best_key)))
                : best < 0;
        if (better) best = s, best_count = count, best_top = top, best_key = f.key;
      }
      if (best < 0 || front_.face(best).built) return best;
      front_.build(best, bound_);
    }
  }

  // Why face f lacks candidates: its creation, what blocked apices then, and
  // the placements that killed candidates still above the bound.
  void add_reasons(const FrontFace& f, LevelSet& conflict) const {
    conflict.add(f.created_level);
    if (!f.built) return;  // only the bound excluded its usable apices
    if (f.blocked_by_all) conflict.add_all_up_to(f.built_level);
    for (int l : f.blockers) conflict.add(l);
    for (const Candidate& c : f.candidates) {
      if (c.quality <= bound_) break;
      if (!c.alive) conflict.add(c.killed_level);
    }
  }

  // The order in which expand tries the candidates of face `slot` at
  // `depth`: by a hash of the seed, the face and the apex (in the high half
  // of each entry; the candidate's index in the low half breaks ties), so the
  // same search with the same seed tries them in the same order.
  const std::uint64_t* shuffled_order(int depth, int slot, std::size_t count) {
    if (static_cast<int>(orders_.size()) <= depth) orders_.resize(depth + 1);
    std::vector<std::uint64_t>& order = orders_[depth];
    order.resize(count);
    const FrontFace& f = front_.face(slot);
    std::uint64_t face_key = options_.order_seed;
    for (Index v : f.v) face_key = internal::mix64(face_key ^ static_cast<std::uint32_t>(v));
    for (std::uint32_t i = 0; i < count; ++i) {
      const std::uint64_t key =
          internal::mix64(face_key ^ static_cast<std::uint32_t>(f.candidates[i].apex));
      order[i] = (key & ~std::uint64_t{0xffffffff}) | i;
    }
    std::sort(order.begin(), order.end());
    return order.data();
  }

  LevelSet& conflict_set(int depth) {
    if (static_cast<int>(conflicts_.size()) <= depth) conflicts_.resize(depth + 1);
    return conflicts_[depth];
  }

  void record_fill() {
    const auto& placed = front_.placed();
    double worst = std::numeric_limits<double>::infinity(), sum = 0;
    for (const auto& p : placed) worst = std::min(worst, p.quality), sum += p.quality;
    if (!found_) first_fill_nodes_ = nodes_;
    found_ = true;
    best_min_ = worst;
    best_mean_ = sum / static_cast<double>(placed.size());
    best_tets_.clear();
    for (const auto& p : placed) {
      Tet t = geometry_.canonical_order(p.tet[0], p.tet[1], p.tet[2], p.tet[3]);
      for (Index& v : t) v = problem_.global[v];
      best_tets_.push_back(t);
    }
    // Branch and bound: from now on only strictly better worst elements count.
    bound_ = std::max(bound_, worst);
    proven_ = worst >= root_upper_bound_;
  }

  // Searches the completions of the current front, `depth` tets placed so far
  // with worst quality `path_worst`. When exhausted, conflict_set(depth) holds
  // the placements the failure depends on.
  Outcome expand(int depth, double path_worst) {
    conflict_set(depth + 1);  // sized now: references below are not moved by a resize
    conflict_set(depth).clear();
    if (front_.active_count() == 0) {
      // Empty tets covering the cavity use every interior point; checked
      // anyway, as the contract promises it.
      for (Index v : problem_.free_points)
        if (front_.uses(v) == 0) {
          conflict_set(depth).add_all_up_to(depth);
          return Outcome::exhausted;
        }
      record_fill();
      conflict_set(depth).add_all_up_to(depth);
      restart_pending_ = true;
      improved_at_node_ = nodes_;
      return options_.optimize && !proven_ ? Outcome::exhausted : Outcome::stopped;
    }
    int dead = -1;
    const int slot = choose_face(conflict_set(depth), &dead);
    if (slot < 0) {
      if (depth == 0) root_dead_ = dead;
      return Outcome::exhausted;
    }
    {
      const FrontFace& f = front_.face(slot);
      LevelSet& conflict = conflict_set(depth);
      conflict.add(f.created_level);
      if (f.blocked_by_all) conflict.add_all_up_to(f.built_level);
      for (int l : f.blockers) conflict.add(l);
    }
    const std::size_t candidate_count = front_.face(slot).candidates.size();
    const std::uint64_t* order =
        shuffled_ ? shuffled_order(depth, slot, candidate_count) : nullptr;
    for (std::size_t i = 0; i < candidate_count; ++i) {
      // No fill through this node beats the incumbent any more.
      if (path_worst <= bound_) {
        conflict_set(depth).add_all_up_to(depth);
        break;
      }
      // Re-read each time: the face pool may have grown and moved meanwhile.
      const Candidate c =
          front_.face(slot).candidates[order != nullptr ? static_cast<std::uint32_t>(order[i]) : i];
      // Best first, and the bound may have risen. (A shuffled order never gets
      // here: without optimize the bound stays below every listed candidate.)
      if (c.quality <= bound_) break;
      if (!c.alive) {
        conflict_set(depth).add(c.killed_level);
        continue;
      }
      if (out_of_budget()) {
        if (!probe_cut_) budget_hit_ = true;
        return Outcome::stopped;
      }
      if (probe_due()) {
        probing_ = false;
        probe_now_ = true;
        return Outcome::restart;
      }
      if (restart_due()) {
        restart_pending_ = false;
        return Outcome::restart;
      }
      const bool backtracked = !found_ && nodes_ - depth > kLazyBacktracks;
      if (!eager_due_ && (nodes_ >= lazy_nodes_ || backtracked)) {
        eager_due_ = true;
        return Outcome::restart;
      }
      ++nodes_;
      front_.place(slot, c.apex, c.quality);
      const std::uint64_t hash = front_.hash(), check = front_.check();
      const double child_worst = std::min(path_worst, c.quality);
      const int child = depth + 1;
      Outcome outcome = Outcome::exhausted;
      const bool known_dead =
          options_.transposition_table && dead_states_.dead(hash, check, bound_);
      if (known_dead) {
        conflict_set(child).clear();
        conflict_set(child).add_all_up_to(child);
      } else {
        int failed = -1;
        front_.set_lazy_new_faces(first_descent_);
        if (front_.refresh(bound_, &failed)) {
          outcome = expand(child, child_worst);
        } else {
          conflict_set(child).clear();
          add_reasons(front_.face(failed), conflict_set(child));
        }
        // Exhausted with the path still better than the bound: no completion of
        // this front has every quality above the bound. (When the path itself
        // fell to the bound, a good completion may exist: it was the incumbent.)
        if (outcome == Outcome::exhausted && options_.transposition_table &&
            child_worst > bound_)
          dead_states_.insert(hash, check, bound_);
      }
      front_.undo();
      first_descent_ = false;  // a backtrack (or the end of a fill's descent)
      if (outcome != Outcome::exhausted) return outcome;
      if (options_.backjumping && !conflict_set(child).has(child)) {
        // The failure does not depend on this placement: its siblings fail too.
        conflict_set(depth).assign(conflict_set(child));
        return Outcome::exhausted;
      }
      conflict_set(depth).merge_except(conflict_set(child), child);
    }
    return Outcome::exhausted;
  }

  const internal::CavityProblem& problem_;
  const CavityOptions& options_;
  internal::CavityGeometry& geometry_;
  internal::Front& front_;
  internal::DeadStates& dead_states_;
  std::vector<LevelSet>& conflicts_;  // by depth
  std::vector<std::vector<std::uint64_t>>& orders_;  // by depth
  // options.order_seed: candidates in a pseudo-random order (a first fill
  // only: branch and bound relies on the lists being best first).
  const bool shuffled_;
  double bound_;
  double root_upper_bound_ = std::numeric_limits<double>::infinity();
  bool proven_ = false;  // the incumbent reached the root upper bound
  std::int64_t nodes_ = 0;
  bool found_ = false, budget_hit_ = false;
  int root_dead_ = -1;  // a face of the initial front found without candidates
  // Lazy builds (Front::start) save most of a first fill's work, which takes
  // about as many placements as the cavity has faces and little backtracking.
  // A search that backtracks before its first fill needs the dead faces that
  // only built lists reveal (the root's often prove a cavity infeasible at
  // once), so after a few dozen placements undone it goes back to the root and
  // builds every face; so does any search past many placements per face.
  // Branch and bound after the first fill stays lazy that long: on
  // bench/cavity.py's cavities of <= 40 points, median 3.7 -> 2.6 ms, p99
  // 40 -> 33 ms; the cap keeps large cavities from long lazy searches (its
  // 140-200 face cavities: median 68 ms without it, 34 ms with it). (Lazy
  // throughout, a 320k-triangle surface took 100 s to recover instead of 4.6 s.)
  static constexpr std::int64_t kLazyNodesPerFace = 16;
  static constexpr std::int64_t kLazyNodesMax = 512;
  static constexpr std::int64_t kLazyBacktracks = 32;
  std::int64_t lazy_nodes_ = 0;
  static constexpr int kMaxProbes = 4;
  // The top probes: how many, how far up the gap, nodes each (per shell face).
  static constexpr int kTopProbes = 4;
  static constexpr double kTopProbeRise = 0.8;
  static constexpr std::int64_t kTopProbeNodesPerFace = 3;
  bool probing_ = false;          // probes may still come (once per search)
  bool probe_now_ = false;        // the descent stopped for them
  std::int64_t first_fill_nodes_ = 0;
  std::int64_t probe_limit_ = 0;  // a probe's node limit (0: none)
  bool probe_cut_ = false;        // the probe, not the search, ran out of nodes
  // Until the first backtrack (or fill), the faces placements make are left
  // unbuilt, like the initial front's: most searches reach their first fill
  // without backtracking, and a face that a neighbour's tet closes before it
  // is chosen never needs its candidates (bench/cavity.py's median for <= 40
  // points 2.55 -> 2.05 ms, with the same optima; recovery 3-11% faster).
  // Unbuilt for the whole search, some hard searches lost their pruning: a
  // 320k-triangle surface then left two faces unrecovered.
  bool first_descent_ = true;
  bool eager_due_ = false;  // every face is to be built at the root
  bool built_all_ = false;
  bool restart_pending_ = false;  // an improvement since the last restart
  std::int64_t improved_at_node_ = 0;
  std::vector<Tet> best_tets_;
  double best_min_ = 0, best_mean_ = 0;
  std::chrono::steady_clock::time_point start_time_;
};

}  // namespace

namespace {

CavityResult fill(PointsView points, const std::vector<Tri>& shell,
                  const std::vector<Tri>& constraints, const std::vector<Index>& free_points,
                  const CavityOptions& options, bool shell_of_mesh) {
  // Only tets come out, and quality is scale-free: the problem's scaled copy of
  // the cavity's points changes nothing.
  thread_local Workspace ws;
  internal::make_cavity_problem(points, shell, constraints, free_points, ws.problem,
                                shell_of_mesh);
  return Search(ws, options).run();
}

}  // namespace

CavityResult fill_cavity(PointsView points, const std::vector<Tri>& shell,
                         const std::vector<Tri>& constraints, const std::vector<Index>& free_points,
                         const CavityOptions& options) {
  return fill(points, shell, constraints, free_points, options, false);
}

CavityResult internal::fill_mesh_cavity(PointsView points, const std::vector<Tri>& shell,
                                        const std::vector<Tri>& constraints,
                                        const std::vector<Index>& free_points,
                                        const CavityOptions& options) {
  return fill(points, shell, constraints, free_points, options, true);
}

}  // namespace lastresort
