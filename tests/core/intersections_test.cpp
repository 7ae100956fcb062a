// Exact intersection tests: hand-built configurations for every class and
// degenerate case, plus randomized cross-checks against an independent exact
// oracle (Fourier-Motzkin feasibility over GMP rationals).
#include "lastresort/intersections.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "lastresort/predicates.h"

namespace lastresort {
namespace {

using P3 = std::array<double, 3>;

// ---- oracle ------------------------------------------------------------
// Linear constraint sum_k coef[k] x_k + constant (==, >=, >) 0.
enum class Rel { eq, ge, gt };
struct Constraint {
  std::vector<mpq_class> coef;
  mpq_class constant;
  Rel rel;
};

// Exact feasibility of a small system by substitution of equalities and then
// Fourier-Motzkin elimination (strictness: a combination is strict if either
// source is strict).
bool feasible(std::vector<Constraint> cs, int nvars) {
  for (int v = 0; v < nvars; ++v) {
    int pivot = -1;
    for (std::size_t i = 0; i < cs.size(); ++i)
      if (cs[i].rel == Rel::eq && cs[i].coef[v] != 0) {
        pivot = static_cast<int>(i);
        break;
      }
    if (pivot < 0) continue;
    const Constraint e = cs[pivot];
    cs.erase(cs.begin() + pivot);
    for (auto& c : cs) {
      if (c.coef[v] == 0) continue;
      const mpq_class factor = c.coef[v] / e.coef[v];
      for (int k = 0; k < nvars; ++k) c.coef[k] -= factor * e.coef[k];
      c.constant -= factor * e.constant;
    }
  }
  std::vector<Constraint> ineq;
  for (auto& c : cs) {
    if (c.rel == Rel::eq) {
      if (c.constant != 0) return false;  // all coefficients are zero here
      continue;
    }
    ineq.push_back(c);
  }
  for (int v = 0; v < nvars; ++v) {
    std::vector<Constraint> pos, neg, next;
    for (auto& c : ineq) {
      if (c.coef[v] > 0)
        pos.push_back(c);
      else if (c.coef[v] < 0)
        neg.push_back(c);
      else
        next.push_back(c);
    }
    for (auto& p : pos)
      for (auto& n : neg) {
        Constraint c;
        c.coef.resize(nvars);
        const mpq_class wp = -n.coef[v], wn = p.coef[v];
        for (int k = 0; k < nvars; ++k) c.coef[k] = wp * p.coef[k] + wn * n.coef[k];
        c.constant = wp * p.constant + wn * n.constant;
        c.rel = (p.rel == Rel::gt || n.rel == Rel::gt) ? Rel::gt : Rel::ge;
        next.push_back(c);
      }
    ineq.swap(next);
  }
  for (auto& c : ineq)
    if (c.rel == Rel::gt ? !(c.constant > 0) : !(c.constant >= 0)) return false;
  return true;
}

// Is there a common point of conv(A) and conv(B), where each is taken as its
// relative interior (barycentric weights > 0) when open?
bool hulls_meet(const std::vector<const double*>& A, bool open_a,
                const std::vector<const double*>& B, bool open_b) {
  const int na = static_cast<int>(A.size()), nb = static_cast<int>(B.size()), n = na + nb;
  std::vector<Constraint> cs;
  const auto zero = [&] {
    Constraint c;
    c.coef.assign(n, 0);
    c.constant = 0;
    return c;
  };
  Constraint sa = zero(), sb = zero();
  for (int i = 0; i < na; ++i) sa.coef[i] = 1;
  for (int j = 0; j < nb; ++j) sb.coef[na + j] = 1;
  sa.constant = -1;
  sb.constant = -1;
  sa.rel = sb.rel = Rel::eq;
  cs.push_back(sa);
  cs.push_back(sb);
  for (int k = 0; k < 3; ++k) {
    Constraint c = zero();
    for (int i = 0; i < na; ++i) c.coef[i] = A[i][k];
    for (int j = 0; j < nb; ++j) c.coef[na + j] = -mpq_class(B[j][k]);
    c.rel = Rel::eq;
    cs.push_back(c);
  }
  for (int i = 0; i < n; ++i) {
    Constraint c = zero();
    c.coef[i] = 1;
    c.rel = (i < na ? open_a : open_b) ? Rel::gt : Rel::ge;
    cs.push_back(c);
  }
  return feasible(cs, n);
}

bool same(const double* a, const double* b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

bool oracle_collinear(const double* a, const double* b, const double* c) {
  mpq_class u[3], v[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = mpq_class(b[k]) - a[k];
    v[k] = mpq_class(c[k]) - a[k];
  }
  return u[1] * v[2] - u[2] * v[1] == 0 && u[2] * v[0] - u[0] * v[2] == 0 &&
         u[0] * v[1] - u[1] * v[0] == 0;
}

bool oracle_flat(const double* a, const double* b, const double* c, const double* d) {
  mpq_class m[3][3];
  const double* r[3] = {b, c, d};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) m[i][k] = mpq_class(r[i][k]) - a[k];
  const mpq_class det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                        m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                        m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return det == 0;
}

Contact oracle_segment_triangle(const double* p, const double* q, const double* a,
                                const double* b, const double* c) {
  if (!hulls_meet({p, q}, false, {a, b, c}, false)) return Contact::disjoint;
  if (!same(p, q) && !oracle_collinear(a, b, c) && hulls_meet({p, q}, true, {a, b, c}, true))
    return Contact::crossing;
  return Contact::touching;
}

Contact oracle_triangle_triangle(const double* const* t1, const double* const* t2) {
  if (!hulls_meet({t1[0], t1[1], t1[2]}, false, {t2[0], t2[1], t2[2]}, false))
    return Contact::disjoint;
  const bool nd1 = !oracle_collinear(t1[0], t1[1], t1[2]);
  const bool nd2 = !oracle_collinear(t2[0], t2[1], t2[2]);
  if (nd1 && nd2 && hulls_meet({t1[0], t1[1], t1[2]}, true, {t2[0], t2[1], t2[2]}, true))
    return Contact::crossing;
  for (int pass = 0; pass < 2; ++pass) {
    const double* const* s = pass == 0 ? t1 : t2;
    const double* const* o = pass == 0 ? t2 : t1;
    if (pass == 0 ? !nd2 : !nd1) continue;
    for (int k = 0; k < 3; ++k) {
      const double *u = s[k], *v = s[(k + 1) % 3];
      if (!same(u, v) && hulls_meet({u, v}, true, {o[0], o[1], o[2]}, true))
        return Contact::crossing;
    }
  }
  return Contact::touching;
}

Containment oracle_point_in_tet(const double* p, const double* a, const double* b,
                                const double* c, const double* d) {
  if (!hulls_meet({p}, false, {a, b, c, d}, false)) return Containment::outside;
  if (!oracle_flat(a, b, c, d) && hulls_meet({p}, false, {a, b, c, d}, true))
    return Containment::interior;
  return Containment::boundary;
}

const char* name(Contact c) {
  return c == Contact::disjoint ? "disjoint" : c == Contact::touching ? "touching" : "crossing";
}
const char* name(Containment c) {
  return c == Containment::outside ? "outside" : c == Containment::boundary ? "boundary" : "interior";
}

std::uint64_t announce_seed(std::uint64_t seed) {
  std::printf("[ seed     ] %llu\n", static_cast<unsigned long long>(seed));
  return seed;
}

// ---- hand-built configurations -----------------------------------------

const P3 A{0, 0, 0}, B{4, 0, 0}, C{0, 4, 0};

Contact seg(P3 p, P3 q, P3 a = A, P3 b = B, P3 c = C) {
  const Contact got = segment_triangle(p.data(), q.data(), a.data(), b.data(), c.data());
  EXPECT_EQ(got, oracle_segment_triangle(p.data(), q.data(), a.data(), b.data(), c.data()));
  // The answer does not depend on the order of the endpoints or vertices.
  EXPECT_EQ(got, segment_triangle(q.data(), p.data(), b.data(), a.data(), c.data()));
  return got;
}

TEST(Intersections, SegmentTriangleHandBuilt) {
  EXPECT_EQ(seg({1, 1, -1}, {1, 1, 1}), Contact::crossing);   // through the interior
  EXPECT_EQ(seg({2, 0, -1}, {2, 0, 1}), Contact::touching);   // through an edge
  EXPECT_EQ(seg({0, 0, -1}, {0, 0, 1}), Contact::touching);   // through a vertex
  EXPECT_EQ(seg({1, 1, 0}, {1, 1, 1}), Contact::touching);    // endpoint on the interior
  EXPECT_EQ(seg({2, 0, 0}, {2, 1, 3}), Contact::touching);    // endpoint on an edge
  EXPECT_EQ(seg({4, 0, 0}, {4, 1, 3}), Contact::touching);    // endpoint on a vertex
  EXPECT_EQ(seg({5, 5, -1}, {5, 5, 1}), Contact::disjoint);   // plane crossed outside
  EXPECT_EQ(seg({1, 1, 1}, {1, 1, 2}), Contact::disjoint);    // one side
  EXPECT_EQ(seg({5, 5, 0}, {5, 5, 1}), Contact::disjoint);    // endpoint on plane, outside
  // Coplanar.
  EXPECT_EQ(seg({-1, 1, 0}, {5, 1, 0}), Contact::crossing);   // through
  EXPECT_EQ(seg({1, 1, 0}, {2, 1, 0}), Contact::crossing);    // inside
  EXPECT_EQ(seg({0, 0, 0}, {2, 2, 0}), Contact::crossing);    // vertex to opposite edge
  EXPECT_EQ(seg({1, 1, 0}, {9, 9, 0}), Contact::crossing);    // from inside out
  EXPECT_EQ(seg({-1, 0, 0}, {5, 0, 0}), Contact::touching);   // along an edge line
  EXPECT_EQ(seg({1, 0, 0}, {3, 0, 0}), Contact::touching);    // inside an edge
  EXPECT_EQ(seg({-1, -1, 0}, {0, 0, 0}), Contact::touching);  // ends at a vertex
  EXPECT_EQ(seg({-1, 1, 0}, {1, -1, 0}), Contact::touching);  // line through a vertex only
  EXPECT_EQ(seg({2, -1, 0}, {2, 0, 0}), Contact::touching);   // ends on an edge
  EXPECT_EQ(seg({5, 5, 0}, {6, 6, 0}), Contact::disjoint);
  EXPECT_EQ(seg({-1, 6, 0}, {6, -1, 0}), Contact::disjoint);  // parallel to the hypotenuse
  EXPECT_EQ(seg({-1, 5, 0}, {5, -1, 0}), Contact::touching);  // along the hypotenuse line
  // Degenerate segment.
  EXPECT_EQ(seg({1, 1, 0}, {1, 1, 0}), Contact::touching);
  EXPECT_EQ(seg({1, 1, 1}, {1, 1, 1}), Contact::disjoint);
  // Degenerate triangle (collinear): never crossing.
  const P3 d0{0, 0, 0}, d1{2, 0, 0}, d2{4, 0, 0};
  EXPECT_EQ(seg({1, -1, 0}, {1, 1, 0}, d0, d1, d2), Contact::touching);
  EXPECT_EQ(seg({1, -1, -1}, {1, 1, 1}, d0, d1, d2), Contact::touching);
  EXPECT_EQ(seg({1, 1, -1}, {1, 1, 1}, d0, d1, d2), Contact::disjoint);
  EXPECT_EQ(seg({3, 0, 0}, {9, 0, 0}, d0, d1, d2), Contact::touching);
  EXPECT_EQ(seg({5, 0, 0}, {9, 0, 0}, d0, d1, d2), Contact::disjoint);
  EXPECT_EQ(seg({1, 0, 0}, {1, 0, 0}, d0, d0, d0), Contact::disjoint);
  EXPECT_EQ(seg({0, 0, 0}, {1, 0, 0}, d0, d0, d0), Contact::touching);
}

Contact tt(P3 a, P3 b, P3 c, P3 d, P3 e, P3 f) {
  const Contact got = triangle_triangle(a.data(), b.data(), c.data(), d.data(), e.data(), f.data());
  const double* t1[3] = {a.data(), b.data(), c.data()};
  const double* t2[3] = {d.data(), e.data(), f.data()};
  EXPECT_EQ(got, oracle_triangle_triangle(t1, t2));
  // Symmetric, and independent of vertex order.
  EXPECT_EQ(got, triangle_triangle(d.data(), f.data(), e.data(), b.data(), c.data(), a.data()));
  return got;
}

TEST(Intersections, TriangleTriangleHandBuilt) {
  const P3 up{1, 1, 3}, down{1, 1, -3};
  EXPECT_EQ(tt(A, B, C, A, B, up), Contact::touching);                 // shared edge, folded 90
  EXPECT_EQ(tt(A, B, C, A, B, {2, -3, 0}), Contact::touching);         // shared edge, coplanar, opposite
  EXPECT_EQ(tt(A, B, C, A, B, {3, 2, 0}), Contact::crossing);          // shared edge, folded onto
  EXPECT_EQ(tt(A, B, C, A, {-1, -3, 1}, {-3, -1, 2}), Contact::touching);  // shared vertex
  EXPECT_EQ(tt(A, B, C, {1, 1, -1}, {1, 1, 1}, {8, 8, 0}), Contact::crossing);  // piercing
  EXPECT_EQ(tt(A, B, C, A, B, C), Contact::crossing);                  // identical
  EXPECT_EQ(tt(A, B, C, C, A, B), Contact::crossing);                  // identical, rotated
  EXPECT_EQ(tt(A, B, C, {1, 1, 0}, {1, 1, 3}, {2, 1, 3}), Contact::touching);  // vertex on interior
  EXPECT_EQ(tt(A, B, C, {1, 1, 0}, {2, 1, 0}, {1, 1, 3}), Contact::crossing);  // edge lies across
  EXPECT_EQ(tt(A, B, C, {2, 0, 0}, {2, -1, 3}, {2, -3, 1}), Contact::touching);  // T-junction
  EXPECT_EQ(tt(A, B, C, {1, 0, 0}, {3, 0, 0}, {2, -2, 0}), Contact::touching);  // partial edge, coplanar
  EXPECT_EQ(tt(A, B, C, {1, 0, 0}, {5, 0, 0}, {2, 0, 3}), Contact::touching);   // partial edge, folded
  EXPECT_EQ(tt(A, B, C, {0, 0, 1}, {4, 0, 1}, {0, 4, 1}), Contact::disjoint);   // parallel
  EXPECT_EQ(tt(A, B, C, {5, 5, -1}, {5, 5, 1}, {9, 9, 0}), Contact::disjoint);
  EXPECT_EQ(tt(A, B, C, {2, 0, 0}, {2, -1, 1}, {2, -1, -1}), Contact::touching);  // vertex on edge
  // Edges crossing in an X at one point, triangles on different planes.
  EXPECT_EQ(tt(A, B, C, {1, -1, 0}, {1, 1, 0}, {1, -1, 3}), Contact::crossing);
  EXPECT_EQ(tt(A, B, C, {2, -1, -1}, {2, 1, 1}, {2, -2, 0}), Contact::touching);
  // Chords coincide exactly between edge points (no edge enters the other's
  // interior, yet the open triangles share the open chord).
  const P3 u0{-1, -1, 0}, u1{1, -1, 0}, u2{0, 1, 0};    // in z=0, chord y=0: x in [-1/2, 1/2]
  const P3 w0{-1, 0, -1}, w1{1, 0, -1}, w2{0, 0, 1};    // in y=0, chord z=0: x in [-1/2, 1/2]
  EXPECT_EQ(tt(u0, u1, u2, w0, w1, w2), Contact::crossing);
  EXPECT_EQ(tt(u0, u1, u2, w0, w1, down), Contact::disjoint);
  // Degenerate triangles.
  EXPECT_EQ(tt(A, B, C, {1, 1, -1}, {1, 1, 0}, {1, 1, 1}), Contact::crossing);  // needle through
  EXPECT_EQ(tt(A, B, C, {1, 1, 0}, {1, 1, 1}, {1, 1, 2}), Contact::touching);   // needle on
  EXPECT_EQ(tt(A, B, C, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}), Contact::disjoint);
  EXPECT_EQ(tt(A, B, C, {1, 1, 0}, {1, 1, 0}, {1, 1, 0}), Contact::touching);   // point inside
  EXPECT_EQ(tt({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 0}, {3, 0, 0}, {4, 0, 0}), Contact::touching);
}

TEST(Intersections, PointInTetHandBuilt) {
  const P3 a{0, 0, 0}, b{4, 0, 0}, c{0, 4, 0}, d{0, 0, 4};
  const auto pit = [&](P3 p) {
    const Containment got = point_in_tet(p.data(), a.data(), b.data(), c.data(), d.data());
    EXPECT_EQ(got, point_in_tet(p.data(), b.data(), a.data(), c.data(), d.data()));
    EXPECT_EQ(got, oracle_point_in_tet(p.data(), a.data(), b.data(), c.data(), d.data()));
    return got;
  };
  EXPECT_EQ(pit({1, 1, 1}), Containment::interior);
  EXPECT_EQ(pit({1, 1, 0}), Containment::boundary);
  EXPECT_EQ(pit({2, 0, 0}), Containment::boundary);
  EXPECT_EQ(pit({0, 0, 0}), Containment::boundary);
  EXPECT_EQ(pit({2, 2, 0}), Containment::boundary);
  EXPECT_EQ(pit({3, 3, 3}), Containment::outside);
  EXPECT_EQ(pit({-1, 1, 1}), Containment::outside);
  // Flat tets: a quad, a collinear set, a single point.
  const P3 q0{0, 0, 0}, q1{4, 0, 0}, q2{4, 4, 0}, q3{0, 4, 0};
  EXPECT_EQ(point_in_tet(P3{3, 1, 0}.data(), q0.data(), q1.data(), q2.data(), q3.data()),
            Containment::boundary);
  EXPECT_EQ(point_in_tet(P3{3, 1, 1}.data(), q0.data(), q1.data(), q2.data(), q3.data()),
            Containment::outside);
  EXPECT_EQ(point_in_tet(P3{5, 1, 0}.data(), q0.data(), q1.data(), q2.data(), q3.data()),
            Containment::outside);
  const P3 l0{0, 0, 0}, l1{1, 1, 1}, l2{2, 2, 2}, l3{3, 3, 3};
  EXPECT_EQ(point_in_tet(P3{2.5, 2.5, 2.5}.data(), l0.data(), l1.data(), l2.data(), l3.data()),
            Containment::boundary);
  EXPECT_EQ(point_in_tet(P3{2.5, 2.5, 2}.data(), l0.data(), l1.data(), l2.data(), l3.data()),
            Containment::outside);
  EXPECT_EQ(point_in_tet(l0.data(), l0.data(), l0.data(), l0.data(), l0.data()),
            Containment::boundary);
}

TEST(Intersections, PointInCoplanarTriangleHandBuilt) {
  const auto pic = [](P3 p, P3 a, P3 b, P3 c) {
    return point_in_coplanar_triangle(p.data(), a.data(), b.data(), c.data());
  };
  EXPECT_EQ(pic({1, 1, 0}, A, B, C), Containment::interior);
  EXPECT_EQ(pic({1, 1, 0}, A, C, B), Containment::interior);
  EXPECT_EQ(pic({2, 0, 0}, A, B, C), Containment::boundary);
  EXPECT_EQ(pic({4, 0, 0}, A, B, C), Containment::boundary);
  EXPECT_EQ(pic({3, 3, 0}, A, B, C), Containment::outside);
  // Vertical triangle (normal along y), and a degenerate one.
  EXPECT_EQ(pic({1, 0, 1}, A, {0, 0, 4}, B), Containment::interior);
  EXPECT_EQ(pic({1, 1, 1}, {0, 0, 0}, {2, 2, 2}, {4, 4, 4}), Containment::boundary);
  EXPECT_EQ(pic({5, 5, 5}, {0, 0, 0}, {2, 2, 2}, {4, 4, 4}), Containment::outside);
}

TEST(Intersections, TriangleMeetsOpenTetHandBuilt) {
  const P3 a{0, 0, 0}, b{4, 0, 0}, c{0, 4, 0}, d{0, 0, 4};
  const auto meets = [&](P3 x, P3 y, P3 z) {
    const bool got =
        triangle_meets_open_tet(x.data(), y.data(), z.data(), a.data(), b.data(), c.data(), d.data());
    EXPECT_EQ(got, triangle_meets_open_tet(x.data(), y.data(), z.data(), b.data(), a.data(),
                                           c.data(), d.data()));
    EXPECT_EQ(got, hulls_meet({x.data(), y.data(), z.data()}, false,
                              {a.data(), b.data(), c.data(), d.data()}, true));
    return got;
  };
  EXPECT_FALSE(meets(a, b, c));                    // a face
  EXPECT_FALSE(meets(b, d, c));                    // another face
  EXPECT_TRUE(meets({1, 1, 1}, {1, 2, 1}, {2, 1, 1}));   // inside
  EXPECT_TRUE(meets({1, 1, -1}, {1, 1, 5}, {9, 9, 1}));  // through
  EXPECT_TRUE(meets(a, b, {1, 1, 1}));             // shares an edge, enters
  EXPECT_FALSE(meets(a, b, {1, -1, 1}));           // shares an edge, stays out
  EXPECT_FALSE(meets({-1, -1, 0}, {9, -1, 0}, {-1, 9, 0}));  // contains a face, coplanar
  EXPECT_FALSE(meets({5, 5, 5}, {6, 5, 5}, {5, 6, 5}));
  EXPECT_FALSE(meets({2, 2, 0}, {2, 2, 1}, {3, 3, -1})); // touches an edge from outside
  EXPECT_TRUE(meets({2, 0, 0}, {0, 2, 0}, {0, 0, 2}));   // inscribed cross-section
  EXPECT_TRUE(meets({4, 0, 0}, {0, 4, 0}, {0, 0, 0.5})); // spans, vertices on the boundary
  EXPECT_FALSE(meets({4, 0, 0}, {0, 4, 0}, {0, 0, 4})); // the slanted face
  // Degenerate triangles (segments, a point).
  EXPECT_TRUE(meets({1, 1, -1}, {1, 1, 0}, {1, 1, 5}));
  EXPECT_FALSE(meets({1, 1, 0}, {2, 1, 0}, {3, 1, 0}));  // on a face
  EXPECT_TRUE(meets({1, 1, 1}, {1, 1, 1}, {1, 1, 1}));
  EXPECT_FALSE(meets({0, 0, 4}, {0, 0, 4}, {0, 0, 4}));
  EXPECT_TRUE(meets({4, 0, 0}, {0, 1, 1}, {0, 1, 1}));   // a chord between boundary points
  EXPECT_FALSE(meets({4, 0, 0}, {0, 2, 2}, {0, 2, 2}));  // a chord within a face
  // A flat tet has no interior.
  EXPECT_FALSE(triangle_meets_open_tet(a.data(), b.data(), c.data(), a.data(), b.data(), c.data(),
                                       P3{1, 1, 0}.data()));
}

TEST(Intersections, CoplanarTrianglesOverlapHandBuilt) {
  const auto ov = [](P3 a, P3 b, P3 c, P3 d, P3 e, P3 f) {
    return coplanar_triangles_overlap(a.data(), b.data(), c.data(), d.data(), e.data(), f.data());
  };
  EXPECT_TRUE(ov(A, B, C, A, B, C));
  EXPECT_TRUE(ov(A, B, C, B, A, C));                      // same face, opposite orientation
  EXPECT_TRUE(ov(A, B, C, A, B, {1, 1, 0}));              // a sub-triangle
  EXPECT_FALSE(ov(A, B, C, A, B, {1, -1, 0}));            // shares an edge, other side
  EXPECT_FALSE(ov(A, B, C, A, B, {1, 1, 1}));             // not coplanar
  EXPECT_FALSE(ov(A, B, C, B, {8, 0, 0}, {5, 2, 0}));     // shares a vertex
  EXPECT_FALSE(ov(A, B, C, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}));  // degenerate
}

