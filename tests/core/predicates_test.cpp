// Exact predicates against a GMP rational oracle, on random, near-degenerate
// and exactly degenerate (lattice) inputs.
#include "lastresort/predicates.h"

#include "internal/predicates_inline.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace lastresort {
namespace {

using P3 = std::array<double, 3>;

int sign_q(const mpq_class& q) { return mpq_sgn(q.get_mpq_t()); }

mpq_class det3(const mpq_class m[3][3]) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

int oracle_orient3d(const P3& a, const P3& b, const P3& c, const P3& d) {
  mpq_class m[3][3];
  for (int k = 0; k < 3; ++k) {
    m[0][k] = mpq_class(b[k]) - mpq_class(a[k]);
    m[1][k] = mpq_class(c[k]) - mpq_class(a[k]);
    m[2][k] = mpq_class(d[k]) - mpq_class(a[k]);
  }
  return sign_q(det3(m));
}

int oracle_orient2d(const double* a, const double* b, const double* c) {
  const mpq_class d = (mpq_class(b[0]) - a[0]) * (mpq_class(c[1]) - a[1]) -
                      (mpq_class(b[1]) - a[1]) * (mpq_class(c[0]) - a[0]);
  return sign_q(d);
}

// +1 when e is inside the circumsphere of a positive tet (a,b,c,d), via the
// 4x4 determinant of rows (p - e, |p - e|^2).
int oracle_insphere(const P3& a, const P3& b, const P3& c, const P3& d, const P3& e) {
  const P3* p[4] = {&a, &b, &c, &d};
  mpq_class m[4][4];
  for (int i = 0; i < 4; ++i) {
    mpq_class lift = 0;
    for (int k = 0; k < 3; ++k) {
      m[i][k] = mpq_class((*p[i])[k]) - mpq_class(e[k]);
      lift += m[i][k] * m[i][k];
    }
    m[i][3] = lift;
  }
  // Laplace expansion along the lift column.
  mpq_class det = 0;
  for (int i = 0; i < 4; ++i) {
    mpq_class minor[3][3];
    for (int r = 0, rr = 0; r < 4; ++r) {
      if (r == i) continue;
      for (int k = 0; k < 3; ++k) minor[rr][k] = m[r][k];
      ++rr;
    }
    const mpq_class term = m[i][3] * det3(minor);
    if ((i + 3) % 2 == 0)
      det += term;
    else
      det -= term;
  }
  return -sign_q(det);
}

std::uint64_t announce_seed(std::uint64_t seed) {
  std::printf("[ seed     ] %llu\n", static_cast<unsigned long long>(seed));
  return seed;
}

// Small-integer lattice scaled by a factor that is not a power of two, so the
// coordinates are not exact multiples and the filter often fails.
P3 lattice_point(std::mt19937_64& rng, int range, double factor) {
  std::uniform_int_distribution<int> dist(-range, range);
  return {dist(rng) * factor, dist(rng) * factor, dist(rng) * factor};
}

P3 random_point(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  return {dist(rng), dist(rng), dist(rng)};
}

TEST(Predicates, Orient3dBasicConvention) {
  const P3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0, 0, 1}, e{0, 0, -1}, f{3, 7, 0};
  EXPECT_EQ(orient3d(a.data(), b.data(), c.data(), d.data()), 1);
  EXPECT_EQ(orient3d(a.data(), b.data(), c.data(), e.data()), -1);
  EXPECT_EQ(orient3d(a.data(), b.data(), c.data(), f.data()), 0);
  EXPECT_EQ(orient3d(b.data(), a.data(), c.data(), d.data()), -1);
}

TEST(Predicates, Orient2dBasicConvention) {
  const double a[2] = {0, 0}, b[2] = {1, 0}, c[2] = {0, 1}, d[2] = {2, 0};
  EXPECT_EQ(orient2d(a, b, c), 1);
  EXPECT_EQ(orient2d(a, c, b), -1);
  EXPECT_EQ(orient2d(a, b, d), 0);
}

