"""Checks of surface files before MeshLab reads them.

MeshLab's importers (C++, run in this process by pymeshlab) crash, abort, hang or
misread on some broken files, found by mutation fuzzing and valgrind: PLY headers
cut short or counting more than the body holds, malformed ASCII rows, shifted
binary bodies; OFF counts not met, faces split across lines, indices out of
range, colour-map numbers; OBJ indices that do not exist or words; binary STL cut
short. It also deletes, on loading, vertices with NaN/inf coordinates (with their
triangles) and triangles repeating a vertex, so that the surface would come back
open or renumbered. ``check_surface_file`` refuses all these, naming the file's
own elements.

OBJ and OFF are scanned vectorized when regular; the line-by-line checks
(``_check_*_slowly``) judge the rest and name what is wrong.
"""
from __future__ import annotations

import re
import warnings
from pathlib import Path

import numpy as np

from ._arrays import _few
from .errors import InputError, LastResortError, MeshFileError, SurfaceError

__all__ = ["check_surface_file"]


def check_surface_file(path: Path) -> None:
    """Raises MeshFileError (unreadable), InputError (indices out of range, NaN/inf
    vertices) or SurfaceError (faces repeating a vertex) for a .ply/.obj/.off/.stl file
    MeshLab would crash on or misread; other formats are left to MeshLab."""
    suffix = path.suffix.lower()
    if suffix in (".obj", ".off"):
        _refuse_odd_whitespace(path)
    check = _PRELOAD_CHECKS.get(suffix)
    raw = check(path) if check is not None else None
    if raw is None and suffix in (".ply", ".stl"):
        raw = _raw_with_meshio(path)
    if raw is not None:
        _refuse_what_meshlab_drops(path, *raw, facets=suffix == ".stl")


def _refuse_odd_whitespace(path: Path) -> None:
    """Vertical tabs and form feeds separate words for Python but not for MeshLab, which
    then drops the line (found by Hypothesis: an OBJ 'v\x0b0 0 0' came back with a vertex
    missing and faces pointing past the end)."""
    for number, line in enumerate(path.read_bytes().splitlines(), start=1):
        if b"\x0b" in line or b"\x0c" in line:
            raise _corrupt(path, f"line {number} has a vertical tab or form feed")


def _corrupt(path: Path, what: str) -> MeshFileError:
    return MeshFileError(f"{path}: truncated or corrupt: {what}", code="parse_error")


def _text_rows(path: Path):
    """(line number, tokens) of the non-blank lines not starting with '#' (MeshLab's rule:
    a '#' later in a line is read as data, so it is left for the checks to refuse)."""
    for number, line in enumerate(path.read_bytes().splitlines(), start=1):
        tokens = line.split()
        if tokens and not line.startswith(b"#"):
            yield number, tokens


def _bad_index_error(path: Path, bad: list, count: int) -> InputError:
    return InputError(f"{path}: {len(bad)} faces have indices out of range (the file has "
                      f"{count} vertices): faces {_few(bad)}", element_kind="face",
                      elements=[(f,) for f in bad])


def _numbers(path: Path, number: int, tokens, kind=float) -> list:
    try:
        return [kind(t) for t in tokens]
    except ValueError:
        raise _corrupt(path, f"line {number} is not numbers") from None


