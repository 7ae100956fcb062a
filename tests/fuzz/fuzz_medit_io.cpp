// The file readers of medit_io.h on arbitrary bytes. The first byte picks the
// format: even → Medit .mesh (the rest is the file); odd → TetGen, the rest
// split at 0x1f bytes into BASE.node, BASE.ele and (when present) BASE.face.
// Properties: only lastresort::Error(parse_error) escapes; what is read is
// consistent (indices in range, finite coordinates, refs sized) and survives
// a write/read round trip unchanged; orient_tets_positive either names bad
// tets or leaves every tet positive.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "fuzz_input.h"
#include "fuzz_oracle.h"
#include "lastresort/errors.h"
#include "lastresort/medit_io.h"
#include "lastresort/predicates.h"

using namespace lastresort;

namespace {

std::string scratch_dir() {
  static const std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string templ = std::string(base && *base ? base : "/tmp") + "/fuzz_medit_io.XXXXXX";
    if (!::mkdtemp(templ.data())) std::abort();
    return templ;
  }();
  static const bool cleanup_registered = [] {
    std::atexit([] {
      for (const char* name : {"in.mesh", "in.node", "in.ele", "in.face", "out.mesh", "out.node", "out.ele",
                               "out.face"})
        std::remove((dir + "/" + name).c_str());
      ::rmdir(dir.c_str());
    });
    return true;
  }();
  (void)cleanup_registered;
  return dir;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) std::abort();  // the scratch folder must be writable
}

void check_consistent(const TetMeshFile& f) {
  const auto n = static_cast<Index>(f.mesh.points.size());
  for (const Point& p : f.mesh.points)
    for (double c : p) FUZZ_CHECK(std::isfinite(c), "non-finite coordinate read");
  for (const Tet& t : f.mesh.tets)
    for (Index v : t) FUZZ_CHECK(v >= 0 && v < n, "tet vertex %d out of [0,%d)", v, n);
  for (const Tri& t : f.triangles)
    for (Index v : t) FUZZ_CHECK(v >= 0 && v < n, "triangle vertex %d out of [0,%d)", v, n);
  FUZZ_CHECK(f.mesh.materials.empty() || f.mesh.materials.size() == f.mesh.tets.size(),
             "%zu materials for %zu tets", f.mesh.materials.size(), f.mesh.tets.size());
  FUZZ_CHECK(f.triangle_refs.empty() || f.triangle_refs.size() == f.triangles.size(),
             "%zu refs for %zu triangles", f.triangle_refs.size(), f.triangles.size());
}

bool same(const TetMeshFile& a, const TetMeshFile& b, bool medit) {
  // Medit writes 0 refs when there are none; TetGen writes no attributes then.
  const auto refs = [&](const std::vector<Index>& r, std::size_t count) {
    return r.empty() && medit ? std::vector<Index>(count, 0) : r;
  };
  return a.mesh.points == b.mesh.points && a.mesh.tets == b.mesh.tets &&
         refs(a.mesh.materials, a.mesh.tets.size()) == refs(b.mesh.materials, b.mesh.tets.size()) &&
         a.triangles == b.triangles &&
         refs(a.triangle_refs, a.triangles.size()) == refs(b.triangle_refs, b.triangles.size());
}

void check_orientation_fix(TetMesh mesh) {
  const TetMesh before = mesh;
  try {
    orient_tets_positive(mesh);
  } catch (const Error& e) {
    // invalid_mesh: flat or out-of-range tets; invalid_argument: coordinate
    // magnitudes spanning more than 2^200, beyond the exact predicates (vertices named).
    FUZZ_CHECK(e.code() == ErrorCode::invalid_mesh ||
                   (e.code() == ErrorCode::invalid_argument && e.element_kind() == ElementKind::vertex),
               "orient_tets_positive threw %s", to_string(e.code()));
    FUZZ_CHECK(!e.elements().empty(), "orient_tets_positive names no tet");
    FUZZ_CHECK(mesh.tets == before.tets, "orient_tets_positive changed the mesh and threw");
    return;
  }
  // Out-of-range coordinates are scaled by a power of two into the predicates'
  // exact range, so every tet must now be positive whatever the magnitudes.
  for (const Tet& t : mesh.tets)
    FUZZ_CHECK(fuzz::exact_orient3d(mesh.points[t[0]].data(), mesh.points[t[1]].data(),
                                    mesh.points[t[2]].data(), mesh.points[t[3]].data()) > 0,
               "a tet is not positive after orient_tets_positive");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool medit = data[0] % 2 == 0;
  const std::string body(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::string dir = scratch_dir();
  std::string path;
  if (medit) {
    path = dir + "/in.mesh";
    write_file(path, body);
  } else {
    std::string parts[3];
    int part = 0;
    for (char c : body) {
      if (c == '\x1f' && part < 2) ++part;
      else parts[part] += c;
    }
    path = dir + "/in.node";
    write_file(dir + "/in.node", parts[0]);
    write_file(dir + "/in.ele", parts[1]);
    if (part == 2) write_file(dir + "/in.face", parts[2]);
    else std::remove((dir + "/in.face").c_str());
  }
  TetMeshFile read;
  try {
    read = read_tet_mesh_file(path);
  } catch (const Error& e) {
    FUZZ_CHECK(e.code() == ErrorCode::parse_error, "reader threw %s: %s", to_string(e.code()), e.what());
    FUZZ_CHECK(std::string(e.what()).rfind(path.substr(0, path.size() - 5), 0) == 0,
               "parse error does not start with the file name: %s", e.what());
    return 0;
  }
  check_consistent(read);
  check_orientation_fix(read.mesh);

  // Round trip through the writer of the same format.
  const std::string out = dir + (medit ? "/out.mesh" : "/out.node");
  std::remove((dir + "/out.face").c_str());  // a stale .face would be read back
  write_tet_mesh_file(out, read);
  const TetMeshFile again = read_tet_mesh_file(out);
  FUZZ_CHECK(same(read, again, medit), "write/read round trip changed the mesh");
  return 0;
}
