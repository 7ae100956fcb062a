#include "filter_lastresort.h"

#include <vcg/complex/algorithms/update/color.h>

#include <algorithm>
#include <string>
#include <vector>

#include "lastresort_filters.h"

namespace lr = lastresort::meshlab;

namespace {

// The layer's live vertices and faces as plain arrays; `face_of[i]` is the
// position in cm.face of compact face i (MeshLab may hold deleted elements).
struct LayerArrays {
  lr::SurfaceLayer layer;
  std::vector<CMeshO::FacePointer> faces;
  std::vector<CMeshO::VertexPointer> vertices;
};

LayerArrays read_layer(CMeshO& cm) {
  LayerArrays a;
  std::vector<lastresort::Index> compact(cm.vert.size(), -1);
  for (std::size_t i = 0; i < cm.vert.size(); ++i) {
    CVertexO& v = cm.vert[i];
    if (v.IsD()) continue;
    compact[i] = static_cast<lastresort::Index>(a.vertices.size());
    a.vertices.push_back(&v);
    a.layer.vertices.push_back({v.P()[0], v.P()[1], v.P()[2]});
  }
  for (CFaceO& f : cm.face) {
    if (f.IsD()) continue;
    a.faces.push_back(&f);
    a.layer.faces.push_back({compact[vcg::tri::Index(cm, f.V(0))], compact[vcg::tri::Index(cm, f.V(1))],
                             compact[vcg::tri::Index(cm, f.V(2))]});
  }
  return a;
}

// The default tet mesh: a .mesh (or TetGen .node) file beside the layer's file with its name.
QString tet_file_beside(const MeshModel* mm) {
  if (mm == nullptr || mm->fullName().isEmpty()) return "";
  const QFileInfo layer_file(mm->fullName());
  for (const char* ext : {".mesh", ".node"}) {
    const QFileInfo candidate(layer_file.dir(), layer_file.completeBaseName() + ext);
    if (candidate.exists()) return candidate.absoluteFilePath();
  }
  return "";
}

std::vector<lr::FloatPoint> read_points(CMeshO& cm) {
  std::vector<lr::FloatPoint> points;
  for (CVertexO& v : cm.vert)
    if (!v.IsD()) points.push_back({v.P()[0], v.P()[1], v.P()[2]});
  return points;
}

void apply_selection(MeshModel& mm, const LayerArrays& a, const lr::Outcome& out) {
  vcg::tri::UpdateSelection<CMeshO>::FaceClear(mm.cm);
  vcg::tri::UpdateSelection<CMeshO>::VertexClear(mm.cm);
  for (lastresort::Index f : out.selected_faces) a.faces[f]->SetS();
  for (lastresort::Index v : out.selected_vertices) a.vertices[v]->SetS();
}

void add_layer(MeshDocument& md, const lr::NewLayer& layer) {
  MeshModel* mm = md.addNewMesh("", QString::fromStdString(layer.name), false);
  CMeshO& cm = mm->cm;
  auto vi = vcg::tri::Allocator<CMeshO>::AddVertices(cm, layer.points.size());
  for (const lastresort::Point& p : layer.points) {
    // MeshLab is float: the layer shows the tet file's doubles rounded.
    vi->P() = Point3m(Scalarm(p[0]), Scalarm(p[1]), Scalarm(p[2]));
    ++vi;
  }
  auto fi = vcg::tri::Allocator<CMeshO>::AddFaces(cm, layer.faces.size());
  for (const lastresort::Tri& f : layer.faces) {
    for (int k = 0; k < 3; ++k) fi->V(k) = &cm.vert[f[k]];
    ++fi;
  }
  if (!layer.face_quality.empty()) {
    mm->updateDataMask(MeshModel::MM_FACEQUALITY | MeshModel::MM_FACECOLOR);
    Scalarm lo = 1, hi = 0;
    for (std::size_t f = 0; f < layer.face_quality.size(); ++f) {
      cm.face[f].Q() = Scalarm(layer.face_quality[f]);
      lo = std::min(lo, cm.face[f].Q());
      hi = std::max(hi, cm.face[f].Q());
    }
    // Red for the worst tet, blue for the best of the layer.
    vcg::tri::UpdateColor<CMeshO>::PerFaceQualityRamp(cm, lo, hi > lo ? hi : lo + Scalarm(1e-6));
  }
  if (layer.selected) {
    vcg::tri::UpdateSelection<CMeshO>::FaceAll(cm);
    vcg::tri::UpdateSelection<CMeshO>::VertexAll(cm);
  }
  vcg::tri::UpdateBounding<CMeshO>::Box(cm);
  vcg::tri::UpdateNormal<CMeshO>::PerVertexNormalizedPerFaceNormalized(cm);
}

}  // namespace

