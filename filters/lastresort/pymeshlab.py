"""pymeshlab filters: a MeshSet whose current mesh is the surface Θ, plus a tet mesh.

Each filter takes the ``pymeshlab.MeshSet`` first, like pymeshlab's own filters,
and reports through MeshLab's means: selections on Θ's layer, new labelled
layers with per-face quality as scalar and colour. ``install()`` adds them as
``MeshSet`` methods::

    import pymeshlab, lastresort.pymeshlab
    lastresort.pymeshlab.install()
    ms = pymeshlab.MeshSet()
    ms.load_new_mesh("surface.ply")
    tetmesh = lastresort.TetMesh(points, tets)
    ms.compute_selection_missing_boundary_faces(tetmesh=tetmesh)

The tet mesh is a ``lastresort.TetMesh`` or a ``(points, tets)`` pair. Surface
vertices are matched to tet points through ``vertex_map`` when given (surface
vertex i is tet point ``vertex_map[i]``), else by exact coordinates; unmatched
vertices raise ``UnmatchedVertexError`` and are left selected on Θ's layer.
"""
from __future__ import annotations

import itertools

import numpy as np
import pymeshlab

from . import analysis, meshing
from .errors import LastResortError, UnmatchedVertexError
from .io import match_vertices
from .tetmesh import TetMesh

__all__ = [
    "compute_selection_missing_boundary_faces",
    "compute_selection_low_quality_tetrahedra",
    "meshing_tetrahedral_boundary_recovery",
    "meshing_tetrahedral_quality_improvement",
    "generate_tetrahedral_boundary_surface",
    "install",
    "LAYER_BOUNDARY_BEFORE",
    "LAYER_BOUNDARY_AFTER",
    "LAYER_LOW_QUALITY",
]

#: Names of the layers the filters add.
LAYER_BOUNDARY_BEFORE = "boundary before"
LAYER_BOUNDARY_AFTER = "boundary after"
LAYER_LOW_QUALITY = "low-quality tetrahedra"
LAYER_TET_BOUNDARY = "tet mesh boundary"



def compute_selection_missing_boundary_faces(ms: pymeshlab.MeshSet, tetmesh, vertex_map=None) -> dict:
    """Selects the surface triangles that are not faces of the tet mesh.

    On the current (surface) layer, the missing triangles become the face
    selection and their vertices the vertex selection.

    Parameters
    ----------
    ms : pymeshlab.MeshSet
        Its current mesh is the surface Θ.
    tetmesh : TetMesh or (points, tets)
    vertex_map : (n,) int array, optional
        Tet point index of each surface vertex; default: exact coordinate match.

    Returns
    -------
    dict
        ``missing_faces`` (count), ``missing_face_indices`` (into Θ's faces),
        ``missing_edges`` (count).
    """
    mesh, surface, _ = _surface_on_tets(ms, tetmesh, vertex_map)
    missing = analysis.missing_faces(mesh.tets, surface)
    _select(ms, faces=missing)
    return {"missing_faces": int(len(missing)), "missing_face_indices": missing,
            "missing_edges": int(len(analysis.missing_edges(mesh.tets, surface)))}


def compute_selection_low_quality_tetrahedra(ms: pymeshlab.MeshSet, tetmesh, threshold: float = 0.1,
                                             measure: str = "volume_ratio", vertex_map=None) -> dict:
    """Shows the tetrahedra with quality <= threshold.

    Adds the layer "low-quality tetrahedra": the faces of those tets (4 per tet,
    in tet order), all selected, with the tet's quality as face scalar and colour.
    On the surface layer, the vertices those tets touch are selected.

    Parameters
    ----------
    threshold : float
        Tets with quality <= threshold are reported.
    measure : {"volume_ratio", "radius_ratio", "mean_ratio", "min_dihedral"}

    Returns
    -------
    dict
        ``low_quality_tets`` (indices into the tets), ``qualities`` (theirs), ``count``.
    """
    surface_id = ms.current_mesh_id()
    mesh, _, to_tet_point = _surface_on_tets(ms, tetmesh, vertex_map)
    quality = analysis.tet_quality(mesh.points, mesh.tets, measure)
    poor = np.flatnonzero(quality <= threshold)
    _add_layer(ms, mesh.points, _tet_faces(mesh.tets[poor]), np.repeat(quality[poor], 4),
               LAYER_LOW_QUALITY, select_all=True)
    ms.set_current_mesh(surface_id)
    touched = np.isin(to_tet_point, mesh.tets[poor])
    _select(ms, vertices=np.flatnonzero(touched), faces=np.empty(0, int))
    return {"low_quality_tets": poor, "qualities": quality[poor], "count": int(len(poor))}


