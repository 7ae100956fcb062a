"""Bad input at the Python entry points: specific exceptions naming the offending elements."""
import numpy as np
import pytest

import lastresort
from lastresort.cli import main
from lastresort.io import atomic_output, read_surface, read_tetmesh, write_tetmesh
from conftest import cube_mesh


def test_non_finite_points_named():
    points, tets, surface = cube_mesh()
    points[[2, 6], 0] = [np.inf, np.nan]
    for call in (lambda: lastresort.tet_quality(points, tets), lambda: lastresort.delaunay(points),
                 lambda: lastresort.validate(points, tets, surface)):
        with pytest.raises(lastresort.InputError) as info:
            call()
        assert info.value.code == "non_finite" and info.value.elements == [(2,), (6,)]


@pytest.mark.parametrize("bad", [np.zeros((4, 2)), np.zeros(12), [[0, 0, "x"]], np.zeros((2, 3, 1))])
def test_points_of_wrong_shape(bad):
    with pytest.raises(lastresort.InputError, match="points"):
        lastresort.delaunay(bad)


def test_indices_out_of_range_wrong_dtype_and_shape():
    points, tets, surface = cube_mesh()
    broken = tets.copy()
    broken[3, 1] = 99
    with pytest.raises(lastresort.InputError) as info:
        lastresort.tet_quality(points, broken)
    assert info.value.elements == [(3,)] and info.value.element_kind == "tet"
    with pytest.raises(lastresort.InputError, match="integer"):
        lastresort.tet_quality(points, tets + 0.5)
    with pytest.raises(lastresort.InputError, match=r"\(m, 4\)"):
        lastresort.tet_quality(points, tets[:, :3])
    with pytest.raises(lastresort.InputError):
        lastresort.missing_faces(tets, -surface)


def test_empty_inputs():
    with pytest.raises(lastresort.InputError):
        lastresort.delaunay(np.empty((0, 3)))
    points, tets, surface = cube_mesh()
    assert lastresort.missing_faces(np.empty((0, 4), int), surface).tolist() == list(range(12))
    assert lastresort.tet_quality(points, np.empty((0, 4), int)).shape == (0,)


def test_inputs_never_modified(samples):
    from lastresort.io import read_surface

    points, surface = read_surface(samples / "folded_sphere_small.ply")
    tets = lastresort.delaunay(points)
    copies = points.copy(), tets.copy(), surface.copy()
    lastresort.validate(points, tets, surface)
    lastresort.missing_faces(tets, surface)
    lastresort.recover_boundary(points, tets, surface)
    assert all(np.array_equal(a, b) for a, b in zip((points, tets, surface), copies))


def test_validator_names_broken_tets():
    points, tets, surface = cube_mesh()
    flat = np.concatenate([points, [[0.5, 0.0, 0.0]]])
    report = lastresort.validate(flat, np.concatenate([tets, [[0, 1, 8, 4]]]), surface)
    assert not report.valid and 6 in report.non_positive_tets.tolist()


@pytest.mark.parametrize("suffix,content", [
    (".mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n3\n0 0 0 1\n"),
    (".vtk", "# vtk DataFile Version 4.2\ntruncated\n"),
    (".vtu", "<VTKFile type='UnstructuredGrid'><Piece NumberOfPoints='4'"),
    (".msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n"),
    (".node", "4 3 0 0\n1 0 0 0\n"),
])
def test_corrupt_tet_mesh_files(tmp_path, suffix, content):
    path = tmp_path / f"bad{suffix}"
    path.write_text(content)
    with pytest.raises(lastresort.MeshFileError):
        read_tetmesh(path)


