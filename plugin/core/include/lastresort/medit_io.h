// Reading and writing tetrahedral meshes as files: Medit `.mesh` (ASCII) and
// TetGen `.node` / `.ele` / `.face`.
//
// Indices in memory are 0-based (types.h); the files' own numbering (1-based in
// Medit, the `.node` file's first point number in TetGen) is converted on the way.
// Tets are returned as stored: `orient_tets_positive` fixes files written with the
// opposite orientation convention.
//
// Every malformed file (truncated, bad counts, non-numbers, indices out of range)
// throws Error(parse_error) with a message "FILE:LINE: what"; a file that cannot
// be opened or written throws Error(io_error). Writes are atomic: the text goes to
// a temporary file in the target's folder, which is then renamed over the target,
// so a reader never sees a half-written file.
#pragma once

#include <string>
#include <vector>

#include "lastresort/tet_mesh.h"
#include "lastresort/types.h"

namespace lastresort {

struct TetMeshFile {
  // points; tets (as stored); materials = Medit tet references / TetGen region
  // attributes (#T), empty when the file has none (TetGen without attributes).
  TetMesh mesh;
  std::vector<Tri> triangles;        // Medit `Triangles` / TetGen `.face`, 0-based
  std::vector<Index> triangle_refs;  // #triangles Medit references / TetGen boundary markers, or empty
};

// Medit ASCII `.mesh`: Vertices, Tetrahedra (refs → materials), Triangles (refs →
// triangle_refs). Other known sections (Edges, Corners, Ridges, Normals, ...) are
// skipped; an unknown keyword is a parse error.
TetMeshFile read_medit(const std::string& path);
// Writes Vertices, Triangles (when any) and Tetrahedra; refs are the materials /
// triangle_refs, or 0 when those are empty. Coordinates round-trip exactly.
// Throws Error(invalid_argument) for indices out of range or wrong-sized refs.
void write_medit(const std::string& path, const TetMeshFile& data);

// TetGen: `path` is BASE, BASE.node, BASE.ele or BASE.face; reads BASE.node and
// BASE.ele, and BASE.face when it exists. Numbering may start at 0 or 1 (the
// first point number in `.node`); `.ele` and `.face` use the same numbering.
// Quadratic tets (10 nodes) keep their 4 corners. The first region attribute of
// `.ele` is the material (it must be an integer).
TetMeshFile read_tetgen(const std::string& path);
// Writes BASE.node, BASE.ele (region attribute = material when materials are
// given) and BASE.face (when there are triangles), numbered from 1 as TetGen does.
// `path` is BASE or BASE.node/.ele/.face.
void write_tetgen(const std::string& path, const TetMeshFile& data);

// By extension: `.mesh` → Medit; `.node`, `.ele`, `.face` → TetGen. Throws
// Error(invalid_argument) for any other extension.
TetMeshFile read_tet_mesh_file(const std::string& path);
void write_tet_mesh_file(const std::string& path, const TetMeshFile& data);

// Swaps two vertices of every negatively oriented tet (exact orient3d), so that
// all tets follow the convention of types.h; returns how many were flipped.
// Throws Error(invalid_mesh) naming the flat tets (orient3d == 0) and the tets
// with a vertex index out of range; `mesh` is unchanged when it throws.
Index orient_tets_positive(TetMesh& mesh);

}  // namespace lastresort
