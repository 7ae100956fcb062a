// Small meshes with known topology for the meshcore tests (tet_mesh, analysis,
// validate, surface). Orientation is fixed with plain double determinants,
// which are exact here because all coordinates are small integers or halves.
#pragma once

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "lastresort/types.h"

namespace meshcore_fixtures {

using lastresort::Index;
using lastresort::Point;
using lastresort::Tet;
using lastresort::Tri;

inline double det3(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
         u[2] * (v[0] * w[1] - v[1] * w[0]);
}

inline Tet positive(const std::vector<Point>& p, Tet t) {
  if (det3(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < 0) std::swap(t[0], t[1]);
  return t;
}

// Orients triangle t so that its right-hand normal points away from `inside`.
inline Tri outward(const std::vector<Point>& p, Tri t, const Point& inside) {
  if (det3(p[t[0]], p[t[1]], p[t[2]], inside) > 0) std::swap(t[0], t[1]);
  return t;
}

struct Mesh {
  std::vector<Point> points;
  std::vector<Tet> tets;
  std::vector<Tri> surface;
};

// Unit cube corners, index = x + 2y + 4z.
inline std::vector<Point> cube_points() {
  std::vector<Point> p;
  for (int i = 0; i < 8; ++i) p.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  return p;
}

// The cube as 5 tets: the central tet (1,2,4,7) and four corner tets. Its surface
// uses the face diagonals 1-2, 4-7, 1-4, 2-7, 2-4, 1-7.
inline Mesh cube5() {
  Mesh m;
  m.points = cube_points();
  for (Tet t : {Tet{1, 2, 4, 7}, Tet{0, 1, 2, 4}, Tet{3, 1, 2, 7}, Tet{5, 1, 4, 7}, Tet{6, 2, 4, 7}})
    m.tets.push_back(positive(m.points, t));
  const Point center{0.5, 0.5, 0.5};
  for (Tri t : {Tri{0, 1, 2}, Tri{1, 2, 3}, Tri{4, 5, 7}, Tri{4, 6, 7}, Tri{0, 1, 4}, Tri{1, 4, 5},
                Tri{2, 3, 7}, Tri{2, 6, 7}, Tri{0, 2, 4}, Tri{2, 4, 6}, Tri{1, 3, 7}, Tri{1, 5, 7}})
    m.surface.push_back(outward(m.points, t, center));
  return m;
}

// The cube as the 6 Kuhn tets around the diagonal 0-7 (no surface).
inline Mesh cube6() {
  Mesh m;
  m.points = cube_points();
  const int steps[3] = {1, 2, 4};
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms) {
    const Index a = steps[p[0]], b = a + steps[p[1]];
    m.tets.push_back(positive(m.points, {0, a, b, 7}));
  }
  return m;
}

// n×n×n unit cubes, each split into 6 Kuhn tets (conforming across cubes).
inline Mesh kuhn_grid(int n) {
  Mesh m;
  auto id = [n](int x, int y, int z) { return Index(x + (n + 1) * (y + (n + 1) * z)); };
  for (int z = 0; z <= n; ++z)
    for (int y = 0; y <= n; ++y)
      for (int x = 0; x <= n; ++x) m.points.push_back({double(x), double(y), double(z)});
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (const auto& p : perms) {
          int c[3] = {x, y, z};
          Tet t;
          t[0] = id(c[0], c[1], c[2]);
          for (int k = 0; k < 3; ++k) {
            ++c[p[k]];
            t[k + 1] = id(c[0], c[1], c[2]);
          }
          m.tets.push_back(positive(m.points, t));
        }
  return m;
}

// Two unit cubes sharing the face x=1: cube A = cube5(), cube B its mirror image
// across x=1 (so the shared face's diagonal 1-7 agrees). Tets of A come first.
// The surface lists A's 10 outer triangles, then B's 10, then the two interface
// triangles (1,3,7), (1,5,7) last.
inline Mesh two_cubes() {
  const Mesh a = cube5();
  Mesh m;
  m.points = a.points;
  Index mirror[8];
  for (int i = 0; i < 8; ++i) {
    if (i & 1) {
      mirror[i] = i;  // on the shared face x = 1
    } else {
      mirror[i] = static_cast<Index>(m.points.size());
      m.points.push_back({2.0, a.points[i][1], a.points[i][2]});
    }
  }
  m.tets = a.tets;
  for (const Tet& t : a.tets)
    m.tets.push_back(positive(m.points, {mirror[t[0]], mirror[t[1]], mirror[t[2]], mirror[t[3]]}));
  const Point center_b{1.5, 0.5, 0.5};
  std::vector<Tri> interface;
  for (const Tri& t : a.surface) {
    const bool shared = (t[0] & 1) && (t[1] & 1) && (t[2] & 1);
    if (shared) interface.push_back(t);
    else m.surface.push_back(t);
  }
  for (const Tri& t : a.surface) {
    const bool shared = (t[0] & 1) && (t[1] & 1) && (t[2] & 1);
    if (!shared)
      m.surface.push_back(outward(m.points, {mirror[t[0]], mirror[t[1]], mirror[t[2]]}, center_b));
  }
  for (const Tri& t : interface) m.surface.push_back(t);
  return m;
}

// A closed latitude-longitude sphere of radius 1 around the origin, outward:
// `rings` latitude rings of `segments` points plus the two poles.
inline Mesh uv_sphere(int rings, int segments) {
  Mesh m;
  const double pi = 3.14159265358979323846;
  m.points.push_back({0, 0, 1});
  for (int r = 1; r <= rings; ++r) {
    const double theta = pi * r / (rings + 1);
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * pi * s / segments;
      m.points.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  }
  m.points.push_back({0, 0, -1});
  const Index south = static_cast<Index>(m.points.size()) - 1;
  auto ring = [&](int r, int s) { return Index(1 + (r - 1) * segments + (s % segments)); };
  const Point centre{0, 0, 0};
  for (int s = 0; s < segments; ++s) {
    m.surface.push_back(outward(m.points, {0, ring(1, s), ring(1, s + 1)}, centre));
    m.surface.push_back(outward(m.points, {south, ring(rings, s), ring(rings, s + 1)}, centre));
    for (int r = 1; r < rings; ++r) {
      m.surface.push_back(outward(m.points, {ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)}, centre));
      m.surface.push_back(outward(m.points, {ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)}, centre));
    }
  }
  return m;
}

}  // namespace meshcore_fixtures
