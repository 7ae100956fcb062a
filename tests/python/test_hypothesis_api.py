"""Property tests of the Python API with Hypothesis (issue #9's fuzzing).

Derandomized and database-less, with bounded example counts: CI runs the same
examples every time, in bounded time. Each property says what must hold for any
input: a valid result or a lastresort error, never another exception or a crash.
"""
import re
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from scipy.spatial import ConvexHull

import lastresort
import lastresort._core as core
from conftest import cube_mesh

FUZZ = settings(max_examples=200, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


# --- point clouds ---------------------------------------------------------------------------

def _integer_lattice(draw):
    n = [draw(st.integers(1, 4)) for _ in range(3)]
    return np.array(list(np.ndindex(*n)), float)


def _cospherical(draw):
    r2 = draw(st.sampled_from([3, 9, 11, 17, 25]))
    r = int(np.sqrt(r2)) + 1
    grid = np.array(list(np.ndindex(2 * r + 1, 2 * r + 1, 2 * r + 1))) - r
    return grid[(grid ** 2).sum(axis=1) == r2].astype(float)


def _random_floats(draw):
    n = draw(st.integers(0, 30))
    # Tiny magnitudes are zeroed: spans beyond 2^200 come from point_clouds' own option.
    coordinate = st.floats(-1.0, 1.0, allow_nan=False).map(lambda x: x if abs(x) > 1e-6 else 0.0)
    return np.array(draw(st.lists(st.tuples(coordinate, coordinate, coordinate),
                                  min_size=n, max_size=n)), float).reshape(-1, 3)


def _small_integers(draw):
    n = draw(st.integers(0, 30))
    return np.array(draw(st.lists(st.tuples(*[st.integers(-2, 2)] * 3), min_size=n, max_size=n)),
                    float).reshape(-1, 3)


@st.composite
def point_clouds(draw):
    """Random, small-integer (many coplanar/collinear subsets), lattice and cospherical
    clouds, with optional duplicated rows, a coplanar slab, and a power-of-ten scale."""
    points = draw(st.sampled_from([_random_floats, _small_integers, _integer_lattice,
                                   _cospherical]))(draw)
    if len(points) and draw(st.booleans()):
        repeats = draw(st.lists(st.integers(0, len(points) - 1), max_size=5))
        points = np.concatenate([points, points[repeats]])
    if draw(st.booleans()):  # flatten part (or all) of the cloud onto a plane
        count = draw(st.integers(0, len(points)))
        points = points.copy()
        points[:count, 2] = 0.0
    if len(points) and draw(st.integers(0, 9)) == 0:  # one point far out: a huge span
        points = points.copy()
        points[draw(st.integers(0, len(points) - 1))] *= 2.0 ** draw(st.sampled_from([-230, 230]))
        return points
    return points * 10.0 ** draw(st.sampled_from([0, 0, 0, -30, 30, -150, 150, -300, 300]))


def exactly_coplanar(points) -> bool:
    """All points on one plane (or line, or point), decided with exact rationals."""
    unique = [tuple(Fraction(x) for x in p) for p in np.unique(points, axis=0)]
    if len(unique) < 4:
        return True

    def sub(a, b):
        return [x - y for x, y in zip(a, b)]

    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

    origin, rest = unique[0], unique[1:]
    u = sub(rest[0], origin)
    normal = next((cross(u, sub(p, origin)) for p in rest[1:]
                   if any(cross(u, sub(p, origin)))), None)
    if normal is None:
        return True  # collinear
    return all(sum(n * d for n, d in zip(normal, sub(p, origin))) == 0 for p in rest)


def magnitude_span(points) -> float:
    """log2 of the largest over the smallest nonzero coordinate magnitude."""
    nonzero = np.abs(points[points != 0])
    return float(np.log2(nonzero.max()) - np.log2(nonzero.min())) if nonzero.size else 0.0


@FUZZ
@given(point_clouds())
def test_delaunay_is_valid_or_refused_for_a_reason(points):
    try:
        tets, duplicates = lastresort.delaunay(points, return_duplicates=True)
    except lastresort.InputError as exc:
        # Refusals must be justified: too few distinct points, all coplanar, or a range
        # beyond the exact predicates'.
        unique = np.unique(points, axis=0)
        if exc.code == "degenerate_input" or "at least 4 points" in str(exc):
            assert len(unique) < 4 or exactly_coplanar(points), str(exc)
        else:
            assert "2^200" in str(exc) and magnitude_span(points) > 190, str(exc)
        return
    assert not exactly_coplanar(points)
    report = lastresort.validate(points, tets)
    assert report.valid, report.summary
    # Every distinct point is a vertex; each repeat is named with the earlier point it repeats.
    kept = np.setdiff1d(np.arange(len(points)), duplicates[:, 0])
    assert np.array_equal(np.unique(tets), kept)
    assert all(np.array_equal(points[d], points[k]) and k < d for d, k in duplicates)
    # The tets tile the hull: their volumes add up to the hull's (in the scale of the cloud).
    scale = np.abs(points).max()
    unit = points / scale
    a, b, c, d = (unit[tets[:, i]] for i in range(4))
    volume = np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)).sum() / 6
    assert volume == pytest.approx(ConvexHull(unit).volume, rel=1e-9, abs=1e-12)