FilterLastResortPlugin::FilterLastResortPlugin() {
  typeList << FP_SELECT_MISSING << FP_SELECT_LOW_QUALITY << FP_RECOVER << FP_IMPROVE;
  for (FilterIDType t : typeList) actionList << new QAction(filterName(t), this);
}

QString FilterLastResortPlugin::pluginName() const { return "FilterLastResort"; }

QString FilterLastResortPlugin::filterName(FilterIDType filter) const {
  switch (filter) {
    case FP_SELECT_MISSING: return "Select Missing Boundary Faces";
    case FP_SELECT_LOW_QUALITY: return "Select Low-Quality Tetrahedra";
    case FP_RECOVER: return "Tetrahedral Boundary Recovery (LAST RESORT)";
    case FP_IMPROVE: return "Tetrahedral Quality Improvement (LAST RESORT)";
  }
  return "";
}

QString FilterLastResortPlugin::filterInfo(FilterIDType filter) const {
  const QString tets =
      "<br>The tet mesh is read from a Medit <i>.mesh</i> or TetGen <i>.node/.ele</i> file, or made as the "
      "Delaunay tetrahedralization of this layer's vertices (plus an optional point-cloud layer inside). "
      "MeshLab stores float coordinates: each vertex is matched to the tet point within float rounding, and "
      "the tet file's exact doubles are used.";
  const QString paper =
      "<br><br>See: <i>the LAST RESORT method</i>: boundary recovery and quality repair of tetrahedral meshes "
      "that adds no vertex, by exhaustive cavity search.";
  switch (filter) {
    case FP_SELECT_MISSING:
      return "Selects the faces of this layer (and their vertices) that are not faces of the tet mesh." + tets;
    case FP_SELECT_LOW_QUALITY:
      return "Adds a layer <b>low-quality tetrahedra</b> with the faces of the tets whose quality "
             "(volume ratio: 1 regular, 0 flat) is at most the threshold, selected, with the tet's "
             "quality as face quality and colour." + tets;
    case FP_RECOVER:
      return "Recovers every face of this closed surface layer as a face of the tet mesh without adding a "
             "vertex, and drops the tets outside. Faces that cannot be recovered are selected. Adds the layers "
             "<b>boundary before</b>, <b>boundary after</b> and <b>low-quality tetrahedra</b>; optionally "
             "writes the result to a tet mesh file." + tets + paper;
    case FP_IMPROVE:
      return "Improves the worst tets of the tet mesh by re-filling cavities around them without adding a "
             "vertex, keeping this layer's faces." + tets + paper;
  }
  return "";
}

MeshFilterInterface::FilterClass FilterLastResortPlugin::getClass(QAction* a) {
  switch (ID(a)) {
    case FP_SELECT_MISSING: return MeshFilterInterface::Selection;
    case FP_SELECT_LOW_QUALITY: return FilterClass(MeshFilterInterface::Selection | MeshFilterInterface::Quality);
    default: return MeshFilterInterface::Remeshing;
  }
}

MeshFilterInterface::FILTER_ARITY FilterLastResortPlugin::filterArity(QAction*) const { return FIXED; }

int FilterLastResortPlugin::getPreConditions(QAction* a) const {
  return ID(a) == FP_SELECT_LOW_QUALITY ? MeshModel::MM_NONE : MeshModel::MM_FACENUMBER;
}

int FilterLastResortPlugin::postCondition(QAction*) const {
  return MeshModel::MM_FACEFLAGSELECT | MeshModel::MM_VERTFLAGSELECT;
}

