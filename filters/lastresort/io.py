"""Files: surfaces through pymeshlab, tet meshes through meshio; atomic writes."""
from __future__ import annotations

import contextlib
import os
import tempfile
import warnings
from io import StringIO
from pathlib import Path

import numpy as np

from ._arrays import as_points
from ._surface_files import check_surface_file
from .errors import InputError, MeshFileError, UnmatchedVertexError
from .tetmesh import TetMesh

__all__ = ["read_surface", "write_surface", "read_tetmesh", "read_points", "write_tetmesh",
           "tetmesh_format", "require_writable", "match_vertices", "unique_rows",
           "atomic_output"]

_TETGEN_SUFFIXES = (".node", ".ele")


def read_surface(path):
    """Reads a triangle surface with pymeshlab (.ply, .obj, .off, .stl, ...).

    Returns
    -------
    points : (n, 3) float64
    triangles : (f, 3) int32
    """
    import pymeshlab

    path = Path(path)
    if not path.is_file():
        raise MeshFileError(f"{path}: no such file", code="io_error")
    # MeshLab's importers run in this process and crash, hang or misread on some broken
    # files, and silently drop NaN vertices and faces repeating a vertex: refused first.
    check_surface_file(path)
    ms = pymeshlab.MeshSet()
    try:
        ms.load_new_mesh(str(path))
    except pymeshlab.PyMeshLabException as exc:
        raise MeshFileError(f"{path}: cannot read the surface ({exc})", code="parse_error") from None
    mesh = ms.current_mesh()
    triangles = mesh.face_matrix().astype(np.int32)
    points = np.array(mesh.vertex_matrix(), dtype=np.float64)
    if len(triangles) == 0:
        raise MeshFileError(f"{path}: the surface has no triangles", code="parse_error")
    # The checks above know the cases found so far; a reader that still returns faces
    # pointing past its vertices has misread the file: never hand that on.
    if triangles.min() < 0 or triangles.max() >= len(points):
        raise MeshFileError(f"{path}: truncated or corrupt: the reader returned faces with "
                            f"vertex indices outside its {len(points)} vertices", code="parse_error")
    return points, triangles


def write_surface(path, points, triangles, face_quality=None) -> None:
    """Writes a triangle surface with pymeshlab, atomically."""
    import pymeshlab

    extra = {} if face_quality is None else {"f_scalar_array": np.asarray(face_quality, np.float64)}
    mesh = pymeshlab.Mesh(vertex_matrix=np.asarray(points, np.float64),
                          face_matrix=np.asarray(triangles, np.int32), **extra)
    ms = pymeshlab.MeshSet()
    ms.add_mesh(mesh)
    with atomic_output(path) as tmp:
        ms.save_current_mesh(str(tmp))


def read_tetmesh(path) -> TetMesh:
    """Reads a tet mesh with meshio: Medit .mesh, .vtu, .vtk, Gmsh .msh, TetGen .node/.ele."""
    path = Path(path)
    if path.suffix in _TETGEN_SUFFIXES:
        path = path.with_suffix(".node")
    mesh = _read_meshio(path, "tet mesh")
    try:
        return TetMesh.from_meshio(mesh)
    except InputError as exc:
        raise MeshFileError(f"{path}: {exc}", code="parse_error", element_kind=exc.element_kind,
                            elements=exc.elements) from None


