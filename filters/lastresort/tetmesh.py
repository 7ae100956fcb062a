"""TetMesh: points, tets and per-tet materials, with conversions to arrays and meshio."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ._arrays import as_materials, as_points, as_tets

__all__ = ["TetMesh"]


@dataclass
class TetMesh:
    """A tetrahedral mesh.

    Attributes
    ----------
    points : (n, 3) float64
    tets : (m, 4) int32, positively oriented (det[b-a, c-a, d-a] > 0)
    materials : (m,) int32 material ids (all 0 when the mesh has one material)
    """

    points: np.ndarray
    tets: np.ndarray
    materials: np.ndarray = field(default=None)

    def __post_init__(self):
        self.points = as_points(self.points)
        self.tets = as_tets(self.tets, len(self.points))
        if self.materials is None:
            self.materials = np.zeros(len(self.tets), dtype=np.int32)
        self.materials = as_materials(self.materials, len(self.tets))

    @classmethod
    def from_arrays(cls, points, tets, materials=None) -> "TetMesh":
        return cls(points, tets, materials)

    def to_arrays(self):
        """(points, tets, materials) copies."""
        return self.points.copy(), self.tets.copy(), self.materials.copy()

    @classmethod
    def from_meshio(cls, mesh) -> "TetMesh":
        """The tetra cells of a ``meshio.Mesh``; materials from cell data ``material``,
        ``medit:ref`` or ``gmsh:physical`` when present."""
        from .errors import MeshFileError

        blocks = [(i, c) for i, c in enumerate(mesh.cells) if c.type == "tetra"]
        if not blocks:
            raise MeshFileError("the mesh has no tetrahedra", code="parse_error")
        tets = np.concatenate([c.data for _, c in blocks])
        materials = None
        for key in ("material", "medit:ref", "gmsh:physical", "tetgen:ref"):
            if key in mesh.cell_data:
                materials = np.concatenate([np.asarray(mesh.cell_data[key][i]) for i, _ in blocks])
                break
        return cls(mesh.points, tets, None if materials is None else materials.astype(np.int64))

    def to_meshio(self):
        import meshio

        return meshio.Mesh(self.points, [("tetra", self.tets)],
                           cell_data={"material": [self.materials]})

    @classmethod
    def read(cls, path) -> "TetMesh":
        from .io import read_tetmesh

        return read_tetmesh(path)

    def write(self, path) -> None:
        from .io import write_tetmesh

        write_tetmesh(path, self)

    def __repr__(self) -> str:
        return (f"TetMesh({len(self.points)} points, {len(self.tets)} tets, "
                f"{len(np.unique(self.materials))} materials)")
