// Cavities for the cavity search tests: hulls, prisms, star-shaped shells.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "lastresort/predicates.h"
#include "lastresort/types.h"

namespace lastresort::cavity_test {

struct Cavity {
  std::vector<Point> points;
  std::vector<Tri> shell;
  std::vector<Tri> constraints;
  std::vector<Index> free_points;
};

// Convex hull by brute force over triples with exact orient3d: (i,j,k) is an
// outward hull face when every other point is strictly below it. Assumes no
// four points of the hull are coplanar.
inline std::vector<Tri> brute_force_hull(const std::vector<Point>& p) {
  std::vector<Tri> hull;
  const Index n = static_cast<Index>(p.size());
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j)
      for (Index k = 0; k < n; ++k) {
        if (!(i < j && i < k) || j == k) continue;  // one rotation per orientation
        bool outward = true;
        for (Index m = 0; m < n && outward; ++m)
          if (m != i && m != j && m != k)
            outward = orient3d(p[i].data(), p[j].data(), p[k].data(), p[m].data()) < 0;
        if (outward) hull.push_back({i, j, k});
      }
  return hull;
}

inline std::vector<Point> random_sphere_points(int n, std::mt19937& rng, double radius = 1.0) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Point> pts;
  while (static_cast<int>(pts.size()) < n) {
    const double x = g(rng), y = g(rng), z = g(rng);
    const double r = std::sqrt(x * x + y * y + z * z);
    if (r < 1e-3) continue;
    pts.push_back({radius * x / r, radius * y / r, radius * z / r});
  }
  return pts;
}

// Hull of n random points on the unit sphere, plus `interior` random free points
// inside the ball of radius 0.5 (strictly inside the hull for n >= 20 typically;
// the caller checks with is_strictly_inside_hull when needed).
inline Cavity random_convex_cavity(int n, int interior, std::mt19937& rng) {
  Cavity c;
  c.points = random_sphere_points(n, rng);
  c.shell = brute_force_hull(c.points);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  while (static_cast<int>(c.free_points.size()) < interior) {
    Point q{u(rng), u(rng), u(rng)};
    bool inside = true;
    for (const Tri& t : c.shell)
      inside = inside && orient3d(c.points[t[0]].data(), c.points[t[1]].data(),
                                  c.points[t[2]].data(), q.data()) < 0;
    if (!inside) continue;
    c.free_points.push_back(static_cast<Index>(c.points.size()));
    c.points.push_back(q);
  }
  return c;
}

inline Cavity unit_cube() {
  Cavity c;
  for (int i = 0; i < 8; ++i) c.points.push_back({double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)});
  // Each face as two triangles, outward, split along a fixed diagonal.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    c.shell.push_back({q[0], q[1], q[2]});
    c.shell.push_back({q[0], q[2], q[3]});
  }
  return c;
}

// The cube [0,2]^3 with the 3x3x3 grid points: each face a 2x2 grid of squares
// split by diagonals (48 shell triangles, many coplanar points); with `centre`
// the middle point (1,1,1) is a free point.
inline Cavity grid_cube(bool centre) {
  Cavity c;
  auto id = [](int i, int j, int k) { return static_cast<Index>(9 * i + 3 * j + k); };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c.points.push_back({double(i), double(j), double(k)});
  // For each axis and side, the outward quads (a,b,c,d) counter-clockwise from outside.
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 3; side += 2)
      for (int u = 0; u < 2; ++u)
        for (int v = 0; v < 2; ++v) {
          auto at = [&](int du, int dv) {
            int x[3];
            x[axis] = side;
            x[(axis + 1) % 3] = u + du;
            x[(axis + 2) % 3] = v + dv;
            return id(x[0], x[1], x[2]);
          };
          Index q[4] = {at(0, 0), at(1, 0), at(1, 1), at(0, 1)};  // CCW seen from +axis
          if (side == 0) std::swap(q[1], q[3]);
          if ((u + v) % 2) {
            c.shell.push_back({q[0], q[1], q[2]});
            c.shell.push_back({q[0], q[2], q[3]});
          } else {
            c.shell.push_back({q[0], q[1], q[3]});
            c.shell.push_back({q[1], q[2], q[3]});
          }
        }
  if (centre) c.free_points.push_back(id(1, 1, 1));
  return c;
}

// Triangular prism: bottom triangle at z=0, top rotated by `twist` radians at z=h.
// Side quads are split by the diagonal from bottom i to top i+1 (cyclic), so
// with a positive twist this is Schönhardt's polyhedron; with a negative twist
// the diagonals are convex edges. Non-cyclic: the last quad uses the other
// diagonal, which every prism admits.
inline Cavity twisted_prism(double twist, bool cyclic = true, double h = 1.0) {
  Cavity c;
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * M_PI * i / 3;
    c.points.push_back({std::cos(a), std::sin(a), 0.0});
  }
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * M_PI * i / 3 + twist;
    c.points.push_back({std::cos(a), std::sin(a), h});
  }
  c.shell.push_back({0, 2, 1});
  c.shell.push_back({3, 4, 5});
  for (int i = 0; i < 3; ++i) {
    const Index b0 = i, b1 = (i + 1) % 3, t0 = 3 + i, t1 = 3 + (i + 1) % 3;
    if (cyclic || i < 2) {
      c.shell.push_back({b0, b1, t1});
      c.shell.push_back({b0, t1, t0});
    } else {
      c.shell.push_back({b0, b1, t0});
      c.shell.push_back({b1, t1, t0});
    }
  }
  return c;
}

// A radial surface over a UV sphere (`rings` latitude bands, `segments`
// longitudes) around the origin with radius jittered in [1-jitter, 1+jitter]:
// star-shaped from the origin, 2·segments·(rings-1) faces. With `kernel` the
// origin is added as a free point (then coning fills it).
inline Cavity star_shaped(int rings, int segments, double jitter, bool kernel, std::mt19937& rng) {
  Cavity c;
  std::uniform_real_distribution<double> r(1.0 - jitter, 1.0 + jitter);
  auto add = [&](double theta, double phi) {
    const double rad = r(rng);
    c.points.push_back({rad * std::sin(theta) * std::cos(phi), rad * std::sin(theta) * std::sin(phi),
                        rad * std::cos(theta)});
    return static_cast<Index>(c.points.size() - 1);
  };
  const Index north = add(0, 0);
  std::vector<std::vector<Index>> ring(rings - 1);
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j)
      ring[i - 1].push_back(add(M_PI * i / rings, 2 * M_PI * (j + 0.5 * (i & 1)) / segments));
  const Index south = add(M_PI, 0);
  for (int j = 0; j < segments; ++j) {
    const int k = (j + 1) % segments;
    c.shell.push_back({north, ring[0][j], ring[0][k]});
    c.shell.push_back({south, ring[rings - 2][k], ring[rings - 2][j]});
  }
  for (int i = 0; i + 1 < rings - 1; ++i)
    for (int j = 0; j < segments; ++j) {
      const int k = (j + 1) % segments;
      const Index a = ring[i][j], b = ring[i][k], cc = ring[i + 1][j], d = ring[i + 1][k];
      if (i & 1) {
        c.shell.push_back({a, cc, b});
        c.shell.push_back({b, cc, d});
      } else {
        c.shell.push_back({a, cc, d});
        c.shell.push_back({a, d, b});
      }
    }
  if (kernel) {
    c.free_points.push_back(static_cast<Index>(c.points.size()));
    c.points.push_back({0, 0, 0});
  }
  return c;
}

}  // namespace lastresort::cavity_test