@settings(FUZZ, max_examples=25)
@given(point_clouds())
def test_delaunay_has_empty_circumspheres(points):
    assume(4 <= len(points) <= 40 and magnitude_span(points) < 150)
    try:
        tets = lastresort.delaunay(points)
    except lastresort.InputError:
        assume(False)
    for t in tets:
        others = np.setdiff1d(np.arange(len(points)), t)
        a, b, c, d = points[t]
        assert all(core.insphere(a, b, c, d, points[o]) <= 0 for o in others)


# --- malformed arrays at every public function ----------------------------------------------

def _cube_args():
    points, tets, surface = cube_mesh()
    return points, tets.astype(np.int64), surface.astype(np.int64)


def _calls(points, tets, surface, materials):
    """Every public entry point with the given arrays in their slots."""
    shell = surface
    return {
        "delaunay": lambda: lastresort.delaunay(points),
        "tet_quality": lambda: lastresort.tet_quality(points, tets),
        "quality_stats": lambda: lastresort.quality_stats(points, tets),
        "validate": lambda: lastresort.validate(points, tets, surface, materials),
        "check_surface": lambda: lastresort.check_surface(points, surface),
        "missing_faces": lambda: lastresort.missing_faces(tets, surface),
        "missing_edges": lambda: lastresort.missing_edges(tets, surface),
        "boundary_faces": lambda: lastresort.boundary_faces(tets),
        "carve": lambda: lastresort.carve(points, tets, surface),
        "recover_boundary": lambda: lastresort.recover_boundary(points, tets, surface, materials),
        "improve_quality": lambda: lastresort.improve_quality(points, tets, surface, materials),
        "fill_cavity": lambda: lastresort.fill_cavity(points, shell, budget=2000),
        "TetMesh": lambda: lastresort.TetMesh(points, tets, materials),
    }


BAD_DTYPES = st.sampled_from([np.float64, np.float32, np.int64, np.int32, np.uint8, np.int8,
                              np.bool_, np.complex128, np.float16, np.uint64])


@st.composite
def bad_arrays(draw):
    """Arrays of any dtype and small shape, with NaN/inf, huge, negative or fractional
    entries; or ragged lists, strings and scalars."""
    kind = draw(st.sampled_from(["array", "array", "array", "ragged", "strings", "scalar", "none"]))
    if kind == "ragged":
        return [[0, 1, 2], [3, 4]]
    if kind == "strings":
        return np.array([["a", "b", "c", "d"]] * 3)
    if kind == "scalar":
        return draw(st.sampled_from([0, 1.5, np.nan, "x"]))
    if kind == "none":
        return None
    dtype = draw(BAD_DTYPES)
    shape = draw(hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=6))
    if np.dtype(dtype).kind in "fc":
        width = {np.float16: 16, np.float32: 32}.get(dtype, 64)
        elements = st.one_of(st.floats(width=width),  # any value, NaN and inf included
                             st.sampled_from([0.0, 1.0, 2.0, 7.0, 0.5, -1.0]))
    elif np.dtype(dtype).kind == "b":
        elements = st.booleans()
    else:
        info = np.iinfo(dtype)
        elements = st.one_of(st.integers(info.min, info.max), st.integers(max(info.min, -2), 9))
    return draw(hnp.arrays(dtype, shape, elements=elements))


@FUZZ
@given(slot=st.sampled_from(["points", "tets", "surface", "materials"]), bad=bad_arrays(),
       function=st.sampled_from(sorted(_calls(*_cube_args(), None))))
