"""Checks and conversions of user arrays before they reach the C++ core.

The core takes C-contiguous float64 points and int32 indices; users pass lists,
int64 arrays, Fortran-ordered views... Everything is copied or viewed, never
modified in place.
"""
from __future__ import annotations

import numpy as np

from .errors import InputError

_INT32_MAX = np.iinfo(np.int32).max


def as_points(points, name: str = "points") -> np.ndarray:
    """(n, 3) float64, C-contiguous; NaN/inf rejected naming the points."""
    if _is_complex(points):  # numpy would drop the imaginary parts with only a warning
        raise InputError(f"{name} must be real coordinates, got complex numbers")
    try:
        array = np.ascontiguousarray(points, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name} must be an (n, 3) array of numbers: {exc}") from None
    if array.ndim != 2 or array.shape[1] != 3:
        raise InputError(f"{name} must have shape (n, 3), got {array.shape}")
    # min and max propagate NaN and reach ±inf: an allocation-free check first,
    # the per-row scan only to name the offending points.
    finite = array.size == 0 or (np.isfinite(array.min()) and np.isfinite(array.max()))
    bad = np.empty(0, dtype=int) if finite else np.flatnonzero(~np.isfinite(array).all(axis=1))
    if bad.size:
        raise InputError(f"{name} has non-finite coordinates at {_few(bad)}", code="non_finite",
                         element_kind="vertex", elements=[(int(i),) for i in bad])
    return array


def as_indices(array, columns: int | None, name: str, bound: int | None = None,
               kind: str = "face") -> np.ndarray:
    """Integer index array of shape (m, columns) (or (m,) when columns is None), as int32.

    Rejects non-integer dtypes, wrong shapes, negative indices and indices >= bound,
    naming the offending rows.
    """
    try:
        raw = np.asarray(array)
    except (TypeError, ValueError) as exc:  # ragged nested lists
        raise InputError(f"{name} must be an integer array: {exc}") from None
    if raw.size == 0:
        raw = raw.reshape((0,) if columns is None else (0, columns))
        if raw.dtype.kind in "iubf":  # no values to check (float: numpy's default empty)
            return np.empty(raw.shape, dtype=np.int32)
    if raw.dtype.kind not in "iub":
        if raw.dtype.kind == "f" and np.all(np.isfinite(raw)) and np.all(raw == np.round(raw)):
            pass  # whole floats, as some readers produce, are accepted
        else:
            raise InputError(f"{name} must hold integer indices, got dtype {raw.dtype}")
    expected = (columns,) if columns is not None else ()
    if raw.ndim != (1 if columns is None else 2) or raw.shape[1:] != expected:
        want = "(m,)" if columns is None else f"(m, {columns})"
        raise InputError(f"{name} must have shape {want}, got {raw.shape}")
    upper = _INT32_MAX if bound is None else bound
    bad = np.empty(0, dtype=int)
    if raw.size:
        rows = raw.reshape(len(raw), -1)
        if rows.dtype.kind == "f":  # float16 cannot hold the bound: compare in float64
            rows = rows.astype(np.float64)
        # The range first (no temporaries); the per-row scan only to name the rows.
        if rows.min() < 0 or rows.max() >= upper:
            bad = np.flatnonzero(((rows < 0) | (rows >= upper)).any(axis=1))
    if bad.size:
        raise InputError(f"{name} has indices out of range [0, {upper}) in rows {_few(bad)}",
                         element_kind=kind, elements=[(int(i),) for i in bad])
    return np.ascontiguousarray(raw, dtype=np.int32)


def as_tets(tets, n_points: int) -> np.ndarray:
    return as_indices(tets, 4, "tets", n_points, kind="tet")


def as_surface(surface, n_points: int) -> np.ndarray:
    return as_indices(surface, 3, "surface", n_points, kind="face")


def as_materials(materials, n_tets: int) -> np.ndarray:
    if materials is None:
        return np.empty(0, dtype=np.int32)
    array = as_indices(materials, None, "materials", kind="tet")
    if len(array) != n_tets:
        raise InputError(f"materials must have one id per tet ({n_tets}), got {len(array)}")
    return array


def _is_complex(values) -> bool:
    try:
        return bool(np.iscomplexobj(values))
    except (TypeError, ValueError):  # ragged input: the conversion will say so
        return False


def _few(indices, limit: int = 10) -> str:
    shown = ", ".join(str(int(i)) for i in indices[:limit])
    return shown + (f" and {len(indices) - limit} more" if len(indices) > limit else "")