TEST(Predicates, Orient2dProjectedConvention) {
  // Triangle with normal +axis must be +1 for each axis.
  for (int axis = 0; axis < 3; ++axis) {
    P3 a{0, 0, 0}, b{0, 0, 0}, c{0, 0, 0};
    b[(axis + 1) % 3] = 1;
    c[(axis + 2) % 3] = 1;
    EXPECT_EQ(orient2d_projected(a.data(), b.data(), c.data(), axis), 1) << axis;
    EXPECT_EQ(orient2d_projected(a.data(), c.data(), b.data(), axis), -1) << axis;
    EXPECT_EQ(dominant_axis(a.data(), b.data(), c.data()), axis);
  }
}

TEST(Predicates, InsphereBasicConvention) {
  const P3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0, 0, 1};
  const P3 inside{0.25, 0.25, 0.25}, outside{2, 2, 2}, on{1, 1, 0};
  EXPECT_EQ(insphere(a.data(), b.data(), c.data(), d.data(), inside.data()), 1);
  EXPECT_EQ(insphere(a.data(), b.data(), c.data(), d.data(), outside.data()), -1);
  EXPECT_EQ(insphere(a.data(), b.data(), c.data(), d.data(), on.data()), 0);
  // Negative tet flips the sign.
  EXPECT_EQ(insphere(b.data(), a.data(), c.data(), d.data(), inside.data()), -1);
}

TEST(Predicates, RandomAgainstOracle) {
  std::mt19937_64 rng(announce_seed(0x5eed0001));
  for (int it = 0; it < 2000; ++it) {
    const P3 a = random_point(rng), b = random_point(rng), c = random_point(rng),
             d = random_point(rng), e = random_point(rng);
    ASSERT_EQ(orient3d(a.data(), b.data(), c.data(), d.data()), oracle_orient3d(a, b, c, d));
    ASSERT_EQ(insphere(a.data(), b.data(), c.data(), d.data(), e.data()),
              oracle_insphere(a, b, c, d, e));
    ASSERT_EQ(orient2d(a.data(), b.data(), c.data()),
              oracle_orient2d(a.data(), b.data(), c.data()));
  }
}

TEST(Predicates, LatticeAgainstOracle) {
  std::mt19937_64 rng(announce_seed(0x5eed0002));
  const double factors[] = {0.1, 1.0 / 3.0, 0.7071067811865476, 1e-3 * 3.14159, 12345.678};
  for (double f : factors) {
    for (int it = 0; it < 3000; ++it) {
      const int range = it % 2 == 0 ? 2 : 5;
      const P3 a = lattice_point(rng, range, f), b = lattice_point(rng, range, f),
               c = lattice_point(rng, range, f), d = lattice_point(rng, range, f),
               e = lattice_point(rng, range, f);
      ASSERT_EQ(orient3d(a.data(), b.data(), c.data(), d.data()), oracle_orient3d(a, b, c, d));
      ASSERT_EQ(insphere(a.data(), b.data(), c.data(), d.data(), e.data()),
                oracle_insphere(a, b, c, d, e));
      ASSERT_EQ(orient2d(a.data(), b.data(), c.data()),
                oracle_orient2d(a.data(), b.data(), c.data()));
      for (int axis = 0; axis < 3; ++axis) {
        const int i = (axis + 1) % 3, j = (axis + 2) % 3;
        const double pa[2] = {a[i], a[j]}, pb[2] = {b[i], b[j]}, pc[2] = {c[i], c[j]};
        ASSERT_EQ(orient2d_projected(a.data(), b.data(), c.data(), axis),
                  oracle_orient2d(pa, pb, pc));
      }
    }
  }
}

