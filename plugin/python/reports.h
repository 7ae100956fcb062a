// Report structures of the core as Python dicts, shared by the bindings.
#pragma once

#include <nanobind/nanobind.h>

#include "lastresort/improve.h"
#include "lastresort/quality.h"

namespace lastresort::python {

// QualityStats as {measure, count, min, max, mean, threshold, below_threshold,
// min_dihedral_deg, max_dihedral_deg, slivers, histogram}.
nanobind::dict stats_dict(const QualityStats& s);

// ImproveOptions from improve_quality's keyword options, as a dict with the
// keys threshold, measure, cavity_budget, max_passes, total_budget,
// time_budget, grow, star_threshold, star_floor, threads (the Python layer fills
// them all).
ImproveOptions improve_options(const nanobind::dict& options);

// ImproveResult as a dict: tets, materials, improved_elements, the unimproved
// elements as arrays (unimproved_tets, _quality, _reason indexing `reasons`,
// _on_surface), nodes, cavities, valid, seconds, quality_before, quality_after.
nanobind::dict improve_dict(ImproveResult r);

}  // namespace lastresort::python