def test_malformed_arrays_raise_lastresort_errors(slot, bad, function):
    args = dict(zip(("points", "tets", "surface"), _cube_args()), materials=None)
    args[slot] = bad
    copies = {k: np.array(v, copy=True) for k, v in args.items() if isinstance(v, np.ndarray)}
    try:
        _calls(**args)[function]()
    except lastresort.LastResortError as exc:
        assert isinstance(exc, (lastresort.InputError, lastresort.SurfaceError,
                                lastresort.MeshError)), exc
        assert not isinstance(exc, lastresort.InternalError), exc
        assert str(exc)
    # Anything else (TypeError, numpy's ValueError, IndexError...) fails the test; so does a
    # crash, which ends the process.
    for k, v in copies.items():  # inputs are never modified
        assert np.array_equal(args[k], v, equal_nan=v.dtype.kind in "fc")


@FUZZ
@given(function=st.sampled_from(["tet_quality", "quality_stats", "recover_boundary",
                                 "improve_quality", "fill_cavity"]),
       measure=st.one_of(st.sampled_from(["", "nope", "VOLUME_RATIO", "volume_ratio "]),
                         st.text(max_size=8)),
       number=st.sampled_from([np.nan, np.inf, -np.inf, -1.0, 1e300]))
def test_bad_options_raise_lastresort_errors(function, measure, number):
    assume(measure not in lastresort.QUALITY_MEASURES)
    points, tets, surface = _cube_args()
    calls = {
        "tet_quality": lambda: lastresort.tet_quality(points, tets, measure=measure),
        "quality_stats": lambda: lastresort.quality_stats(points, tets, measure=measure),
        "recover_boundary": lambda: lastresort.recover_boundary(points, tets, surface,
                                                                measure=measure),
        "improve_quality": lambda: lastresort.improve_quality(points, tets, surface,
                                                              measure=measure),
        "fill_cavity": lambda: lastresort.fill_cavity(points, surface, measure=measure),
    }
    with pytest.raises(lastresort.InputError, match="measure"):
        calls[function]()
    # Out-of-range numbers are either refused as bad input or give a valid result.
    numeric = {
        "tet_quality": lambda: lastresort.recover_boundary(points, tets, surface, path="bogus"),
        "quality_stats": lambda: lastresort.quality_stats(points, tets, threshold=number),
        "recover_boundary": lambda: lastresort.recover_boundary(points, tets, surface,
                                                                threshold=number),
        "improve_quality": lambda: lastresort.improve_quality(points, tets, surface,
                                                              threshold=number),
        "fill_cavity": lambda: lastresort.fill_cavity(points, surface, threshold=number,
                                                      budget=2000),
    }
    try:
        result = numeric[function]()
    except lastresort.InputError as exc:
        assert str(exc)
        return
    assert function != "tet_quality"  # path="bogus" must be refused
    if function == "recover_boundary":
        assert lastresort.validate(points, result.tets, surface).valid or result.report["unrecovered"]
    if function == "improve_quality":
        assert result.report["valid"]


# --- recovery and cavity filling on random convex shapes ------------------------------------

def convex_shell(points):
    """The convex hull's triangles over its own vertices (reindexed), oriented outward."""
    hull = ConvexHull(points)
    used = np.unique(hull.simplices)
    vertices = points[used]
    remap = np.full(len(points), -1)
    remap[used] = np.arange(len(used))
    triangles = remap[hull.simplices]
    centre = vertices.mean(axis=0)
    for t in triangles:
        a, b, c = vertices[t]
        if np.dot(np.cross(b - a, c - a), a - centre) < 0:
            t[[1, 2]] = t[[2, 1]]
    return vertices, triangles