// ---- randomized cross-checks on small integer coordinates ----------------

TEST(Intersections, RandomAgainstOracle) {
  std::mt19937_64 rng(announce_seed(0x1a7e0001));
  int counts[3] = {0, 0, 0};
  for (int it = 0; it < 2500; ++it) {
    const int range = it % 3 == 0 ? 1 : 2;
    const double f = it % 5 == 4 ? 0.1 : 1.0;
    std::uniform_int_distribution<int> dist(-range, range);
    P3 v[7];
    for (auto& p : v) p = {dist(rng) * f, dist(rng) * f, dist(rng) * f};
    // Sometimes share vertices, as neighbouring faces do.
    if (it % 4 == 1) v[3] = v[0];
    if (it % 8 == 3) v[4] = v[1];
    const double* t1[3] = {v[0].data(), v[1].data(), v[2].data()};
    const double* t2[3] = {v[3].data(), v[4].data(), v[5].data()};
    const Contact tt_got = triangle_triangle(t1[0], t1[1], t1[2], t2[0], t2[1], t2[2]);
    const Contact tt_want = oracle_triangle_triangle(t1, t2);
    ++counts[static_cast<int>(tt_want)];
    ASSERT_EQ(name(tt_got), name(tt_want)) << "iteration " << it;
    const Contact st = segment_triangle(v[3].data(), v[4].data(), t1[0], t1[1], t1[2]);
    ASSERT_EQ(name(st), name(oracle_segment_triangle(v[3].data(), v[4].data(), t1[0], t1[1], t1[2])))
        << "iteration " << it;
    const double* k[4] = {v[3].data(), v[4].data(), v[5].data(), v[6].data()};
    const bool flat = oracle_flat(k[0], k[1], k[2], k[3]);
    const bool meets = triangle_meets_open_tet(t1[0], t1[1], t1[2], k[0], k[1], k[2], k[3]);
    ASSERT_EQ(meets, !flat && hulls_meet({t1[0], t1[1], t1[2]}, false, {k[0], k[1], k[2], k[3]}, true))
        << "iteration " << it;
    ASSERT_EQ(name(point_in_tet(t1[0], k[0], k[1], k[2], k[3])),
              name(oracle_point_in_tet(t1[0], k[0], k[1], k[2], k[3])))
        << "iteration " << it;
    const bool coplanar = oracle_flat(t1[0], t1[1], t1[2], t2[0]) &&
                          oracle_flat(t1[0], t1[1], t1[2], t2[1]) &&
                          oracle_flat(t1[0], t1[1], t1[2], t2[2]);
    const bool overlap = coplanar && !oracle_collinear(t1[0], t1[1], t1[2]) &&
                         !oracle_collinear(t2[0], t2[1], t2[2]) &&
                         hulls_meet({t1[0], t1[1], t1[2]}, true, {t2[0], t2[1], t2[2]}, true);
    ASSERT_EQ(coplanar_triangles_overlap(t1[0], t1[1], t1[2], t2[0], t2[1], t2[2]), overlap)
        << "iteration " << it;
  }
  // The generator must produce every class often enough to be a real check.
  EXPECT_GT(counts[0], 150);
  EXPECT_GT(counts[1], 150);
  EXPECT_GT(counts[2], 150);
}

