"""lastresort: boundary recovery and quality repair of tetrahedral meshes, adding no vertex.

The LAST RESORT method (carve a cavity around each missing surface triangle or
poor element, cap it, refill it by an exhaustive fail-first search over the
tetrahedra its own vertices allow) over an exact C++ core.

Arrays: points are (n, 3) float64; tets (m, 4), surfaces (f, 3) integer indices
into the points. A tet (a, b, c, d) is positively oriented when
det[b-a, c-a, d-a] > 0; surface triangles are oriented outward.
"""
from .analysis import (QUALITY_MEASURES, SurfaceReport, ValidationReport, boundary_faces,
                       check_surface, missing_edges, missing_faces, quality_stats, tet_quality, validate)
from .errors import (InputError, InternalError, LastResortError, MeshError, MeshFileError,
                     SurfaceError, UnmatchedVertexError)
from .meshing import (CavityFill, ImproveResult, RecoveryResult, carve, delaunay, fill_cavity,
                      improve_quality, recover_boundary, recover_delaunay)
from .tetmesh import TetMesh

__version__ = "0.1.0"

__all__ = [
    "QUALITY_MEASURES",
    "CavityFill",
    "RecoveryResult",
    "SurfaceReport",
    "TetMesh",
    "ValidationReport",
    "boundary_faces",
    "carve",
    "check_surface",
    "delaunay",
    "fill_cavity",
    "improve_quality",
    "ImproveResult",
    "missing_edges",
    "missing_faces",
    "quality_stats",
    "recover_boundary",
    "recover_delaunay",
    "tet_quality",
    "validate",
    "InputError",
    "InternalError",
    "LastResortError",
    "MeshError",
    "MeshFileError",
    "SurfaceError",
    "UnmatchedVertexError",
]
