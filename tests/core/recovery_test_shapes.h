// Surfaces for the boundary recovery and improvement tests: icospheres (with
// radial bumps: a folded "brain-like" shell), nested shells, subdivided boxes.
#pragma once

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "lastresort/types.h"

namespace recovery_shapes {

using lastresort::Index;
using lastresort::Point;
using lastresort::Tet;
using lastresort::Tri;

struct Shape {
  std::vector<Point> points;
  std::vector<Tri> surface;
};

// Unit icosphere (outward), `level` subdivisions.
inline Shape unit_icosphere(int level) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Shape s;
  s.points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  s.surface = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
               {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
               {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  auto normalize = [](Point p) {
    double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return Point{p[0] / n, p[1] / n, p[2] / n};
  };
  for (auto& p : s.points) p = normalize(p);
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<Index, Index>, Index> mid;
    auto midpoint = [&](Index a, Index b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const Point& p = s.points[a];
      const Point& q = s.points[b];
      s.points.push_back(normalize({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2}));
      Index id = static_cast<Index>(s.points.size() - 1);
      mid.emplace(key, id);
      return id;
    };
    std::vector<Tri> next;
    for (const Tri& f : s.surface) {
      Index ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    s.surface = std::move(next);
  }
  return s;
}

// r(θ, φ) = radius * (1 + bump sin(5θ) sin(4φ)), θ polar, φ azimuth; a radial
// graph, so still embedded and outward.
inline Shape bumpy_sphere(int level, double radius, double bump, Point centre = {0, 0, 0}) {
  Shape s = unit_icosphere(level);
  for (auto& p : s.points) {
    double theta = std::acos(std::max(-1.0, std::min(1.0, p[2])));
    double phi = std::atan2(p[1], p[0]);
    double r = radius * (1 + bump * std::sin(5 * theta) * std::sin(4 * phi));
    p = {centre[0] + r * p[0], centre[1] + r * p[1], centre[2] + r * p[2]};
  }
  return s;
}

// Appends shape b (its indices shifted) to a.
inline void append(Shape& a, const Shape& b) {
  Index off = static_cast<Index>(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (const Tri& t : b.surface) a.surface.push_back({t[0] + off, t[1] + off, t[2] + off});
}

// Box [0,sx]×[0,sy]×[0,sz] with each face split into n×n squares, each square
// cut along an alternating diagonal; outward.
inline Shape subdivided_box(int n, double sx, double sy, double sz) {
  Shape s;
  std::map<std::array<int, 3>, Index> ids;
  auto vid = [&](int i, int j, int k) {
    std::array<int, 3> key{i, j, k};
    auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    s.points.push_back({sx * i / n, sy * j / n, sz * k / n});
    Index id = static_cast<Index>(s.points.size() - 1);
    ids.emplace(key, id);
    return id;
  };
  // For each of the 6 faces: fixed axis, value (0 or n), and the two in-plane axes
  // ordered so that (u, v, outward normal) is right-handed.
  struct FaceSpec {
    int axis, value, u, v;
  };
  const FaceSpec faces[6] = {{0, 0, 2, 1}, {0, 1, 1, 2}, {1, 0, 0, 2},
                             {1, 1, 2, 0}, {2, 0, 1, 0}, {2, 1, 0, 1}};
  for (const FaceSpec& f : faces) {
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        auto at = [&](int da, int db) {
          int c[3];
          c[f.axis] = f.value * n;
          c[f.u] = a + da;
          c[f.v] = b + db;
          return vid(c[0], c[1], c[2]);
        };
        Index p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1), p01 = at(0, 1);
        if ((a + b) % 2 == 0) {
          s.surface.push_back({p00, p10, p11});
          s.surface.push_back({p00, p11, p01});
        } else {
          s.surface.push_back({p00, p10, p01});
          s.surface.push_back({p10, p11, p01});
        }
      }
  }
  return s;
}

// Schönhardt's twisted prism (outward): no tetrahedralization of it without a
// new vertex exists.
inline Shape schonhardt(double twist_degrees = 30.0) {
  const double pi = 3.14159265358979323846;
  Shape s;
  const double base[3] = {90.0, 210.0, 330.0};
  for (double a : base) s.points.push_back({std::cos(a * pi / 180), std::sin(a * pi / 180), 0.0});
  for (double a : base) {
    double t = (a + twist_degrees) * pi / 180;
    s.points.push_back({std::cos(t), std::sin(t), 1.2});
  }
  s.surface = {{0, 2, 1}, {3, 4, 5}};
  for (Index i = 0; i < 3; ++i) {
    Index j = (i + 1) % 3;
    s.surface.push_back({i, j, j + 3});
    s.surface.push_back({i, j + 3, i + 3});
  }
  return s;
}

}  // namespace recovery_shapes