// Points on a plane (computed in floating point, so within rounding of it),
// then moved off it by a relative 2^-40..2^-50: the filter must fail often.
TEST(Predicates, NearDegenerateAgainstOracle) {
  std::mt19937_64 rng(announce_seed(0x5eed0003));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(40, 50);
  const auto before = predicate_counters();
  for (int it = 0; it < 3000; ++it) {
    const P3 a = random_point(rng), b = random_point(rng), c = random_point(rng);
    const double s = unit(rng), t = unit(rng);
    P3 d, e;
    for (int k = 0; k < 3; ++k) d[k] = a[k] + s * (b[k] - a[k]) + t * (c[k] - a[k]);
    if (it % 3 != 0)
      for (int k = 0; k < 3; ++k) d[k] += std::ldexp(unit(rng), -expo(rng));
    // e on the circumsphere of a unit-sphere tet, perturbed.
    P3 q[4];
    for (auto& p : q) {
      const P3 r = random_point(rng);
      const double n = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      for (int k = 0; k < 3; ++k) p[k] = r[k] / n;
    }
    const P3 r = random_point(rng);
    const double n = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    for (int k = 0; k < 3; ++k) e[k] = r[k] / n * (1.0 + (it % 2 ? std::ldexp(unit(rng), -expo(rng)) : 0.0));
    ASSERT_EQ(orient3d(a.data(), b.data(), c.data(), d.data()), oracle_orient3d(a, b, c, d));
    ASSERT_EQ(insphere(q[0].data(), q[1].data(), q[2].data(), q[3].data(), e.data()),
              oracle_insphere(q[0], q[1], q[2], q[3], e));
  }
  const auto after = predicate_counters();
  EXPECT_GT(after.orient3d_exact - before.orient3d_exact, 500);
  EXPECT_GT(after.insphere_exact - before.insphere_exact, 500);
}

TEST(Predicates, ExactPathExercisedOnDegenerateInput) {
  const P3 a{0.1, 0.2, 0.3}, b{1.1, 0.2, 0.3}, c{0.1, 1.2, 0.3}, d{0.7, 0.9, 0.3};
  const auto before = predicate_counters();
  EXPECT_EQ(orient3d(a.data(), b.data(), c.data(), d.data()), 0);
  const P3 s0{3, 0, 0}, s1{0, 3, 0}, s2{0, 0, 3}, s3{-3, 0, 0}, s4{2, 2, 1};  // |p| = 3
  EXPECT_EQ(insphere(s0.data(), s1.data(), s2.data(), s3.data(), s4.data()), 0);
  const auto after = predicate_counters();
  EXPECT_EQ(after.orient3d_exact - before.orient3d_exact, 1);
  EXPECT_EQ(after.insphere_exact - before.insphere_exact, 1);
  EXPECT_EQ(after.orient3d_calls - before.orient3d_calls, 1);
  EXPECT_EQ(after.insphere_calls - before.insphere_calls, 1);
}

int permutation_sign(const std::array<int, 5>& p) {
  int inversions = 0;
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j) inversions += p[i] > p[j];
  return inversions % 2 ? -1 : 1;
}

// Oracle for the perturbed lifted determinant: D + sum_k (-1)^k eps^(N-id_k) C_k,
// with C_k = orient3d of the points other than k (exact, via mpq).
int oracle_insphere_sos(const P3* p[5], const Index ids[5]) {
  const int s = oracle_insphere(*p[0], *p[1], *p[2], *p[3], *p[4]);
  if (s != 0) return s;
  int order[5] = {0, 1, 2, 3, 4};
  std::sort(order, order + 5, [&](int x, int y) { return ids[x] > ids[y]; });
  for (int k : order) {
    const P3* o[4];
    for (int i = 0, m = 0; i < 5; ++i)
      if (i != k) o[m++] = p[i];
    const int c = oracle_orient3d(*o[0], *o[1], *o[2], *o[3]);
    if (c != 0) return (k % 2 == 0 ? 1 : -1) * -c;
  }
  return 0;
}

