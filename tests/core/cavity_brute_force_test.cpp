// fill_cavity's optimum against an independent oracle: every tetrahedralization
// of a small cavity (at most 8 points) enumerated as a set of pairwise
// interior-disjoint empty positive tets whose exact volumes sum to the cavity's
// and whose faces match up (boundary = the shell, constraints on both sides).
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bitset>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <set>

#include "cavity_test_check.h"
#include "cavity_test_shapes.h"
#include "lastresort/cavity_search.h"
#include "lastresort/quality.h"

namespace lastresort {
namespace {

using cavity_test::Cavity;
// Doubles are dyadic rationals: scaled by a common power of two they are exact
// integers, so the oracle computes in mpz (no gcd normalization of rationals).
using Q3 = std::array<mpz_class, 3>;
using Exact = mpz_class;

int lowest_exponent(const std::vector<Point>& points) {
  int lowest = 0;
  for (const Point& p : points)
    for (double x : p)
      if (x != 0) {
        int e;
        std::frexp(x, &e);
        lowest = std::min(lowest, e - 53);
      }
  return lowest;
}

Exact scaled(double x, int lowest) {
  int e;
  const double f = std::frexp(x, &e);
  // x = m·2^(e-53) with the integer m = f·2^53.
  mpz_class m(std::ldexp(f, 53));
  mpz_class r;
  mpz_mul_2exp(r.get_mpz_t(), m.get_mpz_t(), static_cast<mp_bitcnt_t>(e - 53 - lowest));
  return r;
}
Q3 sub(const Q3& a, const Q3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Q3 cross(const Q3& a, const Q3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Exact dot(const Q3& a, const Q3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Exact det(const Q3& a, const Q3& b, const Q3& c, const Q3& d) {
  return dot(sub(b, a), cross(sub(c, a), sub(d, a)));
}

struct OracleTet {
  Tet t;  // canonical order: sorted ids, first two swapped if needed to be positive
  std::array<Q3, 4> p;
  std::array<Q3, 4> normals;  // of the faces
  std::array<Q3, 6> edges;
  std::array<double, 6> box;  // lo xyz, hi xyz (exact input coordinates)
  Exact volume6;
  double quality;
};

constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// Weak separation of the two vertex sets along an axis.
bool separates(const OracleTet& a, const OracleTet& b, const Q3& ax) {
  if (sgn(ax[0]) == 0 && sgn(ax[1]) == 0 && sgn(ax[2]) == 0) return false;
  Exact amin = dot(a.p[0], ax), amax = amin, bmin = dot(b.p[0], ax), bmax = bmin;
  for (int i = 1; i < 4; ++i) {
    const Exact x = dot(a.p[i], ax), y = dot(b.p[i], ax);
    if (x < amin) amin = x;
    if (x > amax) amax = x;
    if (y < bmin) bmin = y;
    if (y > bmax) bmax = y;
  }
  return amax <= bmin || bmax <= amin;
}

// Open interiors of two positive tets are disjoint iff some separating axis
// (a face normal of either, or a cross product of two edges) weakly separates them.
bool interiors_disjoint(const OracleTet& a, const OracleTet& b) {
  for (int k = 0; k < 3; ++k)
    if (a.box[3 + k] <= b.box[k] || b.box[3 + k] <= a.box[k]) return true;
  for (const OracleTet* t : {&a, &b})
    for (const Q3& n : t->normals)
      if (separates(a, b, n)) return true;
  for (const Q3& e : a.edges)
    for (const Q3& g : b.edges)
      if (separates(a, b, cross(e, g))) return true;
  return false;
}

constexpr std::size_t kMaxTets = 128;  // C(8,4) = 70 at most
using Bits = std::bitset<kMaxTets>;

class Oracle {
 public:
  explicit Oracle(const Cavity& c) : c_(c), lowest_(lowest_exponent(c.points)) {
    std::set<Index> vs(c.free_points.begin(), c.free_points.end());
    for (const auto* list : {&c.shell, &c.constraints})
      for (const Tri& t : *list) vs.insert(t.begin(), t.end());
    const std::vector<Index> v(vs.begin(), vs.end());
    for (const Tri& t : c.shell) {
      const Q3 o{0, 0, 0};
      cavity_volume6_ += det(o, exact(c.points[t[0]]), exact(c.points[t[1]]), exact(c.points[t[2]]));
    }
    const int n = static_cast<int>(v.size());
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        for (int k = j + 1; k < n; ++k)
          for (int l = k + 1; l < n; ++l) add_if_usable({v[i], v[j], v[k], v[l]}, v);
    EXPECT_LE(tets_.size(), kMaxTets);
    compatible_.resize(tets_.size());
    for (std::size_t a = 0; a < tets_.size(); ++a)
      for (std::size_t b = a + 1; b < tets_.size(); ++b)
        if (interiors_disjoint(tets_[a], tets_[b])) compatible_[a].set(b), compatible_[b].set(a);
    // For each shell triangle, the tets having it as a face in its orientation.
    for (const Tri& t : c.shell) {
      Bits mask;
      for (std::size_t i = 0; i < tets_.size(); ++i)
        for (const auto& lf : kTetFaces) {
          const Tet& u = tets_[i].t;
          if (cavity_test::rotated({u[lf[0]], u[lf[1]], u[lf[2]]}) == cavity_test::rotated(t))
            mask.set(i);
        }
      shell_masks_.push_back(mask);
    }
    volume_ = cavity_volume6_.get_d();  // scaled like the tet volumes; only compared to them
  }

  // Max over tetrahedralizations of the worst tet quality, or none.
  std::optional<double> best_worst() {
    Bits all;
    for (std::size_t i = 0; i < tets_.size(); ++i) all.set(i);
    enumerate(all, Bits(), 0.0);
    return best_;
  }
  std::size_t tilings() const { return tilings_; }

 private:
  void add_if_usable(Tet t, const std::vector<Index>& vertices) {
    OracleTet o;
    for (int i = 0; i < 4; ++i) o.p[i] = exact(c_.points[t[i]]);
    Exact d = det(o.p[0], o.p[1], o.p[2], o.p[3]);
    if (sgn(d) == 0) return;
    if (sgn(d) < 0) {
      std::swap(t[0], t[1]);
      std::swap(o.p[0], o.p[1]);
      d = -d;
    }
    o.t = t;
    o.volume6 = d;
    for (int f = 0; f < 4; ++f) {
      const auto& lf = kTetFaces[f];
      o.normals[f] = cross(sub(o.p[lf[1]], o.p[lf[0]]), sub(o.p[lf[2]], o.p[lf[0]]));
    }
    for (int e = 0; e < 6; ++e) o.edges[e] = sub(o.p[kEdges[e][1]], o.p[kEdges[e][0]]);
    for (int k = 0; k < 3; ++k) {
      o.box[k] = o.box[3 + k] = c_.points[t[0]][k];
      for (int i = 1; i < 4; ++i) {
        o.box[k] = std::min(o.box[k], c_.points[t[i]][k]);
        o.box[3 + k] = std::max(o.box[3 + k], c_.points[t[i]][k]);
      }
    }
    const auto& P = c_.points;
    o.quality = tet_quality(P[t[0]].data(), P[t[1]].data(), P[t[2]].data(), P[t[3]].data());
    if (!(o.quality > 0)) return;
    for (Index v : vertices) {  // empty: no other cavity vertex in the closed tet
      if (std::find(t.begin(), t.end(), v) != t.end()) continue;
      const Q3 x = exact(P[v]);
      bool inside = true;
      for (int f = 0; f < 4 && inside; ++f) {
        std::array<Q3, 4> q = o.p;
        q[f] = x;
        inside = sgn(det(q[0], q[1], q[2], q[3])) >= 0;
      }
      if (inside) return;
    }
    tets_.push_back(o);
  }

  bool faces_match(const Bits& chosen) const {
    std::map<Tri, int> faces;
    for (std::size_t i = 0; i < tets_.size(); ++i)
      if (chosen[i])
        for (const auto& lf : kTetFaces) {
        const Tet& t = tets_[i].t;
        ++faces[cavity_test::rotated({t[lf[0]], t[lf[1]], t[lf[2]]})];
      }
    std::set<Tri> shell;
    for (const Tri& t : c_.shell) shell.insert(cavity_test::rotated(t));
    for (const auto& [f, count] : faces) {
      if (count != 1) return false;
      if (!faces.count(cavity_test::rotated({f[0], f[2], f[1]})) && !shell.count(f)) return false;
    }
    for (const Tri& t : c_.shell)
      if (!faces.count(cavity_test::rotated(t))) return false;
    for (const Tri& t : c_.constraints)
      if (!faces.count(cavity_test::rotated(t)) ||
          !faces.count(cavity_test::rotated({t[0], t[2], t[1]})))
        return false;
    return true;
  }

  // Include/exclude over the lowest still-available tet. `available`: tets
  // interior-disjoint from every chosen one and not yet decided. The float
  // volumes only prune (with a wide margin); tilings are confirmed exactly.
  void enumerate(const Bits& available, const Bits& chosen, double volume) {
    for (const Bits& m : shell_masks_)
      if (((chosen | available) & m).none()) return;  // a shell triangle left uncovered
    double reachable = volume;
    for (std::size_t i = 0; i < tets_.size(); ++i)
      if (available[i]) reachable += tets_[i].volume6.get_d();
    if (reachable < volume_ * (1 - 1e-9)) return;
    if (volume > volume_ * (1 - 1e-9)) {
      Exact exact_volume = 0;
      for (std::size_t i = 0; i < tets_.size(); ++i)
        if (chosen[i]) exact_volume += tets_[i].volume6;
      if (exact_volume == cavity_volume6_) {
        if (faces_match(chosen)) {
          ++tilings_;
          double worst = 2;
          for (std::size_t i = 0; i < tets_.size(); ++i)
            if (chosen[i]) worst = std::min(worst, tets_[i].quality);
          if (!best_ || worst > *best_) best_ = worst;
        }
        return;  // any further tet would exceed the volume
      }
    }
    std::size_t i = 0;
    while (i < tets_.size() && !available[i]) ++i;
    if (i == tets_.size()) return;
    Bits rest = available;
    rest.reset(i);
    Bits with = chosen;
    with.set(i);
    enumerate(rest & compatible_[i], with, volume + tets_[i].volume6.get_d());
    enumerate(rest, chosen, volume);
  }

  const Cavity& c_;
  Q3 exact(const Point& p) const {
    return {scaled(p[0], lowest_), scaled(p[1], lowest_), scaled(p[2], lowest_)};
  }
  int lowest_;
  Exact cavity_volume6_ = 0;
  std::vector<OracleTet> tets_;
  std::vector<Bits> compatible_;
  std::vector<Bits> shell_masks_;
  double volume_ = 0;
  std::optional<double> best_;
  std::size_t tilings_ = 0;
};

void expect_matches_oracle(const Cavity& c, const std::string& name) {
  SCOPED_TRACE(name);
  Oracle oracle(c);
  const std::optional<double> best = oracle.best_worst();
  CavityOptions o;
  o.node_budget = 0;  // unlimited: the answer must be proven
  for (int variant : {3, 2, 1}) {  // table and backjumping on/off
    const bool tt = variant & 1;
    o.transposition_table = tt;
    o.backjumping = variant & 2;
    const CavityResult r = fill_cavity(view(c.points), c.shell, c.constraints, c.free_points, o);
    if (!best) {
      EXPECT_EQ(r.status, CavityStatus::infeasible) << "the oracle found no tetrahedralization";
      continue;
    }
    EXPECT_EQ(r.status, CavityStatus::optimal) << oracle.tilings() << " tilings exist";
    cavity_test::expect_valid_fill(c, r);
    EXPECT_EQ(r.min_quality, *best) << "tt " << tt;
  }
}

// Random points in a cube: the hull is the shell; the (at most one) point not
// on the hull is a free point.
std::optional<Cavity> random_small_hull(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Cavity c;
  for (int i = 0; i < n; ++i) c.points.push_back({u(rng), u(rng), u(rng)});
  c.shell = cavity_test::brute_force_hull(c.points);
  std::set<Index> on_hull;
  for (const Tri& t : c.shell) on_hull.insert(t.begin(), t.end());
  for (Index i = 0; i < n; ++i)
    if (!on_hull.count(i)) c.free_points.push_back(i);
  if (c.free_points.size() > 1 || c.shell.size() < 4) return std::nullopt;
  return c;
}

TEST(CavityBruteForce, SmallConvexHullsMatchTheOracle) {
  std::mt19937 rng(424242);
  int checked = 0, with_free = 0;
  while (checked < 24) {
    const int n = 5 + checked % 4;
    const auto c = random_small_hull(n, rng);
    if (!c) continue;
    with_free += !c->free_points.empty();
    expect_matches_oracle(*c, "hull #" + std::to_string(checked) + " of " + std::to_string(n));
    ++checked;
  }
  EXPECT_GE(with_free, 3);
}

TEST(CavityBruteForce, SmallNonConvexPolyhedraMatchTheOracle) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 12; ++trial) {
    // 8 points, 12 faces, star-shaped but not convex for large jitter.
    const Cavity c = cavity_test::star_shaped(3, 3, 0.45, false, rng);
    expect_matches_oracle(c, "star #" + std::to_string(trial));
  }
  for (int trial = 0; trial < 6; ++trial) {
    // Bipyramids over a pentagon (7 points) with the kernel point as free point.
    const Cavity c = cavity_test::star_shaped(2, 5, 0.4, true, rng);
    expect_matches_oracle(c, "bipyramid #" + std::to_string(trial));
  }
  expect_matches_oracle(cavity_test::twisted_prism(M_PI / 6), "Schonhardt");
  expect_matches_oracle(cavity_test::twisted_prism(0.4, false), "twisted prism");
  expect_matches_oracle(cavity_test::twisted_prism(-0.5), "convex twisted prism");
  expect_matches_oracle(cavity_test::unit_cube(), "cube");
}

TEST(CavityBruteForce, ConstrainedOctahedronMatchesTheOracle) {
  Cavity c;
  c.points = {{1, 0, 0}, {0, 1.1, 0}, {-1, 0, 0}, {0, -0.9, 0}, {0.1, 0, 1}, {0, 0.2, -1}};
  for (int i = 0; i < 4; ++i) {
    const Index a = i, b = (i + 1) % 4;
    c.shell.push_back({a, b, 4});
    c.shell.push_back({b, a, 5});
  }
  expect_matches_oracle(c, "octahedron");
  c.constraints = {{0, 1, 2}, {0, 2, 3}};
  expect_matches_oracle(c, "octahedron with a wall");
}

}  // namespace
}  // namespace lastresort
