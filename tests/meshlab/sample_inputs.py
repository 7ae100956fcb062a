"""Inputs for the MeshLab plugin's tests and screenshot: a bumpy sphere surface
(PLY, float32 as MeshLab reads it) and tet meshes of its vertices (Medit, doubles).

    python3 tests/meshlab/sample_inputs.py OUT_DIR   writes surface.ply, tets.mesh (scipy Delaunay)
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np


def _make_samples():
    """The bundled samples' generator (sample_meshes/make_samples.py), for its icosphere."""
    import importlib.util

    path = Path(__file__).resolve().parents[2] / "sample_meshes" / "make_samples.py"
    spec = importlib.util.spec_from_file_location("make_samples", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def icosphere(subdivisions: int):
    return _make_samples().icosphere(subdivisions)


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
