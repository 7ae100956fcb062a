// Basic types shared by every part of the core.
//
// Conventions, stated once for the whole library:
// - Points are #P×3 double arrays, row-major; a point index is an `Index`.
// - A tetrahedron (a,b,c,d) is *positively oriented* when
//       det[b-a, c-a, d-a] > 0,
//   i.e. d lies on the side of triangle (a,b,c) that its right-hand normal
//   (b-a)×(c-a) points to. Every tet the core returns is positively oriented.
// - The four faces of a positive tet, oriented outward (counter-clockwise seen
//   from outside), are kTetFaces[i] = face opposite local vertex i.
// - A closed surface triangle (i,j,k) is oriented outward: counter-clockwise
//   seen from outside, so its right-hand normal points out of the enclosed volume.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace lastresort {

using Index = std::int32_t;
using Point = std::array<double, 3>;
using Tri = std::array<Index, 3>;
using Tet = std::array<Index, 4>;
using Edge = std::array<Index, 2>;

// Local vertex indices of the outward-oriented face opposite vertex i of a positive tet.
inline constexpr std::array<std::array<int, 3>, 4> kTetFaces = {{
    {1, 2, 3},
    {0, 3, 2},
    {0, 1, 3},
    {0, 2, 1},
}};

// A read-only view of #P×3 row-major doubles, as numpy and std::vector<Point> both provide.
struct PointsView {
  const double* data = nullptr;
  Index count = 0;
  const double* operator[](Index i) const { return data + 3 * static_cast<std::int64_t>(i); }
};

inline PointsView view(const std::vector<Point>& points) {
  return {points.empty() ? nullptr : points.front().data(), static_cast<Index>(points.size())};
}

// A read-only view of #T×4 row-major tet indices, as numpy and std::vector<Tet>
// both provide (C++17 has no std::span). It converts from a std::vector<Tet>,
// so a function that takes it takes a vector as well; bindings pass a caller's
// array without copying it.
class TetsView {
 public:
  TetsView() = default;
  TetsView(const Tet* data, std::size_t size) : data_(data), size_(size) {}
  TetsView(const std::vector<Tet>& tets)  // NOLINT(google-explicit-constructor): by design
      : data_(tets.data()), size_(tets.size()) {}
  // For a call's argument, as in f({{0, 1, 2, 3}}): the list lives until the
  // call returns, and a view kept past that would dangle.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winit-list-lifetime"
#endif
  TetsView(std::initializer_list<Tet> tets)  // NOLINT(google-explicit-constructor)
      : data_(tets.begin()), size_(tets.size()) {}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

  const Tet* data() const { return data_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const Tet& operator[](std::size_t i) const { return data_[i]; }
  const Tet* begin() const { return data_; }
  const Tet* end() const { return data_ + size_; }

 private:
  const Tet* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace lastresort