// Integer points with |p|^2 = 25 (exactly cospherical), shifted by a dyadic
// offset (exact) so that the filter cannot decide.
std::vector<P3> cospherical_points() {
  std::vector<P3> pts;
  for (int x = -5; x <= 5; ++x)
    for (int y = -5; y <= 5; ++y)
      for (int z = -5; z <= 5; ++z)
        if (x * x + y * y + z * z == 25) pts.push_back({x + 0.375, y - 1.25, z + 1024.5});
  return pts;
}

TEST(Predicates, InsphereSosConsistentOnCosphericalPoints) {
  const std::vector<P3> pts = cospherical_points();
  ASSERT_GT(pts.size(), 20u);
  std::mt19937_64 rng(announce_seed(0x5eed0004));
  std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
  int tested = 0;
  for (int it = 0; it < 400; ++it) {
    std::array<std::size_t, 5> idx;
    for (auto& i : idx) i = pick(rng);
    bool distinct = true;
    for (int i = 0; i < 5; ++i)
      for (int j = i + 1; j < 5; ++j) distinct &= idx[i] != idx[j];
    if (!distinct) continue;
    const P3* p[5];
    Index ids[5];
    for (int i = 0; i < 5; ++i) {
      p[i] = &pts[idx[i]];
      ids[i] = static_cast<Index>(idx[i]);
    }
    if (orient3d(p[0]->data(), p[1]->data(), p[2]->data(), p[3]->data()) == 0) continue;
    ++tested;
    const int base = insphere_sos(p[0]->data(), p[1]->data(), p[2]->data(), p[3]->data(),
                                  p[4]->data(), ids[0], ids[1], ids[2], ids[3], ids[4]);
    ASSERT_NE(base, 0);
    ASSERT_EQ(insphere(p[0]->data(), p[1]->data(), p[2]->data(), p[3]->data(), p[4]->data()), 0);
    ASSERT_EQ(base, oracle_insphere_sos(p, ids));
    // The perturbed lifted determinant is alternating in the five points:
    // every permutation whose first four points span a tet must agree.
    std::array<int, 5> perm = {0, 1, 2, 3, 4};
    do {
      const P3* q[5];
      Index qid[5];
      for (int i = 0; i < 5; ++i) {
        q[i] = p[perm[i]];
        qid[i] = ids[perm[i]];
      }
      if (orient3d(q[0]->data(), q[1]->data(), q[2]->data(), q[3]->data()) == 0) continue;
      const int s = insphere_sos(q[0]->data(), q[1]->data(), q[2]->data(), q[3]->data(),
                                 q[4]->data(), qid[0], qid[1], qid[2], qid[3], qid[4]);
      ASSERT_EQ(s, permutation_sign(perm) * base);
    } while (std::next_permutation(perm.begin(), perm.end()));
  }
  EXPECT_GT(tested, 100);
}

// On the 8 cospherical cube corners, the perturbed Delaunay condition picks
// exactly one of the two ways to split each bipyramid (a 2-3 flip pair): for
// tets abcd and abce (d, e on opposite sides of abc) e is outside abcd iff d
// is outside the oppositely oriented abce neighbour.
TEST(Predicates, InsphereSosFlipPairsAreConsistent) {
  std::vector<P3> cube;
  for (int i = 0; i < 8; ++i) cube.push_back({(i & 1) * 0.3, (i >> 1 & 1) * 0.3, (i >> 2) * 0.3});
  int pairs = 0;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b)
      for (int c = 0; c < 8; ++c)
        for (int d = 0; d < 8; ++d)
          for (int e = 0; e < 8; ++e) {
            const int ids[5] = {a, b, c, d, e};
            bool distinct = true;
            for (int i = 0; i < 5; ++i)
              for (int j = i + 1; j < 5; ++j) distinct &= ids[i] != ids[j];
            if (!distinct) continue;
            const double *pa = cube[a].data(), *pb = cube[b].data(), *pc = cube[c].data(),
                         *pd = cube[d].data(), *pe = cube[e].data();
            if (orient3d(pa, pb, pc, pd) <= 0 || orient3d(pb, pa, pc, pe) <= 0) continue;
            ++pairs;
            const int e_in_abcd = insphere_sos(pa, pb, pc, pd, pe, a, b, c, d, e);
            const int d_in_bace = insphere_sos(pb, pa, pc, pe, pd, b, a, c, e, d);
            ASSERT_NE(e_in_abcd, 0);
            ASSERT_EQ(e_in_abcd, d_in_bace);
          }
  EXPECT_GT(pairs, 100);
}

