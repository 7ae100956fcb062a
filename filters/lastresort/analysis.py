"""Measuring a tet mesh against a surface: missing faces and edges, quality, validity."""
from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np

from . import _core
from ._arrays import as_materials, as_points, as_surface, as_tets

__all__ = [
    "QUALITY_MEASURES",
    "boundary_faces",
    "missing_faces",
    "missing_edges",
    "tet_quality",
    "quality_stats",
    "ValidationReport",
    "validate",
    "SurfaceReport",
    "check_surface",
]

#: Names accepted by every ``measure=`` argument. All are 1 for the regular tetrahedron,
#: 0 for a flat one and negative for an inverted one.
QUALITY_MEASURES = ("volume_ratio", "radius_ratio", "mean_ratio", "min_dihedral")


def _max_index(*arrays) -> int:
    return max((int(a.max()) + 1 for a in arrays if np.size(a)), default=0)


def missing_faces(tets, surface) -> np.ndarray:
    """Surface triangles that are not faces of the tet mesh.

    Parameters
    ----------
    tets : (m, 4) int array
        Tetrahedra as indices into a point array.
    surface : (f, 3) int array
        Surface triangles over the same point indices.

    Returns
    -------
    (k,) int32 array
        Ascending indices into ``surface`` of the triangles whose vertex triple is
        not a face of any tet (orientation ignored).
    """
    tets = as_tets(tets, None)
    surface = as_surface(surface, None)
    return _core.missing_faces(tets, surface)


def boundary_faces(tets):
    """Faces of exactly one tet, oriented outward.

    Returns
    -------
    faces : (k, 3) int32 array
    owners : (k,) int32 array
        The tet each face belongs to.
    """
    return _core.boundary_faces(as_tets(tets, None))


def missing_edges(tets, surface) -> np.ndarray:
    """Surface edges that are not tet edges: (k, 2) int32 sorted vertex pairs, ascending."""
    tets = as_tets(tets, None)
    surface = as_surface(surface, None)
    return _core.missing_edges(tets, surface)


def tet_quality(points, tets, measure: str = "volume_ratio") -> np.ndarray:
    """Quality of each tetrahedron.

    Parameters
    ----------
    points : (n, 3) float array
    tets : (m, 4) int array
    measure : {"volume_ratio", "radius_ratio", "mean_ratio", "min_dihedral"}
        ``volume_ratio`` is 6√2·V/l_rms³ (the LAST RESORT paper's measure),
        ``radius_ratio`` 3r/R, ``mean_ratio`` 12(3V)^(2/3)/Σl², ``min_dihedral``
        the smallest dihedral angle over arccos(1/3).

    Returns
    -------
    (m,) float64 array
        1 for the regular tetrahedron, 0 for a flat one, negative when inverted.
    """
    points = as_points(points)
    tets = as_tets(tets, len(points))
    return _core.tet_qualities(points, tets, measure)


def quality_stats(points, tets, measure: str = "volume_ratio", threshold: float = 0.0,
                  bins: int = 10) -> dict:
    """Summary of element quality.

    Returns
    -------
    dict
        ``measure``, ``count``, ``min``, ``max``, ``mean``, ``threshold``,
        ``below_threshold`` (count with q <= threshold), ``min_dihedral_deg``,
        ``max_dihedral_deg``, ``slivers`` (volume ratio < 0.05 or a dihedral angle
        below 5°) and ``histogram`` (counts in ``bins`` equal bins over [0, 1]).
    """
    points = as_points(points)
    tets = as_tets(tets, len(points))
    return _core.quality_stats(points, tets, measure, float(threshold), int(bins))