def read_points(path) -> np.ndarray:
    """Points from a text file of ``x y z`` rows (.txt .xyz .pts; .csv comma-separated; extra
    columns ignored) or the points of any mesh file meshio reads.

    Returns
    -------
    (n, 3) float64; an empty text file gives no points.

    Raises
    ------
    MeshFileError
        Missing or unreadable file, rows with fewer than three numbers.
    InputError
        NaN/inf coordinates, naming the file's rows.
    """
    path = Path(path)
    if path.suffix in (".txt", ".xyz", ".csv", ".pts"):
        if not path.is_file():
            raise MeshFileError(f"{path}: no such file", code="io_error")
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # numpy warns on an empty file
                rows = np.loadtxt(path, delimiter="," if path.suffix == ".csv" else None, ndmin=2)
        except (OSError, ValueError) as exc:
            raise MeshFileError(f"{path}: cannot read points ({exc})", code="parse_error") from None
        if rows.size == 0:
            return np.empty((0, 3))
        if rows.shape[1] < 3:
            raise MeshFileError(f"{path}: point rows need 3 coordinates, got {rows.shape[1]}",
                                code="parse_error")
        points = rows[:, :3]
    else:
        points = _read_meshio(path, "points").points
    return as_points(points, name=str(path))


def _read_meshio(path: Path, what: str):
    """The meshio.Mesh in ``path``, or MeshFileError saying why not."""
    import meshio

    if path.suffix == ".node":
        for part in (path, path.with_suffix(".ele")):
            _require_tetgen_header(part)
    if not path.is_file():
        raise MeshFileError(f"{path}: no such file", code="io_error")
    # The format's own reader, not meshio.read: that one prints the real error to stdout and
    # then calls sys.exit(1) for files it cannot parse, leaving only "SystemExit: 1".
    # .msh is Gmsh's (what we write) or else ANSYS's, as meshio.read would try.
    readers = {".mesh": [meshio.medit.read], ".vtu": [meshio.vtu.read], ".vtk": [meshio.vtk.read],
               ".msh": [meshio.gmsh.read, meshio.ansys.read], ".node": [meshio.tetgen.read]}
    first_error = None
    for reader in readers.get(path.suffix, [meshio.read]):
        try:
            with contextlib.redirect_stdout(StringIO()):  # meshio.read prints its errors
                return reader(str(path))
        # meshio raises many types (ReadError, ValueError, IndexError...) and, for some
        # unreadable files, calls sys.exit: a library must not end the user's program.
        except (Exception, SystemExit) as exc:
            first_error = first_error or exc
    detail = str(first_error) or "truncated or corrupt"  # some ReadErrors carry no message
    raise MeshFileError(f"{path}: cannot read the {what} ({type(first_error).__name__}: "
                        f"{detail})", code="parse_error")


def _require_tetgen_header(path: Path) -> None:
    """meshio's TetGen reader loops forever on a .node/.ele file with no header line (empty,
    only comments, or truncated inside its leading comments): refuse such files first."""
    if not path.is_file():
        raise MeshFileError(f"{path}: no such file", code="io_error")
    with open(path, "rb") as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith(b"#"):
                return
    raise MeshFileError(f"{path}: no header line (empty or truncated TetGen file)",
                        code="parse_error")


def write_tetmesh(path, mesh: TetMesh) -> None:
    """Writes a tet mesh with meshio, atomically (temporary file, then rename).

    Materials go to the cell data ``material`` (Medit: the tet references).
    """
    import meshio

    path = Path(path)
    file_format = tetmesh_format(path)
    out = mesh.to_meshio()
    if path.suffix == ".mesh":
        out.cell_data = {"medit:ref": [mesh.materials]}
    if path.suffix in _TETGEN_SUFFIXES:
        # meshio writes the .node/.ele pair from the .node name; both are renamed in place.
        with atomic_output(path.with_suffix(".node")) as tmp_node:
            meshio.write(str(tmp_node), out, file_format="tetgen")
            tmp_ele = tmp_node.with_suffix(".ele")
            os.replace(tmp_ele, path.with_suffix(".ele"))
        return
    with atomic_output(path) as tmp:
        meshio.write(str(tmp), out, file_format=file_format)


def tetmesh_format(path) -> str:
    """The meshio format ``write_tetmesh`` uses for ``path``; InputError for other suffixes
    (the CLI asks before doing the work, not after)."""
    path = Path(path)
    formats = {".mesh": "medit", ".vtu": "vtu", ".vtk": "vtk", ".msh": "gmsh", ".node": "tetgen",
               ".ele": "tetgen"}
    if path.suffix not in formats:
        raise InputError(f"{path}: unsupported tet mesh format (use .mesh, .vtu, .vtk, .msh, .node)")
    return formats[path.suffix]