TEST(Predicates, PermutationAndTranslationInvariance) {
  std::mt19937_64 rng(announce_seed(0x5eed0005));
  std::uniform_int_distribution<int> shift(-8, 8);
  for (int it = 0; it < 2000; ++it) {
    const double f = it % 2 ? 0.1 : 1.0 / 7.0;
    P3 p[5];
    for (auto& q : p) q = lattice_point(rng, 3, f);
    const int o = orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data());
    // Even permutation keeps, odd flips the sign.
    ASSERT_EQ(orient3d(p[1].data(), p[2].data(), p[0].data(), p[3].data()), o);
    ASSERT_EQ(orient3d(p[1].data(), p[0].data(), p[2].data(), p[3].data()), -o);
    ASSERT_EQ(orient3d(p[0].data(), p[1].data(), p[3].data(), p[2].data()), -o);
    const int s = insphere(p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data());
    ASSERT_EQ(insphere(p[1].data(), p[0].data(), p[2].data(), p[3].data(), p[4].data()), -s);
    ASSERT_EQ(insphere(p[1].data(), p[2].data(), p[0].data(), p[3].data(), p[4].data()), s);
    // Integer lattice translated by a power of two stays exact.
    P3 t[5];
    const double dx = std::ldexp(1.0, shift(rng)), dy = -std::ldexp(1.0, shift(rng));
    for (int i = 0; i < 5; ++i) {
      t[i] = {std::round(p[i][0] / f) + dx, std::round(p[i][1] / f) + dy, std::round(p[i][2] / f)};
    }
    P3 u[5];
    for (int i = 0; i < 5; ++i) u[i] = {t[i][0] - dx, t[i][1] - dy, t[i][2]};
    ASSERT_EQ(orient3d(t[0].data(), t[1].data(), t[2].data(), t[3].data()),
              orient3d(u[0].data(), u[1].data(), u[2].data(), u[3].data()));
    ASSERT_EQ(insphere(t[0].data(), t[1].data(), t[2].data(), t[3].data(), t[4].data()),
              insphere(u[0].data(), u[1].data(), u[2].data(), u[3].data(), u[4].data()));
  }
}

TEST(Predicates, DominantAxisAgainstOracle) {
  std::mt19937_64 rng(announce_seed(0x5eed0006));
  for (int it = 0; it < 3000; ++it) {
    const double f = it % 3 == 0 ? 0.1 : 1.0;
    const P3 a = lattice_point(rng, 2, f), b = lattice_point(rng, 2, f), c = lattice_point(rng, 2, f);
    mpq_class n[3];
    for (int axis = 0; axis < 3; ++axis) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      n[axis] = abs((mpq_class(b[u]) - a[u]) * (mpq_class(c[v]) - a[v]) -
                    (mpq_class(b[v]) - a[v]) * (mpq_class(c[u]) - a[u]));
    }
    int best = 0;
    for (int k = 1; k < 3; ++k)
      if (n[k] > n[best]) best = k;
    const int got = dominant_axis(a.data(), b.data(), c.data());
    if (n[best] != 0) {
      ASSERT_EQ(got, best);
    } else {
      // Collinear: dropping `got` keeps the projected points apart (unless all equal).
      const int u = (got + 1) % 3, v = (got + 2) % 3;
      const bool projected_equal = a[u] == b[u] && a[u] == c[u] && a[v] == b[v] && a[v] == c[v];
      const bool all_equal = a == b && a == c;
      ASSERT_TRUE(!projected_equal || all_equal);
    }
  }
}

