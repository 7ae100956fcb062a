"""The peers, run on the same surfaces: TetGen (-pYQ keeps the surface) and Gmsh (discrete surface kept)."""
from __future__ import annotations

import time

import numpy as np


def tetgen_mesh(points, triangles):
    """TetGen -pYQ: constrained tetrahedralization keeping every surface triangle.

    Returns (nodes, positively oriented tets, seconds)."""
    import tetgen

    start = time.perf_counter()
    nodes, elems = tetgen.TetGen(points, triangles).tetrahedralize(switches="pYQ")[:2]
    seconds = time.perf_counter() - start
    return nodes, _positive(nodes, elems), seconds


def tetgen_recover(points, triangles) -> dict:
    nodes, elems, seconds = tetgen_mesh(points, triangles)
    return _summary("TetGen -pYQ", seconds, points, triangles, nodes, elems)


def gmsh_recover(points, triangles) -> dict:
    """Gmsh's 3D Delaunay of a discrete surface (kept), mesh size huge so it does not refine."""
    import gmsh

    start = time.perf_counter()
    gmsh.initialize(["-noenv"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("surface")
        surface = gmsh.model.addDiscreteEntity(2)
        gmsh.model.mesh.addNodes(2, surface, np.arange(1, len(points) + 1), np.asarray(points).ravel())
        gmsh.model.mesh.addElementsByType(surface, 2, [], (np.asarray(triangles) + 1).ravel())
        loop = gmsh.model.geo.addSurfaceLoop([surface])
        gmsh.model.geo.addVolume([loop])
        gmsh.model.geo.synchronize()
        for option in ("Mesh.MeshSizeMin", "Mesh.MeshSizeMax"):
            gmsh.option.setNumber(option, 1e22)
        gmsh.option.setNumber("Mesh.Optimize", 0)
        gmsh.model.mesh.generate(3)
        tags, coords, _ = gmsh.model.mesh.getNodes()
        _, node_tags = gmsh.model.mesh.getElementsByType(4)
    finally:
        gmsh.finalize()
    seconds = time.perf_counter() - start
    order = np.argsort(tags)
    nodes = coords.reshape(-1, 3)[order]
    elems = _positive(nodes, np.searchsorted(tags[order], node_tags).reshape(-1, 4))
    return _summary("Gmsh", seconds, points, triangles, nodes, elems)


def _positive(nodes, elems):
    """The peers' orientation convention is the opposite of ours: flip when it is."""
    import lastresort

    return elems[:, [0, 2, 1, 3]] if np.median(lastresort.tet_quality(nodes, elems)) < 0 else elems


def _summary(name, seconds, points, triangles, nodes, elems) -> dict:
    import lastresort

    q = lastresort.tet_quality(nodes, elems)
    steiner = int(len(nodes) - len(points))
    # Input points come first in both peers' outputs, so surface indices still apply.
    missing = int(len(lastresort.missing_faces(elems, triangles)))
    return {"peer": name, "seconds": seconds, "steiner": steiner, "tets": int(len(elems)),
            "missing_after": missing, "min_quality": float(q.min()), "mean_quality": float(q.mean())}
