#include "lastresort/errors.h"

namespace lastresort {

const char* to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::invalid_argument: return "invalid_argument";
    case ErrorCode::non_finite: return "non_finite";
    case ErrorCode::duplicate_points: return "duplicate_points";
    case ErrorCode::degenerate_input: return "degenerate_input";
    case ErrorCode::open_surface: return "open_surface";
    case ErrorCode::non_manifold: return "non_manifold";
    case ErrorCode::inconsistent_orientation: return "inconsistent_orientation";
    case ErrorCode::degenerate_triangle: return "degenerate_triangle";
    case ErrorCode::duplicate_triangle: return "duplicate_triangle";
    case ErrorCode::self_intersection: return "self_intersection";
    case ErrorCode::unmatched_vertex: return "unmatched_vertex";
    case ErrorCode::invalid_mesh: return "invalid_mesh";
    case ErrorCode::parse_error: return "parse_error";
    case ErrorCode::io_error: return "io_error";
    case ErrorCode::internal: return "internal";
  }
  return "unknown";
}

const char* to_string(ElementKind kind) {
  switch (kind) {
    case ElementKind::none: return "none";
    case ElementKind::vertex: return "vertex";
    case ElementKind::edge: return "edge";
    case ElementKind::face: return "face";
    case ElementKind::tet: return "tet";
  }
  return "unknown";
}

}  // namespace lastresort