@st.composite
def convex_polyhedra(draw, max_points=24):
    """Hull vertices of random clouds: floats, or small integers (coplanar facets, whose
    triangulation the hull chooses and Delaunay may not), with a random scale."""
    n = draw(st.integers(5, max_points))
    kind = draw(st.sampled_from(["floats", "sphere", "integers", "box", "cospherical"]))
    if kind == "cospherical":  # integer points on a sphere: convex, many coplanar quads
        raw = _cospherical(draw)
        raw = raw[draw(st.permutations(range(len(raw))))[:n]]
    elif kind == "box":  # an integer box with points on its faces: coplanar facets
        sides = np.array([draw(st.integers(1, 3)) for _ in range(3)])
        raw = np.array(list(np.ndindex(*(sides + 1))), float)
        raw = raw[(raw == 0).any(axis=1) | (raw == sides).any(axis=1)]
        raw = raw[draw(st.permutations(range(len(raw))))[:n]]
    else:
        if kind == "integers":
            coordinate = st.integers(-3, 3).map(float)
        else:  # no tiny magnitudes: a span beyond 2^200 is refused, tested above
            coordinate = st.floats(-1.0, 1.0, allow_nan=False).map(
                lambda x: x if abs(x) > 1e-6 else 0.0)
        raw = np.array(draw(st.lists(st.tuples(coordinate, coordinate, coordinate),
                                     min_size=n, max_size=n)))
        if kind == "sphere":  # all in convex position
            lengths = np.linalg.norm(raw, axis=1)
            raw = raw[lengths > 1e-3] / lengths[lengths > 1e-3, None]
    raw = np.unique(raw, axis=0)
    assume(len(raw) >= 4 and not exactly_coplanar(raw))
    try:
        vertices, triangles = convex_shell(raw)
    except Exception:  # qhull refuses nearly flat clouds
        assume(False)
    # Qhull may emit zero-area or slightly wrong triangles for nearly coplanar facets: keep
    # the shells the exact checker accepts (the properties are about good surfaces).
    assume(lastresort.check_surface(vertices, triangles).ok)
    scale = 2.0 ** draw(st.sampled_from([0, 0, -100, 100, -200, 200]))
    return vertices * scale, triangles


@FUZZ
@given(convex_polyhedra(), st.integers(0, 6), st.integers(0, 3))
def test_recover_boundary_recovers_every_face_of_a_convex_surface(shape, interior, seed):
    vertices, surface = shape
    rng = np.random.default_rng(seed)
    # Interior points: convex combinations with all weights >= 1/(2n) stay strictly inside.
    weights = rng.uniform(1.0, 2.0, (interior, len(vertices)))
    inside = (weights / weights.sum(axis=1, keepdims=True)) @ vertices
    points = np.concatenate([vertices, inside])
    tets = lastresort.delaunay(points, seed=seed)
    new_tets, materials, report = lastresort.recover_boundary(points, tets, surface)
    assert report["missing_faces_after"] == 0 and not report["unrecovered"], report["unrecovered"]
    assert report["valid"] and report["steiner_points"] == 0
    assert np.array_equal(report["points"], points)
    verdict = lastresort.validate(points, new_tets, surface)
    assert verdict.valid, verdict.summary
    assert len(lastresort.missing_faces(new_tets, surface)) == 0


@FUZZ
@given(convex_polyhedra(max_points=10))
def test_fill_cavity_fills_a_convex_polyhedron_optimally(shape):
    vertices, shell = shape
    fill = lastresort.fill_cavity(vertices, shell)
    assert fill.status == "optimal", fill
    verdict = lastresort.validate(vertices, fill.tets, shell)
    assert verdict.valid, verdict.summary
    quality = lastresort.tet_quality(vertices, fill.tets)
    assert np.all(quality > 0)
    assert fill.min_quality == pytest.approx(quality.min(), rel=1e-9)


# --- mutated files ----------------------------------------------------------------------------

@st.composite
def mutated(draw, data: bytes) -> bytes:
    """A few byte edits of a valid file: overwrite, delete a run, insert a troublesome token,
    or cut the rest."""
    data = bytearray(data)
    for _ in range(draw(st.integers(1, 4))):
        at = draw(st.integers(0, max(len(data) - 1, 0)))
        edit = draw(st.sampled_from(["set", "delete", "insert", "cut"]))
        if edit == "set" and data:
            data[at] = draw(st.integers(0, 255))
        elif edit == "delete":
            del data[at:at + draw(st.integers(1, 20))]
        elif edit == "insert":
            data[at:at] = draw(st.sampled_from([b"0", b"-1", b"9999999999", b"nan", b" ", b"\n",
                                                b"#", b"e", b"/", b"//", b"3", b"f", b"v"]))
        else:
            del data[at:]
    return bytes(data)