def test_outputs_are_atomic(tmp_path):
    target = tmp_path / "out.mesh"
    target.write_text("previous")
    with pytest.raises(RuntimeError):
        with atomic_output(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("interrupted")
    assert target.read_text() == "previous"
    assert [p.name for p in tmp_path.iterdir()] == ["out.mesh"]


def test_open_surface_is_refused_naming_border_edges(pymeshlab_samples):
    from lastresort.io import read_surface

    points, surface = read_surface(pymeshlab_samples / "bunny10k_textured.obj")
    tets = lastresort.delaunay(points)
    with pytest.raises(lastresort.SurfaceError) as info:
        lastresort.recover_boundary(points, tets, surface)
    assert info.value.code == "open_surface" and info.value.element_kind == "edge"
    assert len(info.value.elements) == 109


def test_cli_reports_open_surface(pymeshlab_samples, tmp_path, capsys):
    surface = pymeshlab_samples / "bunny10k_textured.obj"
    raw = tmp_path / "raw.mesh"
    assert main(["tetrahedralize", str(surface), "-o", str(raw)]) == 0
    assert main(["recover", str(surface), str(raw), "-o", str(tmp_path / "out.mesh")]) == 3
    err = capsys.readouterr().err
    assert "border" in err.lower() or "open" in err.lower()
    assert not (tmp_path / "out.mesh").exists()


def _cube_with(surface_edit=None, tets_edit=None):
    points, tets, surface = cube_mesh()
    if surface_edit:
        surface = surface_edit(surface.copy())
    if tets_edit:
        tets = tets_edit(tets.copy())
    return points, tets, surface


@pytest.mark.parametrize("edit,code,kind", [
    (lambda s: np.concatenate([s, s[:1]]), "duplicate_triangle", "face"),
    (lambda s: np.concatenate([s, [[0, 0, 1]]]), "degenerate_triangle", "face"),
    (lambda s: s[1:], "open_surface", "edge"),
    (lambda s: np.concatenate([s[:1, ::-1], s[1:]]), "inconsistent_orientation", "edge"),
])
def test_recover_refuses_broken_surfaces_naming_elements(edit, code, kind):
    points, tets, surface = _cube_with(surface_edit=edit)
    with pytest.raises(lastresort.SurfaceError) as info:
        lastresort.recover_boundary(points, tets, surface)
    assert info.value.code == code and info.value.element_kind == kind and info.value.elements


def test_recover_refuses_non_conforming_and_inverted_tets():
    points, tets, surface = cube_mesh()
    inverted = tets.copy()
    inverted[2, [0, 1]] = inverted[2, [1, 0]]
    with pytest.raises(lastresort.MeshError) as info:
        lastresort.recover_boundary(points, inverted, surface)
    assert info.value.elements
    tripled = np.concatenate([tets, tets[:1]])  # one face now in three tets
    with pytest.raises(lastresort.MeshError):
        lastresort.recover_boundary(points, tripled, surface)


def test_delaunay_of_degenerate_lattices_and_cospherical_points_is_valid():
    grid = np.array([[x, y, z] for x in range(4) for y in range(4) for z in range(4)], float) / 3.0
    sphere = np.array([p for p in np.ndindex(11, 11, 11) if sum((np.array(p) - 5) ** 2) == 25], float)
    for points in (grid, sphere, grid * 1e25, grid * 1e-25):
        tets = lastresort.delaunay(points)
        assert lastresort.validate(points, tets).valid
        assert set(np.unique(tets)) == set(range(len(points)))


def test_surface_vertex_missing_from_tets_is_named():
    points, tets, surface = cube_mesh()
    points = np.concatenate([points, [[0.5, 0.5, 2.0]]])
    surface = np.concatenate([surface, [[4, 5, 8]]])
    with pytest.raises(lastresort.LastResortError) as info:
        lastresort.recover_boundary(points, tets, surface)
    assert info.value.elements


def test_cli_exit_status_for_a_broken_surface(tmp_path, samples):
    from lastresort.io import write_surface

    points, tets, surface = cube_mesh()
    bad = tmp_path / "open.ply"
    write_surface(bad, points, surface[1:])
    raw = tmp_path / "raw.mesh"
    assert main(["tetrahedralize", str(bad), "-o", str(raw)]) == 0
    assert main(["recover", str(bad), str(raw), "-o", str(tmp_path / "out.mesh")]) == 3
    assert not (tmp_path / "out.mesh").exists()


# --- more of issue #9's catalogue at the Python API -----------------------------------------

@pytest.mark.parametrize("scale", [1e30, 1e-30, 2.0 ** -300, 2.0 ** 300])
def test_huge_and_tiny_scales_recover_and_improve_keeping_coordinates(samples, scale):
    from lastresort.io import read_surface

    points, surface = read_surface(samples / "folded_sphere_small.ply")
    points = points * scale
    given = points.copy()
    tets = lastresort.delaunay(points)
    new_tets, materials, report = lastresort.recover_boundary(points, tets, surface)
    assert report["missing_faces_after"] == 0 and report["valid"]
    assert np.array_equal(report["points"], given) and np.array_equal(points, given)
    better, materials, improvement = lastresort.improve_quality(points, new_tets, surface, materials)
    assert improvement["valid"] and lastresort.validate(points, better, surface).valid
    assert improvement["quality_after"]["min"] >= improvement["quality_before"]["min"]


def _wide_span_cube():
    points, tets, surface = cube_mesh()
    points[7] = [1e40, 1e40, 1e40]
    points[1] = [1e-40, 0.0, 0.0]
    return points, tets, surface


@pytest.mark.parametrize("call", [
    lambda p, t, s: lastresort.delaunay(p),
    lambda p, t, s: lastresort.tet_quality(p, t),
    lambda p, t, s: lastresort.quality_stats(p, t),
    lambda p, t, s: lastresort.validate(p, t, s),
    lambda p, t, s: lastresort.check_surface(p, s),
    lambda p, t, s: lastresort.recover_boundary(p, t, s),
    lambda p, t, s: lastresort.improve_quality(p, t, s),
    lambda p, t, s: lastresort.fill_cavity(p, s),
], ids=["delaunay", "tet_quality", "quality_stats", "validate", "check_surface", "recover_boundary",
        "improve_quality", "fill_cavity"])
def test_coordinate_span_beyond_2_200_is_refused_naming_the_extremes(call):
    with pytest.raises(lastresort.InputError, match=r"2\^200") as info:
        call(*_wide_span_cube())
    assert info.value.element_kind == "vertex" and info.value.elements == [(1,), (7,)]


def test_carve_at_tiny_scale_and_wide_span():
    points, tets, surface = cube_mesh()
    assert len(lastresort.carve(points * 2.0 ** -600, tets, surface)) == 6
    with pytest.raises(lastresort.InputError, match=r"2\^200"):
        lastresort.carve(*_wide_span_cube())


def test_duplicate_points_unused_by_the_tets_are_allowed_and_named_when_used():
    points, tets, surface = cube_mesh()
    points = np.concatenate([points, points[:1]])  # point 8 repeats point 0
    new_tets, materials, report = lastresort.recover_boundary(points, tets, surface)
    assert report["valid"] and 8 not in new_tets
    on_copy = np.where(surface == 0, 8, surface)  # the surface on the copy, which no tet uses
    with pytest.raises(lastresort.UnmatchedVertexError) as info:
        lastresort.recover_boundary(points, tets, on_copy)
    assert info.value.elements == [(8,)]


def test_zero_area_triangle_with_distinct_vertices_is_named():
    points, tets, surface = cube_mesh()
    a, b, c = surface[0]
    m = len(points)
    points = np.concatenate([points, [(points[a] + points[b]) / 2]])
    surface = np.concatenate([surface[1:], [[a, m, c], [m, b, c], [a, b, m]]])
    tets = lastresort.delaunay(points)
    with pytest.raises(lastresort.SurfaceError) as info:
        lastresort.recover_boundary(points, tets, surface)
    assert info.value.code == "degenerate_triangle" and info.value.elements == [(len(surface) - 1,)]


def test_complex_and_ragged_arrays_are_input_errors():
    points, tets, surface = cube_mesh()
    with pytest.raises(lastresort.InputError, match="complex"):
        lastresort.tet_quality(points + 1j, tets)
    with pytest.raises(lastresort.InputError, match="integer"):
        lastresort.missing_faces([[0, 1, 2, 3], [4, 5]], surface)
    with pytest.raises(lastresort.InputError):
        lastresort.delaunay([[0, 0, 0], [1, 0]])


def test_inward_oriented_surface_is_fixed_and_said():
    """A shell given inward as a whole is reversed (exactly decided) and listed."""
    points, tets, surface = cube_mesh()
    new_tets, _, report = lastresort.recover_boundary(points, tets, surface[:, ::-1])
    assert report["recovered_faces"] == 0 and report["valid"] and len(new_tets) == len(tets)
    assert report["reversed_faces"] == list(range(len(surface)))


def test_only_the_inward_shell_of_nested_shells_is_reversed(samples):
    points, surface = read_surface(samples / "nested_shells.ply")
    # The shell of the last triangle: its edge-connected part.
    by_edge = {}
    for f, t in enumerate(surface):
        for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            by_edge.setdefault((min(a, b), max(a, b)), []).append(f)
    inner = np.zeros(len(surface), bool)
    stack = [len(surface) - 1]
    while stack:
        f = stack.pop()
        if inner[f]:
            continue
        inner[f] = True
        t = surface[f]
        for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            stack.extend(by_edge[(min(a, b), max(a, b))])
    assert 0 < inner.sum() < len(surface)
    given = surface.copy()
    given[inner] = given[inner][:, ::-1]
    tets = lastresort.delaunay(points)
    _, materials, report = lastresort.recover_boundary(points, tets, given)
    _, expected_materials, expected = lastresort.recover_boundary(points, tets, surface)
    assert report["reversed_faces"] == np.flatnonzero(inner).tolist()
    assert expected["reversed_faces"] == [] and report["valid"]
    assert np.array_equal(materials, expected_materials)


@pytest.mark.parametrize("call", ["recover_boundary", "improve_quality"])
def test_overlapping_tets_are_refused(call):
    points, tets, surface = cube_mesh()
    points = np.concatenate([points, [[0.5, 0.5, 0.5]]])
    tets = np.concatenate([tets, [[0, 1, 2, 8]]])
    with pytest.raises(lastresort.MeshError) as info:
        getattr(lastresort, call)(points, tets, surface)
    assert (6,) in info.value.elements


def test_improve_refuses_a_flat_tet():
    points, tets, surface = cube_mesh()
    points = np.concatenate([points, [[0.5, 0.0, 0.0]]])
    tets = np.concatenate([tets, [[0, 1, 8, 4]]])
    with pytest.raises(lastresort.MeshError) as info:
        lastresort.improve_quality(points, tets)
    assert info.value.elements == [(6,)]


def self_folding_fan():
    """11 positive tets around the edge (0, 1), each sharing a face with the next, turning
    1.375 times on a slowly widening circle: locally conforming, one face-connected part,
    overlapping itself. Listed from the middle of the fan (tets 5..10, then 0..4)."""
    ring = [[(1 + 0.01 * i) * np.cos(i * np.pi / 4), (1 + 0.01 * i) * np.sin(i * np.pi / 4), 0.0]
            for i in range(12)]
    points = np.array([[0, 0, -1.0], [0, 0, 1.0]] + ring)
    tets = np.array([[0, 1, 2 + i, 3 + i] for i in range(11)])
    assert np.all(lastresort.tet_quality(points, tets) > 0)
    return points, tets[list(range(5, 11)) + list(range(5))]


@pytest.mark.parametrize("call", ["validate", "improve_quality"])
def test_a_mesh_folding_over_itself_is_not_valid(call):
    points, tets = self_folding_fan()
    if call == "validate":
        assert not lastresort.validate(points, tets).valid
    else:
        with pytest.raises(lastresort.MeshError):
            lastresort.improve_quality(points, tets)


def test_writing_where_a_folder_is_in_the_way_is_a_mesh_file_error(tmp_path):
    points, tets, _ = cube_mesh()
    (tmp_path / "taken.vtu").mkdir()
    (tmp_path / "file").write_text("")
    for target in (tmp_path / "taken.vtu", tmp_path / "file" / "below.mesh"):
        with pytest.raises(lastresort.MeshFileError, match="cannot write"):
            write_tetmesh(target, lastresort.TetMesh(points, tets))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file", "taken.vtu"]
    assert list((tmp_path / "taken.vtu").iterdir()) == []


def test_whitespace_meshlab_does_not_split_on_is_refused(tmp_path):
    """Found by Hypothesis in CI: 'v\\x0b0 0 0' is a vertex line for Python but not for
    MeshLab, whose reader then returned faces pointing past its vertices."""
    lines = [b"v 0 0 0", b"v 1 0 0", b"v 0 1 0", b"v 0 0 1", b"f 1 3 2", b"f 1 2 4", b"f 1 4 3", b"f 2 3 4"]
    path = tmp_path / "tab.obj"
    path.write_bytes(b"\n".join([b"v\x0b0 0 0"] + lines[1:]) + b"\n")
    with pytest.raises(lastresort.MeshFileError, match="line 1 has a vertical tab"):
        read_surface(path)
    path.write_bytes(b"\n".join(lines) + b"\n")  # the same file with a space reads fine
    points, triangles = read_surface(path)
    assert len(points) == 4 and len(triangles) == 4
