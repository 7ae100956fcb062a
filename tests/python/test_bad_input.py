"""Bad input at the Python entry points: specific exceptions naming the offending elements."""
import numpy as np
import pytest

import lastresort
from lastresort.cli import main
from lastresort.io import atomic_output, read_tetmesh, write_tetmesh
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