// Extremes of the documented range: scaling by a power of two keeps every
// sign (the determinants are homogeneous), and mixed exponents still agree
// with the oracle.
TEST(Predicates, ExtremeScalesAgainstOracle) {
  std::mt19937_64 rng(announce_seed(0x5eed0007));
  std::uniform_int_distribution<int> expo(-100, 90);
  std::uniform_real_distribution<double> mant(1.0, 2.0);
  std::uniform_int_distribution<int> coin(0, 1);
  for (int it = 0; it < 1500; ++it) {
    P3 p[5];
    const double f = it % 2 ? 0.1 : 1.0;
    for (auto& q : p) q = lattice_point(rng, 2, f);
    const int o = orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data());
    const int s = insphere(p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data());
    for (int scale : {-90, 90}) {
      P3 t[5];
      for (int i = 0; i < 5; ++i)
        for (int k = 0; k < 3; ++k) t[i][k] = std::ldexp(p[i][k], scale);
      ASSERT_EQ(orient3d(t[0].data(), t[1].data(), t[2].data(), t[3].data()), o);
      ASSERT_EQ(insphere(t[0].data(), t[1].data(), t[2].data(), t[3].data(), t[4].data()), s);
    }
    // Mixed magnitudes: each coordinate 0 or mantissa * 2^k, k in [-100, 90].
    P3 m[5];
    for (auto& q : m)
      for (auto& x : q)
        x = coin(rng) ? 0.0 : (coin(rng) ? 1 : -1) * std::ldexp(mant(rng), expo(rng) / (1 + it % 4));
    ASSERT_EQ(orient3d(m[0].data(), m[1].data(), m[2].data(), m[3].data()),
              oracle_orient3d(m[0], m[1], m[2], m[3]));
    ASSERT_EQ(insphere(m[0].data(), m[1].data(), m[2].data(), m[3].data(), m[4].data()),
              oracle_insphere(m[0], m[1], m[2], m[3], m[4]));
    ASSERT_EQ(orient2d(m[0].data(), m[1].data(), m[2].data()),
              oracle_orient2d(m[0].data(), m[1].data(), m[2].data()));
  }
}

