"""Inputs for the MeshLab plugin's tests and screenshot: a bumpy sphere surface
(PLY, float32 as MeshLab reads it) and tet meshes of its vertices (Medit, doubles).

    python3 tests/meshlab/sample_inputs.py OUT_DIR   writes surface.ply, tets.mesh (scipy Delaunay)
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np


def icosphere(subdivisions: int):
    t = (1 + 5 ** 0.5) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
             (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
             (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    verts = [np.array(v, float) / np.linalg.norm(v) for v in verts]
    for _ in range(subdivisions):
        midpoint = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in midpoint:
                m = verts[a] + verts[b]
                verts.append(m / np.linalg.norm(m))
                midpoint[key] = len(verts) - 1
            return midpoint[key]

        new_faces = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            new_faces += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new_faces
    return np.array(verts), np.array(faces, dtype=np.int64)


def bumpy_sphere():
    """A closed, outward-oriented, non-convex surface (points are doubles that
    float32 does not represent) whose Delaunay tetrahedralization misses faces."""
    v, f = icosphere(2)
    x, y, z = v.T
    # A radial graph over the sphere (so embedded), squashed: about 50 of its 320
    # triangles are not Delaunay faces.
    radius = 1 + 0.4 * np.sin(5 * x + 0.4) * np.sin(5 * y + 0.1) * np.sin(5 * z + 0.7)
    points = v * radius[:, None] * np.array([1.5, 1.0, 0.5]) * 1.2345678901 + np.array([0.1, -0.2, 0.3])
    return points, f


def write_surface_ply(path: Path, points: np.ndarray, faces: np.ndarray) -> None:
    lines = ["ply", "format ascii 1.0", f"element vertex {len(points)}", "property float x",
             "property float y", "property float z", f"element face {len(faces)}",
             "property list uchar int vertex_indices", "end_header"]
    lines += [" ".join(repr(float(np.float32(c))) for c in p) for p in points]
    lines += ["3 %d %d %d" % tuple(t) for t in faces]
    path.write_text("\n".join(lines) + "\n")


def write_medit(path: Path, points: np.ndarray, tets: np.ndarray) -> None:
    lines = ["MeshVersionFormatted 2", "Dimension 3", "Vertices", str(len(points))]
    lines += ["%.17g %.17g %.17g 0" % tuple(p) for p in points]
    lines += ["Tetrahedra", str(len(tets))]
    lines += ["%d %d %d %d 1" % tuple(t + 1) for t in tets]
    lines.append("End")
    path.write_text("\n".join(lines) + "\n")


def write_sample(out: Path) -> None:
    from scipy.spatial import Delaunay

    out.mkdir(parents=True, exist_ok=True)
    points, faces = bumpy_sphere()
    write_surface_ply(out / "surface.ply", points, faces)
    write_medit(out / "tets.mesh", points, Delaunay(points).simplices.astype(np.int64))


if __name__ == "__main__":
    write_sample(Path(sys.argv[1]))