def _check_off_slowly(path: Path) -> None:
    """OFF as MeshLab's reader takes it without crashing or misreading: one vertex or face per
    line, the header counts met, vertex lines of exactly the length the keyword implies
    (extra numbers are read as the next vertex), face lines complete with indices in range
    (unchecked for polygons), and no single colour-map number (an unchecked table index)."""
    rows = _text_rows(path)
    try:
        _, head = next(rows)
        keyword = head[0]
        if not keyword.endswith(b"OFF"):
            raise _corrupt(path, "no OFF keyword")
        counts = head[1:] or next(rows)[1]
        n_vertices, n_faces = int(counts[0]), int(counts[1])
    except (StopIteration, ValueError, IndexError):
        raise _corrupt(path, "no vertex and face counts") from None
    if n_vertices < 0 or n_faces < 0:
        raise _corrupt(path, f"negative counts {n_vertices} {n_faces}")
    prefix = keyword[:-3]
    vertex_length = 3 + 3 * (b"N" in prefix) + 2 * (b"ST" in prefix)
    colours = (0, 2, 3, 4) if b"C" in prefix else (0,)
    bad = []
    seen_vertices = seen_faces = 0
    for number, tokens in rows:
        if seen_vertices < n_vertices:
            _numbers(path, number, tokens)
            if len(tokens) - vertex_length not in colours:
                raise _corrupt(path, f"vertex line {number} has {len(tokens)} numbers")
            seen_vertices += 1
        elif seen_faces < n_faces:
            values = _numbers(path, number, tokens[:1], int)
            size = values[0]
            if size < 3 or len(tokens) < size + 1:
                raise _corrupt(path, f"face line {number} has {len(tokens) - 1} of {size} indices")
            indices = _numbers(path, number, tokens[1:size + 1], int)
            if len(tokens) - size - 1 not in (0, 2, 3, 4):
                raise _corrupt(path, f"face line {number}: a colour of {len(tokens) - size - 1} "
                                     f"numbers")
            if min(indices) < 0 or max(indices) >= n_vertices:
                bad.append(seen_faces)
            seen_faces += 1
        else:
            break
    if seen_vertices < n_vertices or seen_faces < n_faces:
        raise _corrupt(path, f"the header counts {n_vertices} vertices and {n_faces} faces, "
                             f"the file has {seen_vertices} and {seen_faces}")
    if bad:
        raise _bad_index_error(path, bad, n_vertices)


def _check_obj_slowly(path: Path) -> None:
    """OBJ as MeshLab's reader takes it: numeric vertex lines of 3+ numbers, faces of 3+
    corners whose vertex, texture and normal indices (1-based, or negative: relative to
    those so far) exist. MeshLab crashes on a vertex index past the end, aborts on a word,
    misreads 0 and words as 0, and drops faces with other bad indices."""
    rows = list(_text_rows(path))
    totals = {kind: sum(1 for _, t in rows if t[0] == kind) for kind in (b"v", b"vt", b"vn")}
    so_far = dict.fromkeys(totals, 0)
    faces, bad = 0, []
    for number, tokens in rows:
        kind = tokens[0]
        if kind in so_far:
            # Only positions matter: MeshLab reads a word in a texture or normal as 0, harmlessly.
            if kind == b"v" and len(_numbers(path, number, tokens[1:])) < 3:
                raise _corrupt(path, f"vertex line {number} has fewer than 3 coordinates")
            so_far[kind] += 1
        elif kind == b"f":
            if len(tokens) < 4:
                raise _corrupt(path, f"face line {number} has fewer than 3 corners")
            in_range = True
            for corner in tokens[1:]:
                for part, ref in zip(corner.split(b"/"), (b"v", b"vt", b"vn")):
                    if part == b"" and ref != b"v":
                        continue  # "1//3": no texture index
                    i = _numbers(path, number, [part], int)[0]
                    in_range &= (1 <= i <= totals[ref]) or (-so_far[ref] <= i <= -1)
            if not in_range:
                bad.append(faces)
            faces += 1
    if bad:
        raise _bad_index_error(path, bad, totals[b"v"])


class _Irregular(Exception):
    """The vectorized scan met something it does not judge: the line-by-line check will."""


def _floats(tokens) -> np.ndarray:
    try:
        return np.array(tokens, dtype=bytes).astype(np.float64)
    except ValueError:
        raise _Irregular() from None


def _ints(tokens) -> np.ndarray:
    try:
        return np.array(tokens, dtype=bytes).astype(np.int64)
    except (ValueError, OverflowError):
        raise _Irregular() from None