// Coplanar configurations (all points in one slanted lattice plane), where
// every 2D degeneracy is frequent.
TEST(Intersections, CoplanarRandomAgainstOracle) {
  std::mt19937_64 rng(announce_seed(0x1a7e0002));
  std::uniform_int_distribution<int> dist(-2, 2);
  const auto in_plane = [&] {
    const double s = dist(rng), t = dist(rng);  // plane spanned by (1,0,1), (0,1,2)
    return P3{s, t, s + 2 * t};
  };
  for (int it = 0; it < 1500; ++it) {
    P3 v[6];
    for (auto& p : v) p = in_plane();
    if (it % 3 == 1) v[3] = v[1];
    const double* t1[3] = {v[0].data(), v[1].data(), v[2].data()};
    const double* t2[3] = {v[3].data(), v[4].data(), v[5].data()};
    ASSERT_EQ(name(triangle_triangle(t1[0], t1[1], t1[2], t2[0], t2[1], t2[2])),
              name(oracle_triangle_triangle(t1, t2)))
        << "iteration " << it;
    ASSERT_EQ(name(segment_triangle(t2[0], t2[1], t1[0], t1[1], t1[2])),
              name(oracle_segment_triangle(t2[0], t2[1], t1[0], t1[1], t1[2])))
        << "iteration " << it;
    const Containment pc = point_in_coplanar_triangle(t2[0], t1[0], t1[1], t1[2]);
    Containment want = Containment::outside;
    if (hulls_meet({t2[0]}, false, {t1[0], t1[1], t1[2]}, false))
      want = (!oracle_collinear(t1[0], t1[1], t1[2]) &&
              hulls_meet({t2[0]}, false, {t1[0], t1[1], t1[2]}, true))
                 ? Containment::interior
                 : Containment::boundary;
    ASSERT_EQ(name(pc), name(want)) << "iteration " << it;
  }
}