TEST(Predicates, Orient2dNearDegenerateAgainstOracle) {
  std::mt19937_64 rng(announce_seed(0x5eed0008));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(40, 52);
  for (int it = 0; it < 4000; ++it) {
    const double a[2] = {unit(rng), unit(rng)}, b[2] = {unit(rng), unit(rng)};
    const double t = unit(rng) * 3;
    double c[2] = {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
    if (it % 2) c[1] += std::ldexp(unit(rng), -expo(rng));
    ASSERT_EQ(orient2d(a, b, c), oracle_orient2d(a, b, c));
    const P3 a3{a[0], a[1], unit(rng)}, b3{b[0], b[1], unit(rng)}, c3{c[0], c[1], unit(rng)};
    ASSERT_EQ(orient2d_projected(a3.data(), b3.data(), c3.data(), 2), oracle_orient2d(a, b, c));
  }
}

// The exact paths on their own (not only where the filter fails), including
// the homogeneous fallback of insphere that ordinary inputs never reach.
TEST(Predicates, ExactPathsDirectlyAgainstOracle) {
  std::mt19937_64 rng(announce_seed(0x5eed0009));
  std::uniform_int_distribution<int> expo(-60, 60);
  std::uniform_int_distribution<int> coin(0, 3);
  for (int it = 0; it < 1500; ++it) {
    P3 p[5];
    for (auto& q : p) {
      switch (coin(rng)) {
        case 0: q = random_point(rng); break;
        case 1: q = lattice_point(rng, 3, 0.1); break;
        case 2: q = lattice_point(rng, 2, 1.0); break;
        default: {
          q = random_point(rng);
          for (auto& x : q) x = std::ldexp(x, expo(rng));
        }
      }
    }
    if (it % 3 == 0) p[4] = p[it % 4];  // repeated point: D == 0
    const int o = oracle_orient3d(p[0], p[1], p[2], p[3]);
    ASSERT_EQ(internal::orient3d_exact(p[0].data(), p[1].data(), p[2].data(), p[3].data()), o);
    // D has the opposite sign of insphere.
    const int s = -oracle_insphere(p[0], p[1], p[2], p[3], p[4]);
    ASSERT_EQ(internal::insphere_det_exact(p[0].data(), p[1].data(), p[2].data(), p[3].data(),
                                           p[4].data()),
              s);
    ASSERT_EQ(internal::insphere_det_homogeneous(p[0].data(), p[1].data(), p[2].data(),
                                                 p[3].data(), p[4].data()),
              s);
    ASSERT_EQ(internal::orient3d_expansion_exact(p[0].data(), p[1].data(), p[2].data(),
                                                 p[3].data()),
              o);
    ASSERT_EQ(internal::insphere_det_expansion_exact(p[0].data(), p[1].data(), p[2].data(),
                                                     p[3].data(), p[4].data()),
              s);
    int fixed;
    if (internal::orient3d_fixed_point(p[0].data(), p[1].data(), p[2].data(), p[3].data(), fixed))
      ASSERT_EQ(fixed, o);
    if (internal::insphere_det_fixed_point(p[0].data(), p[1].data(), p[2].data(), p[3].data(),
                                           p[4].data(), fixed))
      ASSERT_EQ(fixed, s);
  }
}

// The fixed-point path at the edges of its grid: magnitudes spanning up to
// 62 bits (the limit), negative and zero coordinates, large and small
// scales; and that it declines wider spans.
TEST(Predicates, FixedPointPathAgainstOracle) {
  std::mt19937_64 rng(announce_seed(0x5eed000a));
  std::uniform_int_distribution<std::int64_t> big(-(std::int64_t{1} << 61), std::int64_t{1} << 61);
  std::uniform_int_distribution<int> small(-3, 3), expo(-120, 60), coin(0, 2);
  int used = 0;
  for (int it = 0; it < 3000; ++it) {
    const int e = expo(rng);
    P3 p[5];
    for (auto& q : p)
      for (auto& x : q) {
        // Integers up to 2^61 (53-bit mantissas at any offset) or small ones.
        const std::int64_t v = coin(rng) == 0 ? small(rng) : (big(rng) >> (it % 40));
        x = std::ldexp(static_cast<double>(v), e);
      }
    if (it % 4 == 0) p[4] = p[1];
    if (it % 5 == 0) p[3] = p[0];
    const int o = oracle_orient3d(p[0], p[1], p[2], p[3]);
    const int s = -oracle_insphere(p[0], p[1], p[2], p[3], p[4]);
    int fixed;
    if (internal::orient3d_fixed_point(p[0].data(), p[1].data(), p[2].data(), p[3].data(), fixed)) {
      ++used;
      ASSERT_EQ(fixed, o) << it;
    }
    if (internal::insphere_det_fixed_point(p[0].data(), p[1].data(), p[2].data(), p[3].data(),
                                           p[4].data(), fixed))
      ASSERT_EQ(fixed, s) << it;
    ASSERT_EQ(orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data()), o);
    ASSERT_EQ(insphere(p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data()), -s);
  }
  EXPECT_GT(used, 1000);
  // A span of 63 bits is declined (the expansions decide instead).
  const P3 a{0, 0, 0}, b{1, 0, 0}, c{0, std::ldexp(1.0, 62), 0}, d{0, 0, 1};
  int sign;
  EXPECT_FALSE(internal::orient3d_fixed_point(a.data(), b.data(), c.data(), d.data(), sign));
  const P3 c2{0, std::ldexp(1.0, 61), 0};
  ASSERT_TRUE(internal::orient3d_fixed_point(a.data(), b.data(), c2.data(), d.data(), sign));
  EXPECT_EQ(sign, 1);
}

}  // namespace
}  // namespace lastresort