def _surface_samples(tmp):
    """Valid cube files: hand-written ASCII and pymeshlab's own output, per format."""
    from test_cli_bad_input import write_surface_file
    from lastresort.io import write_surface

    points, _, surface = cube_mesh()
    files = {}
    for suffix in (".ply", ".obj", ".off", ".stl"):
        write_surface_file(tmp / f"ascii{suffix}", points, surface)
        write_surface(tmp / f"meshlab{suffix}", points, surface)
        files[f"ascii{suffix}"] = (tmp / f"ascii{suffix}").read_bytes()
        # pymeshlab's OBJ names the (random) temporary file: fixed, for fixed examples.
        files[f"meshlab{suffix}"] = re.sub(rb"# Object .*", b"# Object cube",
                                           (tmp / f"meshlab{suffix}").read_bytes())
    return files


@pytest.fixture(scope="module")
def surface_samples(tmp_path_factory):
    return _surface_samples(tmp_path_factory.mktemp("surfaces"))


def _tet_samples(tmp):
    from lastresort.io import write_tetmesh

    points, tets, _ = cube_mesh()
    files = {}
    for suffix in (".mesh", ".vtu", ".vtk", ".msh", ".node"):
        write_tetmesh(tmp / f"cube{suffix}", lastresort.TetMesh(points, tets))
        files[suffix] = (tmp / f"cube{suffix}").read_bytes()
    files[".ele"] = (tmp / "cube.ele").read_bytes()
    return files


@pytest.fixture(scope="module")
def tet_samples(tmp_path_factory):
    return _tet_samples(tmp_path_factory.mktemp("tets"))


@settings(FUZZ, max_examples=300)
@given(data=st.data())
def test_mutated_surface_files_are_read_or_refused(surface_samples, tmp_path_factory, data):
    # In this process: MeshLab's importers crash on some broken files, which read_surface
    # must refuse before they see them (a crash here ends the run).
    name = data.draw(st.sampled_from(sorted(surface_samples)))
    path = tmp_path_factory.mktemp("m") / name
    path.write_bytes(data.draw(mutated(surface_samples[name])))
    try:
        points, triangles = read_surface_file(path)
    except lastresort.LastResortError as exc:
        assert str(path) in str(exc)
        return
    assert points.dtype == np.float64 and points.shape[1] == 3 and np.isfinite(points).all()
    assert triangles.min() >= 0 and triangles.max() < len(points)


def read_surface_file(path):
    from lastresort.io import read_surface

    return read_surface(path)


@settings(FUZZ, max_examples=300)
@given(data=st.data())
def test_mutated_tet_mesh_files_are_read_or_refused(tet_samples, tmp_path_factory, data):
    from lastresort.io import read_tetmesh

    suffix = data.draw(st.sampled_from([".mesh", ".vtu", ".vtk", ".msh", ".node", ".ele"]))
    folder = tmp_path_factory.mktemp("m")
    for part, content in tet_samples.items():
        if part in (".node", ".ele"):
            (folder / f"cube{part}").write_bytes(content)
    (folder / f"cube{suffix}").write_bytes(data.draw(mutated(tet_samples[suffix])))
    try:
        mesh = read_tetmesh(folder / f"cube{'.node' if suffix == '.ele' else suffix}")
    except lastresort.LastResortError as exc:
        assert "cube" in str(exc)
        return
    assert np.isfinite(mesh.points).all() and mesh.tets.max() < len(mesh.points)
    assert len(mesh.materials) == len(mesh.tets)


@settings(FUZZ, max_examples=400)
@given(data=st.data())
def test_fast_and_line_by_line_surface_checks_agree(surface_samples, tmp_path_factory, data):
    """The vectorized OBJ/OFF scans accept only what the line-by-line checks accept, and
    refuse by name only what they refuse."""
    import lastresort._surface_files as lio

    name = data.draw(st.sampled_from([n for n in sorted(surface_samples)
                                      if n.endswith((".obj", ".off"))]))
    path = tmp_path_factory.mktemp("m") / name
    path.write_bytes(data.draw(mutated(surface_samples[name])))
    fast, slow = (lio._scan_obj, lio._check_obj_slowly) if name.endswith(".obj") else (
        lio._scan_off, lio._check_off_slowly)

    def outcome(check):
        try:
            check(path)
            return "accepted"
        except lastresort.LastResortError:
            return "refused"
        except (lio._Irregular, IndexError, ValueError):
            return "irregular"

    fast_says, slow_says = outcome(fast), outcome(slow)
    assert slow_says != "irregular"
    if fast_says != "irregular":
        assert fast_says == slow_says
