// The MeshLab filters' work, without MeshLab: a layer comes in as plain arrays,
// the core does the work, and an Outcome says what to select, which layers to
// add and what to log. filter_lastresort.cpp only converts between MeshLab's
// types and these, so a port to another MeshLab API touches that file alone.
#pragma once

#include <string>
#include <vector>

#include "lastresort/quality.h"
#include "lastresort/tet_mesh.h"
#include "lastresort/types.h"
#include "point_matching.h"

namespace lastresort::meshlab {

// A MeshLab layer: float32 vertices, triangles over them.
struct SurfaceLayer {
  std::vector<FloatPoint> vertices;
  std::vector<Tri> faces;
};

// Where the tet mesh comes from.
struct TetSource {
  std::string tet_file;   // Medit .mesh or TetGen .node/.ele (read by medit_io)
  bool delaunay = false;  // instead: the Delaunay tetrahedralization of the layer's vertices
  std::vector<FloatPoint> interior_points;  // with `delaunay`: more points inside (a point-cloud layer)
};

struct FilterParams {
  // Quality threshold (volume ratio): selection takes tets at or below it; recovery
  // fills and improvement results must be above it. Defaults: default_threshold().
  double threshold = 0.1;
  QualityMeasure measure = QualityMeasure::volume_ratio;
  std::string output_file;     // write the resulting tet mesh here (.mesh/.node/.ele), or ""
  bool improve_after = false;  // recovery: run the quality improvement on its result
  // Recovery: the improvement's targets (quality at or below this), and the tets
  // its "low-quality tetrahedra" layer shows.
  double improve_threshold = 0.3;
  // Recovery and improvement: seconds before stopping with what is done (0: no limit).
  double time_budget = 0.0;
};

// A new layer to add: triangles over its own points (the tet file's doubles).
struct NewLayer {
  std::string name;
  std::vector<Point> points;
  std::vector<Tri> faces;
  std::vector<double> face_quality;  // #faces, or empty
  bool selected = false;             // select all its faces and vertices
};

struct Outcome {
  bool ok = true;
  std::string error;                     // when !ok: the message for the user
  std::vector<Index> selected_faces;     // of the input layer, ascending
  std::vector<Index> selected_vertices;  // of the input layer, ascending
  std::vector<NewLayer> layers;
  std::vector<std::string> log;
};

enum class FilterKind { select_missing, select_low_quality, recover, improve };
// The threshold a filter starts with: the core's default for recovery and
// improvement (RecoveryOptions, ImproveOptions), 0.1 for the selection.
double default_threshold(FilterKind kind);

// "Select Missing Boundary Faces": the layer's faces that are not tet faces.
Outcome select_missing_faces(const SurfaceLayer& layer, const TetSource& source);

// "Select Low-Quality Tetrahedra": a layer with the faces of the tets whose
// quality is <= threshold, face quality = the tet's quality.
Outcome select_low_quality_tets(const SurfaceLayer& layer, const TetSource& source,
                                const FilterParams& params);

// "Tetrahedral Boundary Recovery (LAST RESORT)": recover_boundary over the
// layer as Θ; selects the faces still missing, adds "boundary before",
// "boundary after" and "low-quality tetrahedra".
Outcome recover_boundary_filter(const SurfaceLayer& layer, const TetSource& source,
                                const FilterParams& params);

// "Tetrahedral Quality Improvement (LAST RESORT)": improve_quality keeping the
// layer's faces; adds "low-quality tetrahedra" of the result.
Outcome improve_quality_filter(const SurfaceLayer& layer, const TetSource& source,
                               const FilterParams& params);

}  // namespace lastresort::meshlab