// Floating-point points on a slanted plane (so coplanarity holds only up to
// rounding, sometimes exactly) and segments between them: the filters fail
// often and every decision must still match the exact oracle.
TEST(Intersections, NearCoplanarFloatsAgainstOracle) {
  std::mt19937_64 rng(announce_seed(0x1a7e0003));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> small(-2, 2);
  for (int it = 0; it < 400; ++it) {
    const P3 origin{unit(rng), unit(rng), unit(rng)};
    const P3 du{unit(rng), unit(rng), unit(rng)}, dv{unit(rng), unit(rng), unit(rng)};
    P3 v[7];
    for (auto& p : v) {
      const double s = small(rng) / 3.0, t = small(rng) / 3.0;
      for (int k = 0; k < 3; ++k) p[k] = origin[k] + s * du[k] + t * dv[k];
    }
    const double* t1[3] = {v[0].data(), v[1].data(), v[2].data()};
    const double* t2[3] = {v[3].data(), v[4].data(), v[5].data()};
    ASSERT_EQ(name(triangle_triangle(t1[0], t1[1], t1[2], t2[0], t2[1], t2[2])),
              name(oracle_triangle_triangle(t1, t2)))
        << "iteration " << it;
    ASSERT_EQ(name(segment_triangle(t2[0], t2[1], t1[0], t1[1], t1[2])),
              name(oracle_segment_triangle(t2[0], t2[1], t1[0], t1[1], t1[2])))
        << "iteration " << it;
    const double* k[4] = {v[3].data(), v[4].data(), v[5].data(), v[6].data()};
    const bool flat = oracle_flat(k[0], k[1], k[2], k[3]);
    ASSERT_EQ(triangle_meets_open_tet(t1[0], t1[1], t1[2], k[0], k[1], k[2], k[3]),
              !flat && hulls_meet({t1[0], t1[1], t1[2]}, false, {k[0], k[1], k[2], k[3]}, true))
        << "iteration " << it;
    ASSERT_EQ(name(point_in_tet(t1[0], k[0], k[1], k[2], k[3])),
              name(oracle_point_in_tet(t1[0], k[0], k[1], k[2], k[3])))
        << "iteration " << it;
  }
}

}  // namespace
}  // namespace lastresort