def meshing_tetrahedral_boundary_recovery(ms: pymeshlab.MeshSet, tetmesh, threshold: float = 0.0,
                                          path: str = "auto", improve: bool = False,
                                          improve_threshold: float = 0.3,
                                          measure: str = "volume_ratio", time_budget: float = 0.0,
                                          threads: int = 0, vertex_map=None):
    """Recovers every surface triangle as a tet mesh face, adding no vertex (LAST RESORT).

    Adds the layers "boundary before" and "boundary after": the tet mesh's
    boundary faces before and after, with the quality of the tet behind each face
    as face scalar and colour. On the surface layer, the faces still missing after
    recovery (if any) are selected.

    Parameters
    ----------
    threshold : float
        Quality floor for the tets the search builds.
    path : {"auto", "hull", "carved"}
    improve : bool
        Then run the quality improvement (see ``meshing_tetrahedral_quality_improvement``),
        in the recovery's call; the report's ``improvement`` is its report, and
        ``quality_after`` and ``valid`` are the improved mesh's.
    time_budget : float
        Seconds (0: no limit); on running out, the faces recovered so far are kept
        and the others reported with reason "budget" (and selected). With
        ``improve``, the improvement gets the same budget.
    threads : int
        Threads to use (0: every core); the mesh is the same for any count.

    Returns
    -------
    (TetMesh, dict)
        The recovered mesh (the tet mesh's points, in order; per-tet materials)
        and the report of ``lastresort.recover_boundary``.
    """
    surface_id = ms.current_mesh_id()
    mesh, surface, _ = _surface_on_tets(ms, tetmesh, vertex_map)
    _add_boundary_layer(ms, mesh, LAYER_BOUNDARY_BEFORE, measure)
    tets, materials, report = meshing.recover_boundary(
        mesh.points, mesh.tets, surface, None if not mesh.materials.any() else mesh.materials,
        path=path, threshold=threshold, measure=measure, time_budget=time_budget, threads=threads,
        improve={"threshold": improve_threshold, "measure": measure,
                 "time_budget": time_budget} if improve else False)
    result = TetMesh(report.pop("points"), tets, materials)
    _add_boundary_layer(ms, result, LAYER_BOUNDARY_AFTER, measure)
    ms.set_current_mesh(surface_id)
    _select(ms, faces=analysis.missing_faces(result.tets, surface))
    return result, report


def meshing_tetrahedral_quality_improvement(ms: pymeshlab.MeshSet, tetmesh, threshold: float = 0.3,
                                            measure: str = "volume_ratio", time_budget: float = 0.0,
                                            threads: int = 0, vertex_map=None):
    """Raises the worst elements by LAST RESORT cavity refills; the surface stays a set of faces.

    Adds "boundary before"/"boundary after" layers with per-face quality, and the
    "low-quality tetrahedra" layer for the elements still at or below the threshold.
    ``time_budget`` (seconds, 0: none) stops it keeping what is improved; ``threads``
    (0: every core) does not change the result.

    Returns
    -------
    (TetMesh, dict)
        The improved mesh and the report of ``lastresort.improve_quality``.
    """
    surface_id = ms.current_mesh_id()
    mesh, surface, _ = _surface_on_tets(ms, tetmesh, vertex_map)
    _add_boundary_layer(ms, mesh, LAYER_BOUNDARY_BEFORE, measure)
    tets, materials, report = meshing.improve_quality(mesh.points, mesh.tets, surface, mesh.materials,
                                              threshold=threshold, measure=measure,
                                              time_budget=time_budget, threads=threads)
    result = TetMesh(mesh.points, tets, materials)
    _add_boundary_layer(ms, result, LAYER_BOUNDARY_AFTER, measure)
    ms.set_current_mesh(surface_id)
    compute_selection_low_quality_tetrahedra(ms, result, threshold, measure, vertex_map)
    ms.set_current_mesh(surface_id)
    return result, report


def generate_tetrahedral_boundary_surface(ms: pymeshlab.MeshSet, tetmesh, label: str = LAYER_TET_BOUNDARY,
                                          measure: str = "volume_ratio") -> int:
    """Adds a layer with the tet mesh's boundary faces (outward), quality of the tet behind
    each face as face scalar and colour. Returns the new layer's id."""
    mesh = _as_tetmesh(tetmesh)
    return _add_boundary_layer(ms, mesh, label, measure)


def install() -> None:
    """Adds the filters as ``pymeshlab.MeshSet`` methods (``ms.meshing_tetrahedral_boundary_recovery(...)``)."""
    for name in __all__:
        if name.startswith(("compute_", "meshing_", "generate_")):
            setattr(pymeshlab.MeshSet, name, globals()[name])


# --- helpers -------------------------------------------------------------------------------