def _token_counts(lines) -> np.ndarray:
    return np.fromiter((len(line.split()) for line in lines), dtype=np.int64, count=len(lines))


def _first_corners(counts, skip: int):
    """Token positions of each line's first three values after ``skip`` leading tokens."""
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    return starts[:, None] + skip + np.arange(3)


def _scannable_bytes(path: Path) -> bytes:
    """The file's bytes for a vectorized scan; files with NULs go to the slow check
    (numpy would read "1.5\\0" as 1.5)."""
    data = path.read_bytes()
    if b"\0" in data:
        raise _Irregular()
    return data


def _scan_or_check_slowly(scan, check_slowly, path: Path):
    """The vectorized scan for regular files (returns the file's points and face corners);
    the line-by-line check, which names the problem, for the rest."""
    try:
        return scan(path)
    except LastResortError:
        raise
    except (_Irregular, IndexError, ValueError):
        check_slowly(path)  # raises naming the problem, or finds the file fine
        return _raw_with_meshio(path)


def _check_off(path: Path):
    """OFF checks (see _check_off_slowly)."""
    return _scan_or_check_slowly(_scan_off, _check_off_slowly, path)


def _scan_off(path: Path):
    data = _scannable_bytes(path)
    rows = [line for line in data.splitlines() if line.strip() and not line.startswith(b"#")]
    head = rows[0].split()
    keyword, counts = head[0], head[1:]
    first = 1 if counts else 2
    counts = counts or rows[1].split()
    n_vertices, n_faces = int(counts[0]), int(counts[1])
    if not keyword.endswith(b"OFF") or n_vertices < 0 or n_faces < 0:
        raise _Irregular()
    vertices, faces = rows[first:first + n_vertices], rows[first + n_vertices:first + n_vertices + n_faces]
    if len(vertices) < n_vertices or len(faces) < n_faces:
        raise _Irregular()
    prefix = keyword[:-3]
    vertex_length = 3 + 3 * (b"N" in prefix) + 2 * (b"ST" in prefix)
    v_counts = _token_counts(vertices)
    if not np.isin(v_counts - vertex_length, (0, 2, 3, 4) if b"C" in prefix else (0,)).all():
        raise _Irregular()
    v_values = _floats(b" ".join(vertices).split())
    points = v_values[_first_corners(v_counts, 0)] if n_vertices else np.empty((0, 3))
    f_counts = _token_counts(faces)
    f_values = _ints(b" ".join(faces).split())
    starts = np.concatenate([[0], np.cumsum(f_counts)[:-1]]).astype(np.int64)
    sizes = f_values[starts] if n_faces else np.empty(0, np.int64)
    if (sizes < 3).any() or not np.isin(f_counts - sizes - 1, (0, 2, 3, 4)).all():
        raise _Irregular()
    corner_face = np.repeat(np.arange(n_faces), sizes)
    within = np.arange(len(corner_face)) - np.repeat(np.cumsum(sizes) - sizes, sizes)
    corner_vertex = f_values[starts[corner_face] + 1 + within]
    bad = np.unique(corner_face[(corner_vertex < 0) | (corner_vertex >= n_vertices)])
    if bad.size:
        raise _bad_index_error(path, bad.tolist(), n_vertices)
    return points, corner_face, corner_vertex


_OBJ_KINDS = {b"v": 1, b"vt": 2, b"vn": 3, b"f": 4}
_OBJ_THREE_SLASHES = re.compile(rb"/[-\d]*/[-\d]*/")
_OBJ_ODD_SIGN = re.compile(rb"-(?!\d)|(?<![\s/])-")


def _check_obj(path: Path):
    """OBJ checks (see _check_obj_slowly)."""
    return _scan_or_check_slowly(_scan_obj, _check_obj_slowly, path)


