// Conversions between numpy arrays (nanobind ndarrays) and the core's vectors.
// Shapes and dtypes are checked by nanobind; the Python layer (lastresort/_arrays.py)
// converts user input (any integer dtype, lists) before calling in.
#pragma once

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include "lastresort/types.h"

namespace lastresort::python {

namespace nb = nanobind;

using PointsArray = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using TrisArray = nb::ndarray<const std::int32_t, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using TetsArray = nb::ndarray<const std::int32_t, nb::shape<-1, 4>, nb::c_contig, nb::device::cpu>;
using IndexArray = nb::ndarray<const std::int32_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

inline PointsView points_view(const PointsArray& points) {
  return {points.data(), static_cast<Index>(points.shape(0))};
}

template <std::size_t K, class Array>
std::vector<std::array<Index, K>> rows(const Array& array) {
  std::vector<std::array<Index, K>> out(array.shape(0));
  if (!out.empty()) std::memcpy(out.data(), array.data(), out.size() * sizeof(out[0]));
  return out;
}

// The caller's tets in place, not copied (a large mesh's copy was a tenth of a
// recovery's peak memory); the array outlives the call that reads it.
inline TetsView tets_view(const TetsArray& tets) {
  static_assert(sizeof(Tet) == 4 * sizeof(std::int32_t), "tets must be packed");
  return {reinterpret_cast<const Tet*>(tets.data()), static_cast<std::size_t>(tets.shape(0))};
}

inline std::vector<Index> indices(const IndexArray& array) {
  return std::vector<Index>(array.data(), array.data() + array.shape(0));
}

// Hands a vector's buffer to numpy without a copy; numpy frees it.
template <class T>
nb::ndarray<nb::numpy, T> to_numpy(std::vector<T>&& values) {
  auto* owner = new std::vector<T>(std::move(values));
  nb::capsule free_owner(owner, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  return nb::ndarray<nb::numpy, T>(owner->data(), {owner->size()}, free_owner);
}

template <class T, std::size_t K>
nb::ndarray<nb::numpy, T> to_numpy(std::vector<std::array<T, K>>&& rows_in) {
  static_assert(sizeof(std::array<T, K>) == K * sizeof(T), "rows must be packed");
  auto* owner = new std::vector<std::array<T, K>>(std::move(rows_in));
  nb::capsule free_owner(owner, [](void* p) noexcept {
    delete static_cast<std::vector<std::array<T, K>>*>(p);
  });
  T* data = owner->empty() ? nullptr : owner->front().data();
  return nb::ndarray<nb::numpy, T>(data, {owner->size(), K}, free_owner);
}

template <class T, std::size_t K>
nb::ndarray<nb::numpy, T> to_numpy(const std::vector<std::array<T, K>>& rows_in) {
  return to_numpy(std::vector<std::array<T, K>>(rows_in));
}

template <class T>
nb::ndarray<nb::numpy, T> to_numpy(const std::vector<T>& values) {
  return to_numpy(std::vector<T>(values));
}

// Registrations of each part of the API (one file each).
void bind_predicates(nb::module_& m);
void bind_mesh(nb::module_& m);
void bind_delaunay(nb::module_& m);
void bind_cavity(nb::module_& m);
void bind_recovery(nb::module_& m);
void bind_improve(nb::module_& m);

}  // namespace lastresort::python
