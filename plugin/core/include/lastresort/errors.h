// Exceptions thrown by the core. Each carries the offending elements so that
// adapters can name them (Python attribute, MeshLab selection, CLI report).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "lastresort/types.h"

namespace lastresort {

// What the indices in Error::elements refer to.
enum class ElementKind { none, vertex, edge, face, tet };

enum class ErrorCode {
  invalid_argument,      // wrong shape, index out of range, empty input
  non_finite,            // NaN or infinite coordinates
  duplicate_points,      // two input points with identical coordinates
  degenerate_input,      // e.g. all points coplanar: no tetrahedron exists
  open_surface,          // border edges (elements: edges)
  non_manifold,          // an edge in more than two triangles (elements: edges)
  inconsistent_orientation,  // neighbouring triangles disagree (elements: faces)
  degenerate_triangle,   // zero-area or repeated-vertex triangle (elements: faces)
  duplicate_triangle,    // the same vertex triple twice (elements: faces)
  self_intersection,     // triangles that cross or overlap (elements: faces)
  unmatched_vertex,      // surface vertex with no tet point (elements: vertices)
  invalid_mesh,          // inverted tets, non-conforming faces (elements: tets)
  parse_error,           // malformed file
  io_error,              // file cannot be read or written
  internal,              // a broken invariant in the core: a bug, please report
};

const char* to_string(ErrorCode code);
const char* to_string(ElementKind kind);

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message, ElementKind kind = ElementKind::none,
        std::vector<std::vector<Index>> elements = {})
      : std::runtime_error(message), code_(code), kind_(kind), elements_(std::move(elements)) {}

  ErrorCode code() const noexcept { return code_; }
  ElementKind element_kind() const noexcept { return kind_; }
  // Each entry is one offending element: {v} for a vertex, {i,j} for an edge,
  // {i,j,k} for a triangle given by vertices, or {f} / {t} for an index into the input array.
  const std::vector<std::vector<Index>>& elements() const noexcept { return elements_; }

 private:
  ErrorCode code_;
  ElementKind kind_;
  std::vector<std::vector<Index>> elements_;
};

}  // namespace lastresort