def _scan_obj(path: Path):
    data = _scannable_bytes(path)
    lines = data.splitlines()
    if any(line[:1] in (b" ", b"\t") and line.strip() for line in lines):
        raise _Irregular()  # indented statements: leave them to the line-by-line check
    kinds = np.fromiter((_OBJ_KINDS.get(line.split(None, 1)[0], 0) if line else 0
                         for line in lines), dtype=np.int8, count=len(lines))
    vertices = [lines[i] for i in np.flatnonzero(kinds == 1)]
    faces = [lines[i] for i in np.flatnonzero(kinds == 4)]
    totals = {k: int(np.count_nonzero(kinds == k)) for k in (1, 2, 3)}
    v_counts = _token_counts(vertices)
    if not vertices or not faces or (v_counts < 4).any():
        raise _Irregular()
    v_tokens = np.array(b" ".join(vertices).split(), dtype=bytes)
    keep = np.ones(len(v_tokens), bool)
    keep[_first_corners(v_counts, 0)[:, 0]] = False  # the "v" of each line
    if not (v_tokens[~keep] == b"v").all():
        raise _Irregular()
    v_values = np.full(len(v_tokens), np.nan)
    v_values[keep] = _floats(v_tokens[keep])
    points = v_values[_first_corners(v_counts, 1)] if vertices else np.empty((0, 3))
    f_counts = _token_counts(faces) - 1
    if (f_counts < 3).any():
        raise _Irregular()
    text = b"\n".join(faces)
    # Corners of the forms i, i/t, i//n, i/t/n and nothing else (the line-by-line check judges
    # the rest): only these bytes, "f" only as each line's keyword, signs only before digits.
    if (text.translate(None, b"0123456789-/ \t\nf") or text.count(b"f") != len(faces)
            or any(gap + b"/" in text for gap in (b" ", b"\t", b"\n"))
            or _OBJ_THREE_SLASHES.search(text)
            or (b"-" in text and _OBJ_ODD_SIGN.search(text))):
        raise _Irregular()
    if b"/" in text:
        # Texture and normal indices (a corner's 2nd and 3rd fields) must exist too; relative
        # or out-of-range ones are left to the line-by-line check, which names the faces.
        for pattern, total in ((rb"\d/(-?\d+)", totals[2]), (rb"/-?\d*/(-?\d+)", totals[3])):
            numbers = _ints(re.findall(pattern, text))
            if (numbers < 1).any() or (numbers > total).any():
                raise _Irregular()
        text = re.sub(rb"/\S*", b"", text)
    tokens = np.array(text.split(), dtype=bytes)
    keep = np.ones(len(tokens), bool)
    markers = np.concatenate([[0], np.cumsum(f_counts + 1)[:-1]]).astype(np.int64)
    if len(tokens) != int((f_counts + 1).sum()) or not (tokens[markers] == b"f").all():
        raise _Irregular()
    keep[markers] = False
    index = _ints(tokens[keep])
    corner_face = np.repeat(np.arange(len(faces)), f_counts)
    so_far = np.cumsum(kinds == 1)[np.flatnonzero(kinds == 4)][corner_face]
    valid = ((index >= 1) & (index <= totals[1])) | ((index <= -1) & (-index <= so_far))
    bad = np.unique(corner_face[~valid])
    if bad.size:
        raise _bad_index_error(path, bad.tolist(), totals[1])
    return points, corner_face, np.where(index > 0, index - 1, so_far + index)


_PLY_TYPE_SIZES = {b"char": 1, b"uchar": 1, b"int8": 1, b"uint8": 1, b"short": 2, b"ushort": 2,
                   b"int16": 2, b"uint16": 2, b"int": 4, b"uint": 4, b"int32": 4, b"uint32": 4,
                   b"float": 4, b"float32": 4, b"double": 8, b"float64": 8}


