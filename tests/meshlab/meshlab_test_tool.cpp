// Prints what the core says about a tet mesh file and a surface, for the
// meshlabserver tests to compare the plugin's saved PLY with:
//   missing TETS SURFACE         indices of SURFACE's triangles that are not tet faces
//   quality TETS THRESHOLD       "tet quality" for each tet with quality <= THRESHOLD
//   recover TETS SURFACE THRESHOLD   a line of counts, then the unrecovered faces
//   delaunay POINTS OUT.mesh     writes the Delaunay tetrahedralization of POINTS ("x y z" lines)
// TETS is .mesh/.node/.ele; SURFACE is a text file of triangles "i j k" over TETS's points.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "lastresort/analysis.h"
#include "lastresort/boundary_recovery.h"
#include "lastresort/delaunay.h"
#include "lastresort/errors.h"
#include "lastresort/medit_io.h"
#include "lastresort/quality.h"

namespace {

std::vector<lastresort::Tri> read_triangles(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw lastresort::Error(lastresort::ErrorCode::io_error, "cannot open " + path);
  std::vector<lastresort::Tri> tris;
  lastresort::Tri t;
  while (in >> t[0] >> t[1] >> t[2]) tris.push_back(t);
  return tris;
}

int usage() {
  std::fprintf(stderr,
               "usage: missing TETS SURFACE | quality TETS THRESHOLD | recover TETS SURFACE THRESHOLD | "
               "delaunay POINTS OUT.mesh\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) return usage();
  const std::string command = argv[1];
  try {
    if (command == "delaunay") {
      std::ifstream in(argv[2]);
      lastresort::TetMeshFile file;
      lastresort::Point p;
      while (in >> p[0] >> p[1] >> p[2]) file.mesh.points.push_back(p);
      file.mesh.tets = lastresort::delaunay(lastresort::view(file.mesh.points)).tets;
      lastresort::write_medit(argv[3], file);
      return 0;
    }
    lastresort::TetMesh mesh = lastresort::read_tet_mesh_file(argv[2]).mesh;
    lastresort::orient_tets_positive(mesh);
    if (command == "missing") {
      for (lastresort::Index f : lastresort::missing_faces(mesh.tets, read_triangles(argv[3])))
        std::printf("%d\n", f);
    } else if (command == "quality") {
      const double threshold = std::strtod(argv[3], nullptr);
      const auto q = lastresort::tet_qualities(lastresort::view(mesh.points), mesh.tets);
      for (std::size_t t = 0; t < q.size(); ++t)
        if (q[t] <= threshold) std::printf("%zu %.17g\n", t, q[t]);
    } else if (command == "recover" && argc == 5) {
      lastresort::RecoveryOptions options;
      options.threshold = std::strtod(argv[4], nullptr);
      const auto r = lastresort::recover_boundary(lastresort::view(mesh.points), mesh.tets, read_triangles(argv[3]),
                                                  mesh.materials, options);
      std::printf("before %d after %d tets %zu valid %d\n", r.missing_faces_before, r.missing_faces_after,
                  r.tets.size(), r.valid ? 1 : 0);
      for (const auto& u : r.unrecovered) std::printf("%d\n", u.face);
    } else {
      return usage();
    }
  } catch (const lastresort::Error& e) {
    std::fprintf(stderr, "error [%s]: %s\n", lastresort::to_string(e.code()), e.what());
    return 1;
  }
  return 0;
}