def require_writable(path) -> None:
    """MeshFileError unless ``atomic_output`` could write ``path``: not a folder, and the
    nearest existing folder above it writable (checked before a long run, not after)."""
    path = Path(path)
    folder = path.parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if path.is_dir():
        reason = "Is a directory"
    elif not folder.is_dir():
        reason = f"{folder} is not a directory"
    elif not os.access(folder, os.W_OK | os.X_OK):
        reason = f"{folder} is not writable"
    else:
        return
    raise MeshFileError(f"{path}: cannot write ({reason})", code="io_error")


class atomic_output:
    """Context manager yielding a temporary path beside ``path``; renamed onto it on success,
    removed on failure, so an interrupted run never leaves a half-written file."""

    def __init__(self, path):
        self.path = Path(path)

    def __enter__(self) -> Path:
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd, name = tempfile.mkstemp(prefix=f".{self.path.stem}.", suffix=self.path.suffix,
                                        dir=self.path.parent)
        except OSError as exc:  # a file where a folder should be, no permission, read-only...
            raise self._cannot_write(exc) from None
        os.close(fd)
        self.tmp = Path(name)
        return self.tmp

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            try:
                # mkstemp made it private (0600): give it the mode a plain new file gets.
                os.chmod(self.tmp, 0o666 & ~_umask())
                os.replace(self.tmp, self.path)
                return False
            except OSError as error:  # e.g. the output is an existing folder
                exc_type, exc = type(error), error
        for leftover in (self.tmp, self.tmp.with_suffix(".ele")):
            leftover.unlink(missing_ok=True)
        if issubclass(exc_type, OSError) and not isinstance(exc, MeshFileError):
            raise self._cannot_write(exc) from None
        return False

    def _cannot_write(self, exc: OSError) -> MeshFileError:
        return MeshFileError(f"{self.path}: cannot write ({exc.strerror or exc})", code="io_error")


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def match_vertices(surface_points, tet_points) -> np.ndarray:
    """Index of the tet point with exactly the coordinates of each surface vertex.

    Returns
    -------
    (n,) int32 array into ``tet_points``.

    Raises
    ------
    UnmatchedVertexError
        Naming every surface vertex with no tet point at its coordinates.
    """
    surface_points = np.ascontiguousarray(surface_points, dtype=np.float64)
    tet_points = np.ascontiguousarray(tet_points, dtype=np.float64)
    # Exact matching: view each row of three doubles as one opaque 24-byte key.
    # +0.0 and -0.0 are equal coordinates but different bytes: normalize first.
    surface_keys = _row_keys(surface_points + 0.0)
    tet_keys = _row_keys(tet_points + 0.0)
    order = np.argsort(tet_keys, kind="stable")
    position = np.searchsorted(tet_keys[order], surface_keys)
    position = np.minimum(position, len(order) - 1)
    found = tet_keys[order][position] == surface_keys
    unmatched = np.flatnonzero(~found)
    if unmatched.size:
        raise UnmatchedVertexError(
            f"{unmatched.size} surface vertices have no tet mesh point at their coordinates "
            f"(first: vertex {unmatched[0]} at {surface_points[unmatched[0]].tolist()})",
            code="unmatched_vertex", element_kind="vertex", elements=[(int(v),) for v in unmatched])
    return order[position].astype(np.int32)


def unique_rows(points) -> np.ndarray:
    """Rows in first-occurrence order with exact duplicates (+0.0 == -0.0) removed."""
    points = np.asarray(points, dtype=np.float64)
    _, first = np.unique(_row_keys(points + 0.0), return_index=True)
    return points[np.sort(first)]


def _row_keys(points: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(points).view(np.dtype((np.void, 24))).ravel()
