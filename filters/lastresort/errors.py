"""Exceptions raised by lastresort.

Every error carries the offending elements so that a script can act on them:
``err.elements`` is a list of tuples (a vertex ``(v,)``, an edge ``(i, j)``, a
triangle ``(i, j, k)`` given by its vertices, or an index into the input array
``(f,)``), and ``err.element_kind`` says which ("vertex", "edge", "face", "tet").
"""
from __future__ import annotations

__all__ = [
    "LastResortError",
    "InputError",
    "SurfaceError",
    "MeshError",
    "UnmatchedVertexError",
    "MeshFileError",
    "InternalError",
    "from_core",
]


class LastResortError(Exception):
    """Base class of every error lastresort raises.

    Attributes
    ----------
    code : str
        Machine-readable cause, e.g. ``"open_surface"``, ``"self_intersection"``.
    element_kind : str
        What ``elements`` holds: ``"vertex"``, ``"edge"``, ``"face"``, ``"tet"`` or ``"none"``.
    elements : list of tuple of int
        The offending elements.
    """

    def __init__(self, message: str, code: str = "invalid_argument", element_kind: str = "none",
                 elements=None):
        super().__init__(message)
        self.code = code
        self.element_kind = element_kind
        self.elements = [tuple(int(i) for i in e) for e in (elements or [])]


class InputError(LastResortError, ValueError):
    """Arrays of the wrong shape or dtype, indices out of range, NaN/inf, duplicates, empty input."""


class SurfaceError(LastResortError, ValueError):
    """The surface cannot bound a volume: open, non-manifold, degenerate or duplicate triangles."""


class MeshError(LastResortError, ValueError):
    """The tet mesh is broken: inverted or flat tets, a face in three tets, misoriented neighbours."""


class UnmatchedVertexError(InputError):
    """A surface vertex has no tet mesh point at its coordinates."""


class MeshFileError(LastResortError, OSError):
    """A mesh file cannot be read (missing, truncated, corrupt) or written."""


class InternalError(LastResortError, RuntimeError):
    """A broken invariant inside lastresort: a bug. Please report it with the input."""


_CLASS_OF_CODE = {
    "invalid_argument": InputError,
    "non_finite": InputError,
    "duplicate_points": InputError,
    "degenerate_input": InputError,
    "open_surface": SurfaceError,
    "non_manifold": SurfaceError,
    "inconsistent_orientation": SurfaceError,
    "degenerate_triangle": SurfaceError,
    "duplicate_triangle": SurfaceError,
    "self_intersection": SurfaceError,
    "unmatched_vertex": UnmatchedVertexError,
    "invalid_mesh": MeshError,
    "parse_error": MeshFileError,
    "io_error": MeshFileError,
    "internal": InternalError,
}


def from_core(code: str, element_kind: str, elements, message: str) -> LastResortError:
    """Builds the exception for an error raised by the C++ core (used by lastresort._core)."""
    cls = _CLASS_OF_CODE.get(code, InternalError)
    return cls(message, code=code, element_kind=element_kind, elements=elements)
