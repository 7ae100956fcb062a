"""Well-spaced interior points for tetrahedralizing a closed surface."""
from __future__ import annotations

import numpy as np

__all__ = ["auto_interior_points"]


def auto_interior_points(points, triangles, spacing: float | None = None, seed: int = 0) -> np.ndarray:
    """A jittered lattice of points inside a closed surface, kept away from it.

    The lattice spacing defaults to the surface's mean edge length. Lattice columns
    (along z) are jittered in x and y and points along them in z, by up to 20% of
    the spacing (seeded: reproducible). A point is kept when the winding number of
    the surface around it, counted along a ray to +z (each crossing +1 where the
    triangle faces up, -1 where it faces down), is not 0 — inside any of several
    outward shells, nested or not — and its distance to the surface is at least
    half the spacing, so no point crowds the surface. Where interface triangles are
    listed once the count can misjudge a point as outside; such points are only
    unused (exterior points are dropped with the exterior), never near the surface. These are sample
    positions only, chosen in floating point: the mesh's topology is decided later
    by exact predicates. O(triangles + points).

    Returns
    -------
    (k, 3) float64 array
    """
    points = np.asarray(points, dtype=np.float64)
    triangles = np.asarray(triangles, dtype=np.int64)
    if spacing is None:
        edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
        spacing = float(np.linalg.norm(points[edges[:, 0]] - points[edges[:, 1]], axis=1).mean())
    rng = np.random.default_rng(seed)
    lo, hi = points.min(axis=0), points.max(axis=0)
    xs = np.arange(lo[0] + spacing / 2, hi[0], spacing)
    ys = np.arange(lo[1] + spacing / 2, hi[1], spacing)
    zs = np.arange(lo[2] + spacing / 2, hi[2], spacing)
    cx, cy = np.meshgrid(xs, ys, indexing="ij")
    columns = np.stack([cx.ravel(), cy.ravel()], axis=1) + rng.uniform(-0.2, 0.2, (cx.size, 2)) * spacing
    z = zs[None, :] + rng.uniform(-0.2, 0.2, (len(columns), len(zs))) * spacing
    inside = _inside_by_vertical_rays(points, triangles, columns, z, lo[:2], spacing, xs.size, ys.size)
    candidates = np.column_stack([np.repeat(columns, len(zs), axis=0), z.ravel()])[inside.ravel()]
    if len(candidates) == 0:
        return candidates
    return candidates[_distance_to_surface(candidates, points, triangles) >= 0.5 * spacing]


def _inside_by_vertical_rays(points, triangles, columns, z, origin, spacing, nx, ny) -> np.ndarray:
    """(columns, len(z)) booleans: nonzero signed count of surface crossings above each point."""
    a, b, c = (points[triangles[:, i]] for i in range(3))
    tri_lo = np.minimum(np.minimum(a, b), c)[:, :2]
    tri_hi = np.maximum(np.maximum(a, b), c)[:, :2]
    # Columns lie within 0.2 spacing of their lattice nodes: test each triangle against the
    # lattice nodes its (widened) xy box covers.
    i0 = np.clip(np.floor((tri_lo[:, 0] - origin[0]) / spacing - 0.7).astype(int), 0, nx - 1)
    i1 = np.clip(np.floor((tri_hi[:, 0] - origin[0]) / spacing + 0.3).astype(int), 0, nx - 1)
    j0 = np.clip(np.floor((tri_lo[:, 1] - origin[1]) / spacing - 0.7).astype(int), 0, ny - 1)
    j1 = np.clip(np.floor((tri_hi[:, 1] - origin[1]) / spacing + 0.3).astype(int), 0, ny - 1)
    counts = (i1 - i0 + 1) * (j1 - j0 + 1)
    tri = np.repeat(np.arange(len(triangles)), counts)
    offset = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    width = (j1 - j0 + 1)[tri]
    col = (i0[tri] + offset // width) * ny + (j0[tri] + offset % width)
    px, py = columns[col, 0], columns[col, 1]
    ax, ay, bx, by, cx, cy = a[tri, 0], a[tri, 1], b[tri, 0], b[tri, 1], c[tri, 0], c[tri, 1]
    area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    wa = ((bx - px) * (cy - py) - (by - py) * (cx - px)) * np.sign(area)
    wb = ((cx - px) * (ay - py) - (cy - py) * (ax - px)) * np.sign(area)
    wc = ((ax - px) * (by - py) - (ay - py) * (bx - px)) * np.sign(area)
    hit = (area != 0) & (wa >= 0) & (wb > 0) & (wc > 0)  # half-open: an edge counts once
    total = np.abs(area[hit])
    crossing_z = (wa[hit] * a[tri[hit], 2] + wb[hit] * b[tri[hit], 2] + wc[hit] * c[tri[hit], 2]) / total
    crossing_col = col[hit]
    crossing_sign = np.sign(area[hit])  # +1: the triangle faces up (the ray leaves a shell)
    order = np.lexsort((crossing_z, crossing_col))
    crossing_col, crossing_z, crossing_sign = crossing_col[order], crossing_z[order], crossing_sign[order]
    starts = np.searchsorted(crossing_col, np.arange(len(columns)))
    ends = np.searchsorted(crossing_col, np.arange(len(columns)), side="right")
    inside = np.zeros(z.shape, dtype=bool)
    for k in np.flatnonzero(ends > starts):
        # Winding number = sum of signs of the crossings above the point.
        suffix = np.concatenate([np.cumsum(crossing_sign[starts[k]:ends[k]][::-1])[::-1], [0.0]])
        inside[k] = suffix[np.searchsorted(crossing_z[starts[k]:ends[k]], z[k])] != 0
    return inside


def _distance_to_surface(queries, points, triangles) -> np.ndarray:
    """Unsigned distance of each query point to the surface triangles (pymeshlab's grid search)."""
    import pymeshlab

    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(vertex_matrix=points, face_matrix=triangles.astype(np.int32)))
    ms.add_mesh(pymeshlab.Mesh(vertex_matrix=queries))
    ms.compute_scalar_by_distance_from_another_mesh_per_vertex(
        measuremesh=1, refmesh=0, signeddist=False, maxdist=pymeshlab.PercentageValue(100))
    return ms.current_mesh().vertex_scalar_array()
