"""Makes the bundled sample surfaces (all synthetic, public domain, no external data).

    python sample_meshes/make_samples.py [--out DIR]

- folded_sphere.ply: a "brain-like" folded surface (icosphere, 4 subdivisions,
  radius modulated by interfering waves: deep narrow folds), 2,562 vertices,
  5,120 triangles; the Delaunay of its vertices misses about 17% of its
  triangles (865). The README's default. Star-shaped, so never self-intersecting.
- folded_sphere_small.ply: the same folds on 3 subdivisions (642 vertices,
  1,280 triangles, 226 missing from the Delaunay).
- nested_shells.ply: two materials: a folded outer shell and a smaller inner
  sphere (rotated so its vertices do not line up with the outer ones).
- twin_boxes.ply: two boxes sharing an interface (the shared triangles listed once):
  a non-manifold multi-material surface of 3 regions counting the exterior.
- schonhardt.ply: Schönhardt's twisted prism, which no tetrahedralization without
  new vertices exists for: the classic infeasible cavity.
Deterministic: the same files every run.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pymeshlab


def icosphere(subdivisions: int):
    t = (1.0 + 5.0 ** 0.5) / 2.0
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
             (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    points = [np.array(v, dtype=float) / np.linalg.norm(v) for v in verts]
    for _ in range(subdivisions):
        midpoint = {}

        def middle(i, j):
            key = (min(i, j), max(i, j))
            if key not in midpoint:
                m = points[i] + points[j]
                points.append(m / np.linalg.norm(m))
                midpoint[key] = len(points) - 1
            return midpoint[key]

        new_faces = []
        for a, b, c in faces:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            new_faces += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new_faces
    return np.array(points), np.array(faces, dtype=np.int64)


def folded(points: np.ndarray, amplitude: float = 0.3, frequency: float = 12.0) -> np.ndarray:
    """Radial folds: r = 1 + a·sin(k x) sin(k y) sin(k z) on the unit sphere (gyri and sulci)."""
    x, y, z = points.T
    r = 1.0 + amplitude * np.sin(frequency * x + 0.3) * np.sin(frequency * y + 0.7) * np.sin(
        frequency * z + 1.1)
    return points * r[:, None]


def rotation(ax: float, ay: float) -> np.ndarray:
    cx, sx, cy, sy = np.cos(ax), np.sin(ax), np.cos(ay), np.sin(ay)
    return np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]]) @ np.array([[cy, 0, sy], [0, 1, 0],
                                                                       [-sy, 0, cy]])


def nested_shells():
    outer_p, outer_f = icosphere(3)
    inner_p, inner_f = icosphere(2)
    outer_p = folded(outer_p, 0.25, 10.0)
    inner_p = 0.45 * folded(inner_p, 0.2, 6.0) @ rotation(0.4, 0.9).T
    return np.concatenate([outer_p, inner_p]), np.concatenate([outer_f, inner_f + len(outer_p)])


def grid_box(lo, hi, n):
    """Surface of an axis-aligned box, each side an n×n grid of squares split in two."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    index, points, faces = {}, [], []

    def vertex(p):
        key = tuple(np.round(p, 12))
        if key not in index:
            index[key] = len(points)
            points.append(p)
        return index[key]

    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3
        for side, sign in ((lo[axis], -1), (hi[axis], 1)):
            for i in range(n):
                for j in range(n):
                    corners = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = np.empty(3)
                        p[axis] = side
                        p[u] = lo[u] + (hi[u] - lo[u]) * (i + di) / n
                        p[v] = lo[v] + (hi[v] - lo[v]) * (j + dj) / n
                        corners.append(vertex(p))
                    a, b, c, d = corners
                    quad = [(a, b, c), (a, c, d)] if (i + j) % 2 == 0 else [(a, b, d), (b, c, d)]
                    for f in quad:
                        faces.append(f if sign > 0 else f[::-1])
    return np.array(points), np.array(faces, dtype=np.int64)


def twin_boxes():
    """Two boxes [0,1]x[0,1]x[0,1] and [1,2]x[0,1]x[0,1] sharing the side x = 1, listed once."""
    left_p, left_f = grid_box((0, 0, 0), (1, 1, 1), 3)
    right_p, right_f = grid_box((1, 0, 0), (2, 1, 1), 3)
    points, key_index = [], {}
    remap = []
    for p in np.concatenate([left_p, right_p]):
        key = tuple(np.round(p, 12))
        if key not in key_index:
            key_index[key] = len(points)
            points.append(p)
        remap.append(key_index[key])
    remap = np.array(remap)
    faces = np.concatenate([remap[left_f], remap[right_f + len(left_p)]])
    seen, unique = set(), []
    for f in faces:
        key = tuple(sorted(f))
        if key not in seen:
            seen.add(key)
            unique.append(f)
    # Shear the points slightly so the boxes are not axis-aligned lattices (fewer ties).
    points = np.array(points) @ np.array([[1, 0.05, 0.02], [0.03, 1, 0.04], [0.01, 0.02, 1]]).T
    return points, np.array(unique)


def schonhardt(twist_degrees: float = 30.0):
    """Schönhardt's polyhedron: a triangular prism with the top twisted, its three side
    quadrilaterals split along the reflex diagonals."""
    angles = np.radians([90.0, 210.0, 330.0])
    bottom = np.stack([np.cos(angles), np.sin(angles), np.zeros(3)], axis=1)
    top_angles = angles + np.radians(twist_degrees)
    top = np.stack([np.cos(top_angles), np.sin(top_angles), np.full(3, 1.2)], axis=1)
    points = np.concatenate([bottom, top])
    faces = [(0, 2, 1), (3, 4, 5)]
    for i in range(3):
        j = (i + 1) % 3
        # Twisting the top counter-clockwise makes the diagonal (i, j+3) reflex.
        faces += [(i, j, j + 3), (i, j + 3, i + 3)]
    return points, np.array(faces, dtype=np.int64)


def write(path: Path, points, faces) -> None:
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(vertex_matrix=np.asarray(points, np.float64),
                               face_matrix=np.asarray(faces, np.int32)))
    ms.save_current_mesh(str(path), binary=False, save_vertex_normal=False,
                         save_vertex_color=False, save_vertex_quality=False,
                         save_face_color=False, save_face_quality=False)
    print(f"{path}: {len(points)} vertices, {len(faces)} triangles")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).resolve().parent)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    p, f = icosphere(4)
    write(args.out / "folded_sphere.ply", folded(p), f)
    p, f = icosphere(3)
    write(args.out / "folded_sphere_small.ply", folded(p), f)
    write(args.out / "nested_shells.ply", *nested_shells())
    write(args.out / "twin_boxes.ply", *twin_boxes())
    write(args.out / "schonhardt.ply", *schonhardt())


if __name__ == "__main__":
    main()