def _check_ply(path: Path) -> None:
    """A PLY file MeshLab can take: a complete, well-formed header counting no more elements
    than the body can hold (MeshLab crashes on a header cut short and spends minutes
    allocating a huge count), faces in a ``vertex_indices`` list, and for ASCII one complete
    numeric row per line (MeshLab reads uninitialised memory on a malformed row)."""
    size = path.stat().st_size
    with open(path, "rb") as f:
        head = f.read(1 << 20)
    end = head.find(b"end_header")
    if not head.startswith(b"ply") or end < 0:
        raise _corrupt(path, "no complete PLY header")
    newline = head.find(b"\n", end)
    body_start = newline + 1 if newline >= 0 else size
    # elements: [name, count, smallest row in bytes, [is list], [property name], [types]]
    binary, order, elements = None, "<", []
    for tokens in (line.split() for line in head[:end].splitlines()[1:]):
        if not tokens or tokens[0] in (b"comment", b"obj_info"):
            continue
        if tokens[0] == b"format" and len(tokens) == 3:
            binary = tokens[1] != b"ascii"
            order = ">" if tokens[1] == b"binary_big_endian" else "<"
        elif tokens[0] == b"element" and len(tokens) == 3 and tokens[2].isdigit():
            elements.append([tokens[1], int(tokens[2]), 0, [], [], []])
        elif tokens[0] == b"property" and elements and (
                (len(tokens) == 3 and tokens[1] in _PLY_TYPE_SIZES) or
                (len(tokens) == 5 and tokens[1] == b"list" and tokens[2] in _PLY_TYPE_SIZES
                 and tokens[3] in _PLY_TYPE_SIZES)):
            # ASCII: a value and a separator at least; binary: the scalar or the list's count.
            is_list = tokens[1] == b"list"
            elements[-1][2] += _PLY_TYPE_SIZES[tokens[2 if is_list else 1]] if binary else 2
            elements[-1][3].append(is_list)
            elements[-1][4].append(tokens[-1])
            elements[-1][5].append(tokens[2:4] if is_list else [tokens[1]])
        else:
            raise _corrupt(path, f"PLY header line '{b' '.join(tokens).decode(errors='replace')}'")
    if binary is None:
        raise _corrupt(path, "no PLY format line")
    needed = sum(count * row for _, count, row, *_ in elements) - (0 if binary else 1)
    if needed > size - body_start:
        raise _corrupt(path, f"the PLY header counts elements needing at least {needed} bytes, "
                             f"the body has {size - body_start}")
    for name, _, _, _, properties, _ in elements:
        if name == b"face" and not {b"vertex_indices", b"vertex_index"} & set(properties):
            raise _corrupt(path, "PLY faces without a vertex_indices list")
    if not binary:
        _check_ascii_ply_rows(path, body_start, elements)
    else:
        _check_binary_ply_body(path, body_start, elements, order)


_PLY_NUMPY = {b"char": "i1", b"int8": "i1", b"uchar": "u1", b"uint8": "u1", b"short": "i2",
              b"int16": "i2", b"ushort": "u2", b"uint16": "u2", b"int": "i4", b"int32": "i4",
              b"uint": "u4", b"uint32": "u4", b"float": "f4", b"float32": "f4", b"double": "f8",
              b"float64": "f8"}