void FilterLastResortPlugin::initParameterSet(QAction* a, MeshDocument& md, RichParameterList& par) {
  par.addParam(RichOpenFile("tet_mesh_file", tet_file_beside(md.mm()), QStringList("Tet meshes (*.mesh *.node *.ele)"),
                            "Tet mesh file",
                            "Medit .mesh or TetGen .node/.ele file of the tet mesh (over this layer's vertices); "
                            "by default the one beside the layer's file with its name. Not used when the "
                            "Delaunay option is checked."));
  par.addParam(RichBool("delaunay", false, "Tetrahedralize this layer's vertices (Delaunay)",
                        "Use the Delaunay tetrahedralization of this layer's vertices (and of the interior "
                        "points layer) instead of a tet mesh file."));
  par.addParam(RichMesh("interior_points", md.mm(), &md, "Interior points layer",
                        "With the Delaunay option: a layer whose vertices are added inside. Choose this layer "
                        "itself for none."));
  const int id = ID(a);
  const lr::FilterKind kind = id == FP_SELECT_LOW_QUALITY ? lr::FilterKind::select_low_quality
                              : id == FP_RECOVER          ? lr::FilterKind::recover
                                                          : lr::FilterKind::improve;
  if (id != FP_SELECT_MISSING)
    par.addParam(RichFloat("threshold", float(lr::default_threshold(kind)), "Quality threshold",
                           "Volume ratio (1 for the regular tet, 0 for a flat one). Selection: tets at or below "
                           "it. Recovery and improvement: new tets must be above it."));
  if (id == FP_RECOVER || id == FP_IMPROVE)
    par.addParam(RichSaveFile("output_tet_mesh_file", "", "*.mesh", "Output tet mesh file",
                              "Write the resulting tet mesh here (.mesh, .node or .ele); empty: do not write."));
  if (id == FP_RECOVER || id == FP_IMPROVE)
    par.addParam(RichFloat("time_budget", 0.0f, "Time budget (s)",
                           "Stop after this many seconds and keep what is done (faces still missing are "
                           "reported and selected); 0: no limit. With a limit the result depends on the "
                           "machine's speed."));
  if (id == FP_RECOVER)
    par.addParam(RichBool("improve_after", false, "Improve after recovery",
                          "Run the quality improvement on the recovered mesh."));
  if (id == FP_RECOVER)
    par.addParam(RichFloat("improve_threshold", float(lr::default_threshold(lr::FilterKind::improve)),
                           "Improvement threshold",
                           "The tets at or below this quality are improved (with 'improve after recovery') "
                           "and shown in the 'low-quality tetrahedra' layer."));
}

bool FilterLastResortPlugin::applyFilter(QAction* a, MeshDocument& md, const RichParameterList& par,
                                         vcg::CallBackPos*) {
  MeshModel* mm = md.mm();
  if (mm == nullptr) {
    errorMessage = "no current layer";
    return false;
  }
  const int id = ID(a);
  LayerArrays arrays = read_layer(mm->cm);
  lr::TetSource source;
  source.tet_file = par.getOpenFileName("tet_mesh_file").toStdString();
  source.delaunay = par.getBool("delaunay");
  MeshModel* interior = par.getMesh("interior_points");
  if (source.delaunay && interior != nullptr && interior != mm) source.interior_points = read_points(interior->cm);
  lr::FilterParams params;
  if (par.hasParameter("threshold")) params.threshold = par.getFloat("threshold");
  if (par.hasParameter("output_tet_mesh_file"))
    params.output_file = par.getSaveFileName("output_tet_mesh_file").toStdString();
  if (par.hasParameter("improve_after")) params.improve_after = par.getBool("improve_after");
  if (par.hasParameter("improve_threshold")) params.improve_threshold = par.getFloat("improve_threshold");
  if (par.hasParameter("time_budget")) params.time_budget = std::max(0.0f, par.getFloat("time_budget"));

  lr::Outcome out;
  switch (id) {
    case FP_SELECT_MISSING: out = lr::select_missing_faces(arrays.layer, source); break;
    case FP_SELECT_LOW_QUALITY: out = lr::select_low_quality_tets(arrays.layer, source, params); break;
    case FP_RECOVER: out = lr::recover_boundary_filter(arrays.layer, source, params); break;
    case FP_IMPROVE: out = lr::improve_quality_filter(arrays.layer, source, params); break;
    default: errorMessage = "unknown filter"; return false;
  }
  // Selections and layers also on failure: they show the offending elements.
  if (id != FP_SELECT_LOW_QUALITY || !out.ok) apply_selection(*mm, arrays, out);
  for (const lr::NewLayer& layer : out.layers) add_layer(md, layer);
  for (const std::string& line : out.log) Log(line);
  if (!out.ok) {
    errorMessage = QString::fromStdString(out.error);
    return false;
  }
  return true;
}

MESHLAB_PLUGIN_NAME_EXPORTER(FilterLastResortPlugin)
