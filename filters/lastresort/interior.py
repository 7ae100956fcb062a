"""Well-spaced interior points for tetrahedralizing a closed surface."""
from __future__ import annotations

import numpy as np

__all__ = ["auto_interior_points"]


def auto_interior_points(points, triangles, spacing: float | None = None, seed: int = 0) -> np.ndarray:
    """A jittered lattice of points inside a closed surface, kept away from it.

    The lattice spacing defaults to the surface's mean edge length; each lattice
    point is jittered by up to 20% of the spacing (seeded: reproducible), kept when
    its generalized winding number is about 1 (inside) and its distance to every
    surface vertex is at least half the spacing, so no point crowds the surface.
    These are sample positions only: the mesh's topology is decided later, exactly.

    Returns
    -------
    (k, 3) float64 array
    """
    points = np.asarray(points, dtype=np.float64)
    triangles = np.asarray(triangles, dtype=np.int64)
    if spacing is None:
        edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
        spacing = float(np.linalg.norm(points[edges[:, 0]] - points[edges[:, 1]], axis=1).mean())
    lo, hi = points.min(axis=0), points.max(axis=0)
    axes = [np.arange(lo[i] + spacing / 2, hi[i], spacing) for i in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    rng = np.random.default_rng(seed)
    grid = grid + rng.uniform(-0.2, 0.2, grid.shape) * spacing
    inside = np.abs(_winding_numbers(grid, points, triangles) - 1.0) < 0.5
    grid = grid[inside]
    if len(grid):
        grid = grid[_min_distance(grid, points) >= 0.5 * spacing]
    return grid


def _winding_numbers(queries, points, triangles) -> np.ndarray:
    """Generalized winding numbers (sum of signed solid angles / 4π, Van Oosterom–Strackee)."""
    a, b, c = (points[triangles[:, i]] for i in range(3))
    chunk = max(1, 2_000_000 // len(triangles))  # bounds the temporaries to ~50 MB
    out = np.empty(len(queries))
    for start in range(0, len(queries), chunk):
        q = queries[start:start + chunk, None, :]
        x, y, z = a[None] - q, b[None] - q, c[None] - q
        lx, ly, lz = (np.linalg.norm(v, axis=2) for v in (x, y, z))
        det = np.einsum("qfi,qfi->qf", x, np.cross(y, z))
        den = (lx * ly * lz + np.einsum("qfi,qfi->qf", x, y) * lz
               + np.einsum("qfi,qfi->qf", y, z) * lx + np.einsum("qfi,qfi->qf", z, x) * ly)
        out[start:start + chunk] = 2.0 * np.arctan2(det, den).sum(axis=1) / (4.0 * np.pi)
    return out


def _min_distance(queries, points) -> np.ndarray:
    out = np.empty(len(queries))
    chunk = max(1, 4_000_000 // len(points))
    for start in range(0, len(queries), chunk):
        d = np.linalg.norm(queries[start:start + chunk, None, :] - points[None], axis=2)
        out[start:start + chunk] = d.min(axis=1)
    return out