def _check_binary_ply_body(path: Path, body_start: int, elements, order: str) -> None:
    """Binary rows as the header describes them, the body long enough for all, face lists of
    3+ vertex indices in range (valgrind: MeshLab reads uninitialised memory otherwise)."""
    body = np.fromfile(path, dtype=np.uint8, offset=body_start)
    n_vertices = next((count for name, count, *_ in elements if name == b"vertex"), 0)
    at = 0
    for name, count, _, lists, names, types in elements:
        is_face = name == b"face"
        if not any(lists):
            at += count * sum(np.dtype(order + _PLY_NUMPY[t[0]]).itemsize for t in types)
            continue
        # The regular layout first: every list as long as in the first row.
        fields, position = [], at
        for k, (is_list, kind) in enumerate(zip(lists, types)):
            scalar = np.dtype(order + _PLY_NUMPY[kind[0]])
            if position + scalar.itemsize > len(body):
                raise _corrupt(path, f"the binary PLY body ends in its first {name.decode()} row")
            fields.append((f"p{k}", scalar))
            if is_list:
                length = int(body[position:position + scalar.itemsize].view(scalar)[0])
                item = np.dtype(order + _PLY_NUMPY[kind[1]])
                fields.append((f"v{k}", item, (max(length, 0),)))
                position += scalar.itemsize + max(length, 0) * item.itemsize
            else:
                position += scalar.itemsize
        row = np.dtype(fields)
        rows = body[at:at + count * row.itemsize]
        regular = len(rows) == count * row.itemsize
        if regular:
            rows = rows.view(row)
            regular = all((rows[f"p{k}"] == rows[f"p{k}"][0]).all()
                          for k, is_list in enumerate(lists) if is_list and count)
        if not regular:  # lists of several lengths (polygons), or a corrupt body
            at = _walk_binary_ply_rows(path, body, at, name, count, lists, names, types, order,
                                       n_vertices)
            continue
        for k, is_list in enumerate(lists):
            if not is_list:
                continue
            lengths = rows[f"p{k}"]
            if is_face and names[k] in (b"vertex_indices", b"vertex_index") and count:
                if lengths[0] < 3:
                    raise _corrupt(path, f"binary PLY faces of {int(lengths[0])} vertices")
                indices = rows[f"v{k}"].reshape(count, -1)
                bad = np.flatnonzero(((indices < 0) | (indices >= n_vertices)).any(axis=1))
                if bad.size:
                    raise _bad_index_error(path, bad.tolist(), n_vertices)
        at += count * row.itemsize
    if at > len(body):
        raise _corrupt(path, "the binary PLY body is shorter than its header says")


def _walk_binary_ply_rows(path: Path, body, at: int, name: bytes, count: int, lists, names,
                          types, order: str, n_vertices: int) -> int:
    """Row by row, for lists of several lengths: returns where the element's rows end."""
    shown = name.decode(errors="replace")
    bad = []
    for index in range(count):
        for is_list, property_name, kind in zip(lists, names, types):
            scalar = np.dtype(order + _PLY_NUMPY[kind[0]])
            if at + scalar.itemsize > len(body):
                raise _corrupt(path, f"the binary PLY body ends in {shown} row {index}")
            if not is_list:
                at += scalar.itemsize
                continue
            length = int(body[at:at + scalar.itemsize].view(scalar)[0])
            at += scalar.itemsize
            item = np.dtype(order + _PLY_NUMPY[kind[1]])
            if length < 0 or at + length * item.itemsize > len(body):
                raise _corrupt(path, f"binary PLY {shown} row {index}: a list of {length}")
            values = body[at:at + length * item.itemsize].view(item)
            at += length * item.itemsize
            if name == b"face" and property_name in (b"vertex_indices", b"vertex_index"):
                if length < 3:
                    raise _corrupt(path, f"binary PLY face {index} has {length} vertices")
                if ((values < 0) | (values >= n_vertices)).any():
                    bad.append(index)
    if bad:
        raise _bad_index_error(path, bad, n_vertices)
    return at


def _check_ascii_ply_rows(path: Path, body_start: int, elements) -> None:
    with open(path, "rb") as f:
        f.seek(body_start)
        rows = (line.split() for line in f.read().splitlines())
        rows = (tokens for tokens in rows if tokens)
        number = 0
        for name, count, _, lists, *_ in elements:
            for _ in range(count):
                tokens = next(rows, None)
                number += 1
                if tokens is None:
                    raise _corrupt(path, f"the body ends in {name.decode(errors='replace')} "
                                         f"row {number}")
                at = 0
                try:
                    for is_list in lists:
                        at += 1 + (int(tokens[at]) if is_list else 0)
                    [float(t) for t in tokens]
                except (ValueError, IndexError):
                    at = -1
                if at != len(tokens):
                    raise _corrupt(path, f"body row {number} does not match its "
                                         f"{name.decode(errors='replace')} properties")


