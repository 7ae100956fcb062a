// The library's work mesh over a valid tet mesh, for tests of its internals.
#pragma once

#include <array>
#include <vector>

#include "internal/carving.h"
#include "internal/input_mesh.h"

namespace lastresort::testing {

inline internal::WorkMesh work_mesh_of(const std::vector<Point>& points,
                                       const std::vector<Tet>& tets) {
  std::vector<std::array<Index, 4>> adjacency;
  internal::require_conforming_mesh(view(points), tets, "test", &adjacency);
  return internal::WorkMesh(view(points), tets, {}, std::move(adjacency));
}

}  // namespace lastresort::testing
