// Report structures of the core as Python dicts, shared by the bindings.
#pragma once

#include <nanobind/nanobind.h>

#include "lastresort/quality.h"

namespace lastresort::python {

// QualityStats as {measure, count, min, max, mean, threshold, below_threshold,
// min_dihedral_deg, max_dihedral_deg, slivers, histogram}.
nanobind::dict stats_dict(const QualityStats& s);

}  // namespace lastresort::python