def _require_whole_binary_stl(path: Path) -> None:
    """A binary STL cut short loads in MeshLab with made-up corners for its last facets: its
    size must be the 84 header bytes plus 50 per facet the header counts."""
    size = path.stat().st_size
    with open(path, "rb") as f:
        head = f.read(84)
    if len(head) < 84 or head.lstrip().startswith(b"solid"):
        count = None  # ASCII (or too short to be binary: MeshLab has judged it already)
    else:
        count = int.from_bytes(head[80:84], "little")
    if count is not None and size != 84 + 50 * count:
        raise MeshFileError(f"{path}: truncated or corrupt binary STL: its header counts {count} "
                            f"facets ({84 + 50 * count} bytes), the file has {size} bytes",
                            code="parse_error")


_PRELOAD_CHECKS = {".off": _check_off, ".obj": _check_obj, ".ply": _check_ply,
                   ".stl": _require_whole_binary_stl}


def _raw_with_meshio(path: Path):
    """(points, face of each corner, vertex of each corner) of a surface file as written
    (meshio keeps what MeshLab drops), or None when meshio cannot parse it."""
    import meshio

    readers = {".ply": meshio.ply.read, ".obj": meshio.obj.read, ".off": meshio.off.read,
               ".stl": meshio.stl.read}
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # meshio's STL size test overflows on ASCII files
            raw = readers[path.suffix.lower()](str(path))
    except (Exception, SystemExit):
        return None
    points = np.asarray(raw.points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] < 3:
        return None
    triangles = np.concatenate([np.asarray(c.data).reshape(-1, 3) for c in raw.cells
                                if c.type == "triangle"] or [np.empty((0, 3), int)])
    # OBJ's optional 4th coordinate (w) is not a position.
    return points[:, :3], np.repeat(np.arange(len(triangles)), 3), triangles.ravel()


def _refuse_what_meshlab_drops(path: Path, points, corner_face, corner_vertex,
                               facets: bool = False) -> None:
    """Raises naming the non-finite vertices (the facets using them when ``facets``: STL has
    no vertex list) and the faces that repeat a vertex."""
    outside = (corner_vertex < 0) | (corner_vertex >= len(points))
    if outside.any():
        raise _bad_index_error(path, np.unique(corner_face[outside]).tolist(), len(points))
    bad_points = ~np.isfinite(points).all(axis=1)
    if facets:
        bad = np.unique(corner_face[bad_points[corner_vertex]])
        if bad.size:
            raise InputError(f"{path}: {bad.size} facets have non-finite (NaN/inf) coordinates: "
                             f"facets {_few(bad)}", code="non_finite", element_kind="face",
                             elements=[(int(f),) for f in bad])
    elif bad_points.any():
        bad = np.flatnonzero(bad_points)
        raise InputError(f"{path}: {bad.size} vertices have non-finite (NaN/inf) coordinates: "
                         f"vertices {_few(bad)}", code="non_finite", element_kind="vertex",
                         elements=[(int(v),) for v in bad])
    order = np.lexsort((corner_vertex, corner_face))
    face, vertex = corner_face[order], corner_vertex[order]
    repeated = np.unique(face[1:][(face[1:] == face[:-1]) & (vertex[1:] == vertex[:-1])])
    if repeated.size:
        raise SurfaceError(f"{path}: {repeated.size} triangles repeat a vertex (degenerate): "
                           f"triangles {_few(repeated)}", code="degenerate_triangle",
                           element_kind="face", elements=[(int(f),) for f in repeated])