def _as_tetmesh(tetmesh) -> TetMesh:
    if isinstance(tetmesh, TetMesh):
        return tetmesh
    try:
        points, tets = tetmesh[:2]
    except (TypeError, ValueError):
        raise LastResortError("tetmesh must be a lastresort.TetMesh or a (points, tets) pair") from None
    return TetMesh(points, tets, tetmesh[2] if len(tetmesh) > 2 else None)


def _tet_point_of_surface_vertex(ms, mesh: TetMesh, vertex_map) -> np.ndarray:
    surface_points = ms.current_mesh().vertex_matrix()
    if vertex_map is not None:
        vertex_map = np.asarray(vertex_map)
        if vertex_map.shape != (len(surface_points),):
            raise LastResortError(f"vertex_map must have one entry per surface vertex "
                                  f"({len(surface_points)}), got shape {vertex_map.shape}")
        return vertex_map.astype(np.int32)
    return match_vertices(surface_points, mesh.points)


def _surface_on_tets(ms, tetmesh, vertex_map):
    """The tet mesh, Θ's triangles as tet point indices and the map surface vertex → tet point;
    unmatched vertices are left selected."""
    mesh = _as_tetmesh(tetmesh)
    try:
        to_tet_point = _tet_point_of_surface_vertex(ms, mesh, vertex_map)
    except UnmatchedVertexError as exc:
        _select(ms, vertices=np.array([e[0] for e in exc.elements]), faces=np.empty(0, int))
        raise
    return mesh, to_tet_point[ms.current_mesh().face_matrix()], to_tet_point


def _select(ms, faces=None, vertices=None) -> None:
    """Sets the current layer's face selection to ``faces`` and its vertex selection to
    ``vertices`` (default: the selected faces' vertices). pymeshlab has no selection setter:
    a condition over the element index selects them."""
    m = ms.current_mesh()
    if faces is not None:
        faces = np.asarray(faces, dtype=np.int64)
        ms.compute_selection_by_condition_per_face(condselect=_index_condition(ms, m, faces, "f"))
        if vertices is None:
            vertices = np.unique(m.face_matrix()[faces])
    if vertices is not None:
        vertices = np.asarray(vertices, dtype=np.int64)
        ms.compute_selection_by_condition_per_vertex(condselect=_index_condition(ms, m, vertices, "v"))


_MAX_CONDITION_RUNS = 2000


def _index_condition(ms, mesh, indices, element: str) -> str:
    """A muparser condition true exactly for the given indices: runs of consecutive
    indices as ranges of ``fi``/``vi``. A selection of very many runs marks the
    elements with a fresh custom attribute instead (pymeshlab cannot overwrite one)."""
    index = f"{element}i"
    indices = np.unique(indices)
    if len(indices) == 0:
        return f"({index} < 0)"
    breaks = np.flatnonzero(np.diff(indices) != 1)
    starts = np.concatenate([[indices[0]], indices[breaks + 1]])
    ends = np.concatenate([indices[breaks], [indices[-1]]])
    if len(starts) <= _MAX_CONDITION_RUNS:
        return " || ".join(f"({index} == {a})" if a == b else f"({index} >= {a} && {index} <= {b})"
                           for a, b in zip(starts.tolist(), ends.tolist()))
    count = mesh.face_number() if element == "f" else mesh.vertex_number()
    mark = np.zeros(count)
    mark[indices] = 1.0
    name = f"lastresort_selected_{ms.current_mesh_id()}_{next(_attribute_serial)}"
    if element == "f":
        mesh.add_face_custom_scalar_attribute(mark, name)
    else:
        mesh.add_vertex_custom_scalar_attribute(mark, name)
    return f"{name} > 0"


_attribute_serial = itertools.count()


def _tet_faces(tets: np.ndarray) -> np.ndarray:
    """The 4 outward faces of each positive tet, (4m, 3), in tet order."""
    local = np.array([[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]])
    return tets[:, local].reshape(-1, 3)


def _add_layer(ms, points, faces, face_quality, label, select_all=False) -> int:
    """A new layer of ``faces`` over ``points`` (unused points dropped), quality as scalar and colour."""
    used, compact = np.unique(faces, return_inverse=True)
    layer = pymeshlab.Mesh(vertex_matrix=points[used] if len(used) else np.empty((0, 3)),
                           face_matrix=compact.reshape(-1, 3).astype(np.int32),
                           f_scalar_array=np.asarray(face_quality, dtype=np.float64))
    ms.add_mesh(layer, label)
    if len(faces):
        ms.compute_color_from_scalar_per_face(minval=0.0, maxval=1.0)
        if select_all:
            ms.set_selection_all()
    return ms.current_mesh_id()


def _add_boundary_layer(ms, mesh: TetMesh, label: str, measure: str) -> int:
    faces, owners = analysis.boundary_faces(mesh.tets)
    quality = analysis.tet_quality(mesh.points, mesh.tets, measure)[owners]
    return _add_layer(ms, mesh.points, faces, quality, label)