@dataclass(frozen=True)
class ValidationReport:
    """The exact validator's verdict; each field lists offending elements.

    ``valid`` is True only when every list is empty. See ``validate``.
    """

    valid: bool
    summary: str
    out_of_range_tets: np.ndarray = field(repr=False)
    non_positive_tets: np.ndarray = field(repr=False)
    overshared_faces: np.ndarray = field(repr=False)
    misoriented_faces: np.ndarray = field(repr=False)
    overlapping_tets: np.ndarray = field(repr=False)
    extra_boundary_faces: np.ndarray = field(repr=False)
    flipped_boundary_faces: np.ndarray = field(repr=False)
    missing_surface_faces: np.ndarray = field(repr=False)
    missing_vertices: np.ndarray = field(repr=False)
    material_mismatch_faces: np.ndarray = field(repr=False)

    def __bool__(self) -> bool:
        return self.valid

    def as_dict(self) -> dict:
        return {f.name: (getattr(self, f.name).tolist() if isinstance(getattr(self, f.name), np.ndarray)
                         else getattr(self, f.name)) for f in fields(self)}


def validate(points, tets, surface=None, materials=None) -> ValidationReport:
    """Exact check that ``tets`` is a valid Steiner-free conforming mesh of ``surface``.

    Valid means: every tet strictly positively oriented (exact orientation test);
    each face in at most two tets, with opposite orientations; no part of the
    mesh lying over another (the boundary winds once around each part); every boundary face
    a surface triangle with the surface's (outward) orientation; every surface
    triangle a mesh face; every surface vertex used. With ``materials`` (m,),
    surface triangles inside the mesh must separate different materials. Without
    a surface, only the first two conditions are checked.

    Parameters
    ----------
    points : (n, 3) float array
    tets : (m, 4) int array
    surface : (f, 3) int array, optional
    materials : (m,) int array, optional

    Returns
    -------
    ValidationReport
        ``.valid`` and the offending tets (indices), faces (vertex triples),
        surface triangles (indices) and vertices.
    """
    points = as_points(points)
    tets = as_tets(tets, None)
    surface = as_surface(np.empty((0, 3), np.int32) if surface is None else surface, None)
    return ValidationReport(**_core.validate(points, tets, surface, as_materials(materials, len(tets))))


@dataclass(frozen=True)
class SurfaceReport:
    """Problems of a triangulated surface, each naming the offending elements."""

    degenerate_triangles: np.ndarray
    duplicate_triangles: np.ndarray
    out_of_range_triangles: np.ndarray
    border_edges: np.ndarray
    non_manifold_edges: np.ndarray
    misoriented_edges: np.ndarray
    intersecting_pairs: np.ndarray
    # With allow_interfaces: second copies of triangles given twice in opposite
    # orientations (each material's own closed surface); one interface each, no problem.
    interface_twins: np.ndarray

    @property
    def closed(self) -> bool:
        return len(self.border_edges) == 0

    def problems(self) -> dict:
        """The non-empty problem lists by name (interface twins are not problems)."""
        return {f.name: getattr(self, f.name).tolist() for f in fields(self)
                if f.name != "interface_twins" and len(getattr(self, f.name))}

    @property
    def ok(self) -> bool:
        return not self.problems()

    def as_dict(self) -> dict:
        return {f.name: getattr(self, f.name).tolist() for f in fields(self)}


def check_surface(points, surface, self_intersections: bool = True,
                  allow_interfaces: bool = True) -> SurfaceReport:
    """Checks that a surface can bound volumes: closed, edge-manifold, consistently
    oriented, free of degenerate, duplicate and (exactly) intersecting triangles.

    Parameters
    ----------
    points : (n, 3) float array
    surface : (f, 3) int array
    self_intersections : bool
        Also search for crossing/overlapping triangle pairs (exact).
    allow_interfaces : bool
        Multi-material surfaces (interface triangles listed once, or twice in
        opposite orientations: ``interface_twins``): an edge in three or more
        triangles, where an interface meets other shells, is not reported as
        non-manifold, and orientation is not checked there.
    """
    points = as_points(points)
    surface = as_surface(surface, None)
    return SurfaceReport(**_core.check_surface(points, surface, bool(self_intersections),
                                               bool(allow_interfaces)))
