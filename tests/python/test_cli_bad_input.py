"""Issue #9's bad-input catalogue at the command line.

Each entry runs the CLI (``lastresort.cli.main`` in-process, plus real runs of the
console script) on files written to a temporary folder and checks the exit status
(0 success, 1 incomplete, 3 bad input; see ``lastresort.cli``), that the message
names the offending elements, that nothing is left behind on error (no output,
no temporary file) and that the input files are byte-unchanged.
"""
import json
import os
import subprocess
import sys
from pathlib import Path

import meshio
import numpy as np
import pytest

import lastresort
from lastresort.cli import main
from conftest import cube_mesh, read_surface

SURFACE_FORMATS = (".ply", ".obj", ".off", ".stl")
TET_FORMATS = (".mesh", ".vtu", ".vtk", ".msh", ".node")
COMMANDS = ("check", "recover", "improve")


# --- writing inputs -------------------------------------------------------------------------

def _num(x) -> str:
    """A coordinate as text that reads back as exactly the same double (or nan/inf)."""
    return repr(float(x)) if np.isfinite(x) else str(float(x))


def write_surface_file(path: Path, points, triangles) -> Path:
    """A surface in an ASCII format, by hand, so that NaN, repeated indices and exact
    doubles reach the file as given (pymeshlab would clean or round them)."""
    points, triangles = np.asarray(points, float), np.asarray(triangles, int)
    rows = [" ".join(_num(x) for x in p) for p in points]
    if path.suffix == ".ply":
        text = ("ply\nformat ascii 1.0\n"
                f"element vertex {len(points)}\nproperty double x\nproperty double y\nproperty double z\n"
                f"element face {len(triangles)}\nproperty list uchar int vertex_indices\nend_header\n"
                + "".join(r + "\n" for r in rows) + "".join(f"3 {a} {b} {c}\n" for a, b, c in triangles))
    elif path.suffix == ".obj":
        text = ("".join(f"v {r}\n" for r in rows)
                + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in triangles))
    elif path.suffix == ".off":
        text = (f"OFF\n{len(points)} {len(triangles)} 0\n" + "".join(r + "\n" for r in rows)
                + "".join(f"3 {a} {b} {c}\n" for a, b, c in triangles))
    elif path.suffix == ".stl":
        facets = []
        for t in triangles:
            corners = "".join(f"      vertex {rows[v]}\n" for v in t)
            facets.append(f"  facet normal 0 0 0\n    outer loop\n{corners}    endloop\n  endfacet\n")
        text = "solid s\n" + "".join(facets) + "endsolid s\n"
    else:
        raise ValueError(path.suffix)
    path.write_text(text)
    return path


def write_tet_file(path: Path, points, tets) -> Path:
    mesh = meshio.Mesh(np.asarray(points, float), [("tetra", np.asarray(tets))])
    formats = {".node": "tetgen", ".msh": "gmsh"}  # meshio would write .msh as ANSYS
    meshio.write(str(path), mesh, file_format=formats.get(path.suffix))
    return path


def files_of(folder: Path) -> dict:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


def run(capsys, *args):
    """Runs the CLI in-process: (exit status, stdout, stderr)."""
    status = main([str(a) for a in args])
    out = capsys.readouterr()
    return status, out.out, out.err


def check_lists_and_recover_refuses(capsys, folder, surface, tetmesh, listed, *needles):
    """``check`` exits 1 with ``listed`` in its report; ``recover`` refuses the same input
    naming ``needles`` (see ``refused``)."""
    status, stdout, _ = run(capsys, "check", surface, tetmesh)
    assert status == 1 and listed in stdout, stdout
    refused(capsys, folder, ["recover", surface, tetmesh, "-o", folder / "o.mesh"], *needles)


def command_args(command, surface, tetmesh, out):
    if command == "check":
        return ["check", surface, tetmesh]
    if command == "recover":
        return ["recover", surface, tetmesh, "-o", out, "--report", out.with_suffix(".json")]
    return ["improve", tetmesh, "--surface", surface, "-o", out, "--report", out.with_suffix(".json")]


def refused(capsys, folder, args, *needles):
    """Runs a command that must fail with exit status 3 naming ``needles`` on stderr,
    writing nothing and changing no input file."""
    before = files_of(folder)
    status, _, err = run(capsys, *args)
    assert status == 3, err
    assert "lastresort: error: " in err  # (meshio may print its own warnings first)
    for needle in needles:
        assert needle in err, (needle, err)
    assert files_of(folder) == before  # no output, no temporary file, inputs byte-unchanged
    return err


def cube_files(folder, surface_suffix=".ply", tet_suffix=".vtu", points=None, tets=None,
               surface=None):
    p, t, s = cube_mesh()
    p = p if points is None else points
    t = t if tets is None else tets
    s = s if surface is None else surface
    return (write_surface_file(folder / f"surface{surface_suffix}", p, s),
            write_tet_file(folder / f"mesh{tet_suffix}", p, t))


# --- coordinates ----------------------------------------------------------------------------

@pytest.mark.parametrize("suffix", SURFACE_FORMATS)
def test_non_finite_coordinates_in_a_surface_file(tmp_path, capsys, suffix):
    points, tets, surface = cube_mesh()
    points[5, 1] = np.nan
    points[6, 2] = -np.inf
    path = write_surface_file(tmp_path / f"bad{suffix}", points, surface)
    good = write_tet_file(tmp_path / "good.vtu", *cube_mesh()[:2])
    # STL has no vertex list: the facets using the bad corners are named instead.
    named = ("facets", "offending faces: [") if suffix == ".stl" else (
        "non-finite", "offending vertices: [5], [6]")
    refused(capsys, tmp_path, ["tetrahedralize", path, "-o", tmp_path / "out.mesh"], *named)
    for command in COMMANDS:
        refused(capsys, tmp_path, command_args(command, path, good, tmp_path / "out.mesh"), *named)


def test_stl_non_finite_facets_are_the_ones_using_the_bad_corner(tmp_path):
    points, tets, surface = cube_mesh()
    points[5] = np.nan
    path = write_surface_file(tmp_path / "bad.stl", points, surface)
    with pytest.raises(lastresort.InputError) as info:
        read_surface(path)
    assert info.value.elements == [(int(f),) for f in np.flatnonzero((surface == 5).any(axis=1))]


@pytest.mark.parametrize("suffix", TET_FORMATS)
def test_non_finite_coordinates_in_a_tet_mesh_file(tmp_path, capsys, suffix):
    points, tets, surface = cube_mesh()
    surface_path = write_surface_file(tmp_path / "surface.ply", points, surface)
    bad_points = points.copy()
    bad_points[3] = [np.nan, 0.0, np.inf]
    mesh_path = write_tet_file(tmp_path / f"bad{suffix}", bad_points, tets)
    for command in COMMANDS:
        refused(capsys, tmp_path, command_args(command, surface_path, mesh_path, tmp_path / "out.mesh"),
                "non-finite", "offending vertices: [3]")


@pytest.mark.parametrize("scale", [1e30, 1e-30])
def test_huge_and_tiny_coordinates_work_and_are_kept_exactly(tmp_path, capsys, samples, scale):
    points, surface = read_surface(samples / "folded_sphere_small.ply")
    scaled = points * scale
    surface_path = write_surface_file(tmp_path / "scaled.obj", scaled, surface)
    assert np.array_equal(read_surface(surface_path)[0], scaled)  # the file holds exactly these
    raw, out, better = tmp_path / "raw.mesh", tmp_path / "out.vtu", tmp_path / "better.mesh"
    assert run(capsys, "tetrahedralize", surface_path, "-o", raw)[0] == 0
    assert run(capsys, "check", surface_path, raw)[0] == 1  # faces missing before recovery
    status, stdout, _ = run(capsys, "recover", surface_path, raw, "-o", out)
    assert status == 0 and "valid=True" in stdout
    assert run(capsys, "improve", out, "--surface", surface_path, "-o", better)[0] == 0
    for path in (raw, out, better):
        mesh = meshio.read(path)
        assert np.array_equal(mesh.points, scaled)  # the core rescales by powers of two only
    tets = meshio.read(better).cells_dict["tetra"]
    assert lastresort.validate(scaled, tets, surface).valid
    assert run(capsys, "check", surface_path, better)[0] == 0


def test_coordinate_span_beyond_2_200_is_refused_naming_the_extreme_points(tmp_path, capsys):
    points, tets, surface = cube_mesh()
    points[7] = [1e40, 1e40, 1e40]
    points[1] = [1e-40, 0.0, 0.0]
    surface_path, mesh_path = cube_files(tmp_path, ".off", ".vtu", points=points)
    named = ("2^200", "offending vertices: [1], [7]")
    refused(capsys, tmp_path, ["tetrahedralize", surface_path, "-o", tmp_path / "out.mesh"], *named)
    for command in COMMANDS:
        refused(capsys, tmp_path, command_args(command, surface_path, mesh_path, tmp_path / "o.mesh"),
                *named)


def test_duplicate_surface_points_are_merged_and_recovered(tmp_path, capsys):
    points, tets, surface = cube_mesh()
    # Vertex 8 repeats vertex 0; half the triangles at vertex 0 use the copy.
    points = np.concatenate([points, points[:1]])
    at_zero = np.flatnonzero((surface == 0).any(axis=1))
    for f in at_zero[::2]:
        surface[f][surface[f] == 0] = 8
    surface_path = write_surface_file(tmp_path / "dup.ply", points, surface)
    raw, out = tmp_path / "raw.mesh", tmp_path / "out.mesh"
    status, stdout, _ = run(capsys, "tetrahedralize", surface_path, "-o", raw)
    assert status == 0 and stdout.startswith("8 points")
    assert np.array_equal(meshio.read(raw).points, points[:8])
    assert run(capsys, "recover", surface_path, raw, "-o", out)[0] == 0
    merged = np.where(surface == 8, 0, surface)
    assert lastresort.validate(points[:8], meshio.read(out).cells_dict["tetra"], merged).valid


# --- indices and empty inputs ---------------------------------------------------------------

@pytest.mark.parametrize("suffix", (".mesh", ".vtu", ".vtk", ".node"))
def test_tet_index_out_of_range_in_a_file_is_named(tmp_path, capsys, suffix):
    points, tets, surface = cube_mesh()
    tets[4, 2] = 99
    surface_path, mesh_path = cube_files(tmp_path, ".ply", suffix, tets=tets)
    for command in COMMANDS:
        refused(capsys, tmp_path, command_args(command, surface_path, mesh_path, tmp_path / "o.mesh"),
                "out of range", "offending tets: [4]")


def test_negative_and_non_integer_tet_indices_in_a_medit_file(tmp_path, capsys):
    surface_path, mesh_path = cube_files(tmp_path, ".ply", ".mesh")
    text = mesh_path.read_text().splitlines()
    first_tet = text.index("Tetrahedra") + 2
    for row, bad in (("0 2 4 8 1", "offending tets: [0]"), ("1 2.5 4 8 1", "cannot read")):
        lines = list(text)
        lines[first_tet] = row
        mesh_path.write_text("\n".join(lines) + "\n")
        refused(capsys, tmp_path, ["check", surface_path, mesh_path], bad)


@pytest.mark.parametrize("suffix", SURFACE_FORMATS + TET_FORMATS)
def test_empty_files(tmp_path, capsys, suffix):
    empty = tmp_path / f"empty{suffix}"
    empty.write_bytes(b"")
    if suffix in SURFACE_FORMATS:
        err = refused(capsys, tmp_path, ["tetrahedralize", empty, "-o", tmp_path / "o.mesh"],
                      empty.name)
        assert "cannot read the surface" in err or "truncated or corrupt" in err
    else:
        points, tets, surface = cube_mesh()
        surface_path = write_surface_file(tmp_path / "surface.ply", points, surface)
        if suffix == ".node":  # meshio would loop forever on an empty TetGen pair
            (tmp_path / "empty.ele").write_bytes(b"")
        for command in COMMANDS:
            refused(capsys, tmp_path, command_args(command, surface_path, empty, tmp_path / "o.mesh"),
                    str(empty.name))


def test_tet_mesh_without_tets(tmp_path, capsys):
    points, tets, surface = cube_mesh()
    surface_path, mesh_path = cube_files(tmp_path, ".ply", ".vtu", tets=np.empty((0, 4), int))
    refused(capsys, tmp_path, ["recover", surface_path, mesh_path, "-o", tmp_path / "o.mesh"],
            "cannot read the tet mesh")


def test_surface_of_points_only(tmp_path, capsys):
    path = tmp_path / "cloud.ply"
    write_surface_file(path, cube_mesh()[0], np.empty((0, 3), int))
    refused(capsys, tmp_path, ["tetrahedralize", path, "-o", tmp_path / "o.mesh"], "no triangles")


# --- surfaces -------------------------------------------------------------------------------

def zero_area_cube():
    """A closed, consistently oriented cube whose triangle (a, b, c) is split at the midpoint
    m of its edge ab, the gap closed by the zero-area triangle (a, b, m) (the last one)."""
    points, tets, surface = cube_mesh()
    f = 0
    a, b, c = surface[f]
    m = len(points)
    points = np.concatenate([points, [(points[a] + points[b]) / 2]])
    surface = np.concatenate([np.delete(surface, f, axis=0), [[a, m, c], [m, b, c], [a, b, m]]])
    return points, surface


def test_zero_area_triangle_is_named(tmp_path, capsys):
    points, surface = zero_area_cube()
    last = len(surface) - 1
    assert lastresort.check_surface(points, surface).degenerate_triangles.tolist() == [last]
    surface_path = write_surface_file(tmp_path / "needle.obj", points, surface)
    raw = tmp_path / "raw.mesh"
    assert run(capsys, "tetrahedralize", surface_path, "-o", raw)[0] == 0  # only points are used
    check_lists_and_recover_refuses(
        capsys, tmp_path, surface_path, raw, f"1 degenerate triangles: {last}",
        "degenerate triangles", f"offending faces: [{last}]")


@pytest.mark.parametrize("suffix", (".ply", ".obj", ".off"))
def test_triangle_repeating_a_vertex_is_named_not_dropped(tmp_path, capsys, suffix):
    # MeshLab deletes such triangles on loading; the file's own triangle index is named.
    points, tets, surface = cube_mesh()
    surface = np.concatenate([surface[:5], [[2, 2, 6]], surface[5:]])
    surface_path, mesh_path = cube_files(tmp_path, suffix, ".vtu", surface=surface)
    refused(capsys, tmp_path, ["tetrahedralize", surface_path, "-o", tmp_path / "o.mesh"],
            "repeat a vertex", "offending faces: [5]")
    for command in COMMANDS:
        refused(capsys, tmp_path, command_args(command, surface_path, mesh_path, tmp_path / "o.mesh"),
                "offending faces: [5]")


def test_duplicate_triangle_is_named(tmp_path, capsys):
    points, tets, surface = cube_mesh()
    surface = np.concatenate([surface, surface[3:4, [1, 2, 0]]])
    surface_path, mesh_path = cube_files(tmp_path, ".off", ".mesh", surface=surface)
    check_lists_and_recover_refuses(
        capsys, tmp_path, surface_path, mesh_path, "1 duplicate triangles: 12",
        "duplicate triangles", "offending faces: [12]")


def test_open_surface_names_its_border_edges(tmp_path, capsys):
    points, tets, surface = cube_mesh()
    border = sorted(sorted(map(int, e)) for e in zip(surface[0], np.roll(surface[0], -1)))
    surface_path, mesh_path = cube_files(tmp_path, ".ply", ".vtu", surface=surface[1:])
    named = ", ".join(str(e) for e in border)
    check_lists_and_recover_refuses(
        capsys, tmp_path, surface_path, mesh_path, f"3 border edges: {named}",
        "open", f"offending edges: {named}")
    # improve keeps the given triangles as faces; the result cannot validate against an open
    # surface: exit 1, the output written, and the reason named.
    status, _, err = run(capsys, "improve", mesh_path, "--surface", surface_path,
                         "-o", tmp_path / "o.mesh")
    assert status == 1 and "does not validate" in err and "(%d,%d,%d)" % tuple(surface[0]) in err


def test_non_manifold_edge_fin_is_refused_naming_its_free_edges(tmp_path, capsys):
    # A fin triangle on a cube edge puts that edge in three triangles; with interfaces
    # allowed such an edge is legal, but the fin's two other edges are border edges.
    points, tets, surface = cube_mesh()
    a, b = surface[0][:2]
    fin_tip = len(points)
    points = np.concatenate([points, [[0.5, 0.5, -1.0]]])
    surface = np.concatenate([surface, [[a, b, fin_tip]]])
    surface_path = write_surface_file(tmp_path / "fin.ply", points, surface)
    raw = tmp_path / "raw.mesh"
    assert run(capsys, "tetrahedralize", surface_path, "-o", raw)[0] == 0
    edges = sorted([sorted([int(a), fin_tip]), sorted([int(b), fin_tip])])
    refused(capsys, tmp_path, ["recover", surface_path, raw, "-o", tmp_path / "o.mesh"],
            "open", "offending edges: " + ", ".join(str(e) for e in edges))


def test_inconsistent_orientation_is_reported_not_fixed(tmp_path, capsys):
    # Reported (exit 3, the edges where neighbours disagree named), never silently flipped.
    points, tets, surface = cube_mesh()
    flipped = surface.copy()
    flipped[4] = flipped[4][::-1]
    edges = sorted(sorted(map(int, e)) for e in zip(flipped[4], np.roll(flipped[4], -1)))
    surface_path, mesh_path = cube_files(tmp_path, ".obj", ".vtk", surface=flipped)
    named = ", ".join(str(e) for e in edges)
    check_lists_and_recover_refuses(
        capsys, tmp_path, surface_path, mesh_path, f"3 misoriented edges: {named}",
        "not consistently oriented", f"offending edges: {named}")


def test_inward_oriented_surface_is_fixed_or_refused(tmp_path, capsys):
    points, tets, surface = cube_mesh()
    surface_path, mesh_path = cube_files(tmp_path, ".ply", ".vtu", surface=surface[:, ::-1])
    status, _, err = run(capsys, "recover", surface_path, mesh_path, "-o", tmp_path / "o.mesh",
                         "--report", tmp_path / "r.json")
    if status == 3:
        assert "orient" in err
    else:
        report = json.loads((tmp_path / "r.json").read_text())
        assert status == 0 and report["recovered_faces"] >= 0 and report["valid"]


def test_self_intersecting_surface_is_partly_recovered_and_the_crossings_listed(
        tmp_path, capsys, pymeshlab_samples):
    surface_path = pymeshlab_samples / "cow.obj"
    raw, out, report_path = tmp_path / "raw.mesh", tmp_path / "out.mesh", tmp_path / "r.json"
    assert run(capsys, "tetrahedralize", str(surface_path), "-o", raw)[0] == 0
    status, stdout, _ = run(capsys, "recover", surface_path, raw, "-o", out, "--report", report_path)
    assert status == 1  # partial: the output is written, the report says what is left
    report = json.loads(report_path.read_text())
    assert report["missing_faces_after"] == len(report["unrecovered"]) > 0 and not report["valid"]
    points, surface = read_surface(surface_path)
    mesh = meshio.read(out)
    merged = lastresort.io.match_vertices(points, mesh.points)[surface]
    crossing = set(np.unique(lastresort.check_surface(mesh.points, merged).intersecting_pairs).tolist())
    named = {u["index"] for u in report["unrecovered"]}
    assert named <= crossing
    assert {u["index"] for u in report["unrecovered"] if u["reason"] == "intersecting_input"}
    assert set(lastresort.missing_faces(mesh.cells_dict["tetra"], merged).tolist()) == named
    for u in report["unrecovered"][:3]:
        assert f"unrecovered face {u['index']} {u['face']}" in stdout


def orient_outward(points, triangles):
    """Each triangle of a convex shell turned to face away from the shell's vertex centroid."""
    centre = points[np.unique(triangles)].mean(axis=0)
    out = []
    for t in triangles:
        a, b, c = points[t]
        out.append(list(t) if np.dot(np.cross(b - a, c - a), a - centre) > 0 else list(t[::-1]))
    return out


TET_SHELL = [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]


@pytest.mark.parametrize("touching", ["edge", "vertex"])
def test_touching_surfaces_are_recovered(tmp_path, capsys, touching):
    first = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    if touching == "edge":  # a second tetrahedron sharing the edge (0, 1)
        extra = np.array([[0.5, -1, -0.2], [0.5, -0.5, -1.0]])
        second = [0, 1, 4, 5]
    else:  # a mirrored tetrahedron sharing vertex 0
        extra = -first[1:]
        second = [0, 4, 5, 6]
    points = np.concatenate([first, extra])
    surface = np.array(orient_outward(points, np.array(TET_SHELL))
                       + orient_outward(points, np.array(second)[TET_SHELL]))
    surface_path = write_surface_file(tmp_path / "touch.off", points, surface)
    raw, out = tmp_path / "raw.mesh", tmp_path / "out.mesh"
    assert run(capsys, "tetrahedralize", surface_path, "-o", raw)[0] == 0
    status, stdout, _ = run(capsys, "recover", surface_path, raw, "-o", out)
    assert status == 0 and "valid=True" in stdout
    assert lastresort.validate(points, meshio.read(out).cells_dict["tetra"], surface).valid
    assert run(capsys, "check", surface_path, out)[0] == 0


def test_surface_vertex_missing_from_the_tet_points_is_named(tmp_path, capsys):
    points, tets, surface = cube_mesh()
    moved = points.copy()
    moved[3, 2] = 1e-9
    surface_path = write_surface_file(tmp_path / "surface.ply", moved, surface)
    mesh_path = write_tet_file(tmp_path / "mesh.vtu", points, tets)
    for command in COMMANDS:
        refused(capsys, tmp_path, command_args(command, surface_path, mesh_path, tmp_path / "o.mesh"),
                "no tet mesh point", "offending vertices: [3]")


# --- tet meshes -----------------------------------------------------------------------------

def test_inverted_tet_is_named(tmp_path, capsys):
    points, tets, surface = cube_mesh()
    tets[2, [0, 1]] = tets[2, [1, 0]]
    surface_path, mesh_path = cube_files(tmp_path, ".ply", ".mesh", tets=tets)
    check_lists_and_recover_refuses(
        capsys, tmp_path, surface_path, mesh_path, "1 non positive tets: 2",
        "not positively oriented", "offending tets: [2]")
    # An inverted tet also makes its faces shared with one orientation: improve refuses it.
    refused(capsys, tmp_path, ["improve", mesh_path, "-o", tmp_path / "o.mesh"], "offending tets: ")


def test_zero_volume_tet_is_named(tmp_path, capsys):
    points, tets, surface = cube_mesh()
    points = np.concatenate([points, [[0.5, 0.0, 0.0]]])
    tets = np.concatenate([tets, [[0, 1, 8, 4]]])  # flat: 0, 1 and 8 are collinear
    surface_path, mesh_path = cube_files(tmp_path, ".ply", ".vtu", points=points, tets=tets)
    check_lists_and_recover_refuses(
        capsys, tmp_path, surface_path, mesh_path, "1 non positive tets: 6",
        "not positively oriented", "offending tets: [6]")


def test_improve_refuses_a_zero_volume_tet(tmp_path, capsys):
    points, tets, surface = cube_mesh()
    points = np.concatenate([points, [[0.5, 0.0, 0.0]]])
    tets = np.concatenate([tets, [[0, 1, 8, 4]]])
    _, mesh_path = cube_files(tmp_path, ".ply", ".vtu", points=points, tets=tets)
    refused(capsys, tmp_path, ["improve", mesh_path, "-o", tmp_path / "o.mesh"], "offending tets: [6]")


def test_face_in_three_tets_is_named(tmp_path, capsys):
    points, tets, surface = cube_mesh()
    tets = np.concatenate([tets, tets[:1]])
    surface_path, mesh_path = cube_files(tmp_path, ".ply", ".msh", tets=tets)
    status, stdout, _ = run(capsys, "check", surface_path, mesh_path)
    assert status == 1 and "overshared faces" in stdout
    for command in ("recover", "improve"):
        refused(capsys, tmp_path, command_args(command, surface_path, mesh_path, tmp_path / "o.mesh"),
                "more than two tets", "offending tets: [0]", "[6]")


def overlapping_cube():
    """The six-tet cube plus a tet (0, 1, 2, centre) lying over tets 0, 1 and 5."""
    points, tets, surface = cube_mesh()
    points = np.concatenate([points, [[0.5, 0.5, 0.5]]])
    extra = [0, 1, 2, 8]
    a, b, c, d = points[extra]
    assert np.linalg.det([b - a, c - a, d - a]) > 0
    return points, np.concatenate([tets, [extra]]), surface


def test_overlapping_tets_are_named_by_check(tmp_path, capsys):
    points, tets, surface = overlapping_cube()
    surface_path, mesh_path = cube_files(tmp_path, ".ply", ".vtu", points=points, tets=tets)
    report_path = tmp_path / "r.json"
    status, stdout, _ = run(capsys, "check", surface_path, mesh_path, "--report", report_path)
    assert status == 1 and "overlapping tets: " in stdout
    overlapping = json.loads(report_path.read_text())["mesh_problems"]["overlapping_tets"]
    assert 6 in overlapping


def test_a_mesh_folding_over_itself_is_named_by_check(tmp_path, capsys):
    from test_bad_input import self_folding_fan

    points, tets = self_folding_fan()
    faces, _ = lastresort.boundary_faces(tets)
    surface_path = write_surface_file(tmp_path / "boundary.ply", points, faces)
    mesh_path = write_tet_file(tmp_path / "fan.vtu", points, tets)
    report_path = tmp_path / "r.json"
    status, stdout, _ = run(capsys, "check", surface_path, mesh_path, "--report", report_path)
    assert status == 1 and "overlapping tets: " in stdout
    problems = json.loads(report_path.read_text())["mesh_problems"]
    # The validator names the tets of the boundary faces that cross (fan tets 10
    # and 2, listed as 5 and 8); the CLI says the same.
    named = lastresort.validate(points, tets).overlapping_tets.tolist()
    assert named == [5, 8] and problems["overlapping_tets"] == named


@pytest.mark.parametrize("command", ["recover", "improve"])
def test_overlapping_tets_are_refused(tmp_path, capsys, command):
    points, tets, surface = overlapping_cube()
    surface_path, mesh_path = cube_files(tmp_path, ".ply", ".vtu", points=points, tets=tets)
    refused(capsys, tmp_path, command_args(command, surface_path, mesh_path, tmp_path / "o.mesh"),
            "offending tets: ", "[6]")


# --- corrupt and truncated files ------------------------------------------------------------

@pytest.mark.parametrize("suffix", TET_FORMATS)
@pytest.mark.parametrize("fraction", [0.05, 0.3, 0.6, 0.85])
def test_truncated_tet_mesh_files(tmp_path, capsys, suffix, fraction):
    points, tets, surface = cube_mesh()
    surface_path = write_surface_file(tmp_path / "surface.ply", points, surface)
    whole = write_tet_file(tmp_path / f"whole{suffix}", points, tets)
    parts = [whole] + ([whole.with_suffix(".ele")] if suffix == ".node" else [])
    for part in parts:  # truncate each file of the TetGen pair in turn
        for p in parts:
            data = p.read_bytes()
            cut = int(len(data) * fraction) if p == part else len(data)
            (tmp_path / f"cut{p.suffix}").write_bytes(data[:cut])
        refused(capsys, tmp_path, ["check", surface_path, tmp_path / f"cut{suffix}"], "cut")
        refused(capsys, tmp_path, ["recover", surface_path, tmp_path / f"cut{suffix}",
                                   "-o", tmp_path / "o.mesh"], "cut")


@pytest.mark.parametrize("suffix,content", [
    (".mesh", b"MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 1\n1 0 0 1\nbad"),
    (".vtu", b"<?xml version='1.0'?><VTKFile type='UnstructuredGrid'><Unstructured"),
    (".vtk", b"# vtk DataFile Version 5.1\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0"),
    (".msh", b"$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\ngarbage\n"),
    (".node", b"4 3 0 0\n0 0 0 0\n1 1 0 x\n"),
    (".mesh", bytes(range(256)) * 4),
    (".vtu", bytes(range(256)) * 4),
])
def test_corrupt_tet_mesh_files(tmp_path, capsys, suffix, content):
    points, tets, surface = cube_mesh()
    surface_path = write_surface_file(tmp_path / "surface.ply", points, surface)
    bad = tmp_path / f"bad{suffix}"
    bad.write_bytes(content)
    if suffix == ".node":
        write_tet_file(tmp_path / "whole.node", points, tets)
        (tmp_path / "bad.ele").write_bytes((tmp_path / "whole.ele").read_bytes())
    refused(capsys, tmp_path, ["check", surface_path, bad], "cannot read the tet mesh", bad.name)


@pytest.mark.parametrize("suffix", SURFACE_FORMATS)
@pytest.mark.parametrize("fraction", [0.02, 0.4, 0.8])
def test_truncated_surface_files(tmp_path, capsys, suffix, fraction):
    points, tets, surface = cube_mesh()
    whole = write_surface_file(tmp_path / f"whole{suffix}", points, surface)
    data = whole.read_bytes()
    cut = tmp_path / f"cut{suffix}"
    cut.write_bytes(data[:int(len(data) * fraction)])
    # A cut file either fails to parse or loses triangles, which leaves the surface open:
    # never a silent success.
    raw = tmp_path / "raw.mesh"
    before = files_of(tmp_path)
    status, _, err = run(capsys, "tetrahedralize", cut, "-o", raw)
    if status == 0:  # the points read still tetrahedralize; the surface must then be refused
        raw.unlink()
        write_tet_file(raw, points, tets)
        before = files_of(tmp_path)
        status, _, err = run(capsys, "recover", cut, raw, "-o", tmp_path / "o.mesh")
    assert status == 3 and ("cut" in err or "offending edges" in err), err
    assert files_of(tmp_path) == before


@pytest.mark.parametrize("suffix", SURFACE_FORMATS)
@pytest.mark.parametrize("fraction", [0.3, 0.6, 0.9])
def test_truncated_surface_files_as_meshlab_writes_them(tmp_path, capsys, suffix, fraction):
    # pymeshlab's own output: binary PLY and STL, OBJ and OFF with normals and colours.
    points, tets, surface = cube_mesh()
    whole = tmp_path / f"whole{suffix}"
    lastresort.io.write_surface(whole, points, surface)
    data = whole.read_bytes()
    cut = tmp_path / f"cut{suffix}"
    cut.write_bytes(data[:int(len(data) * fraction)])
    raw = write_tet_file(tmp_path / "raw.vtu", points, tets)
    before = files_of(tmp_path)
    status, _, err = run(capsys, "recover", cut, raw, "-o", tmp_path / "o.mesh")
    assert status == 3 and ("cut" in err or "offending edges" in err), err
    assert files_of(tmp_path) == before


def test_binary_stl_short_of_its_last_bytes(tmp_path, capsys):
    # MeshLab loads it, making up the last corner: the facet count in the header says no.
    points, tets, surface = cube_mesh()
    whole = tmp_path / "whole.stl"
    lastresort.io.write_surface(whole, points, surface)
    cut = tmp_path / "cut.stl"
    cut.write_bytes(whole.read_bytes()[:-7])
    refused(capsys, tmp_path, ["tetrahedralize", cut, "-o", tmp_path / "o.mesh"],
            "truncated or corrupt binary STL", "12 facets")


@pytest.mark.parametrize("name,content,needle", [
    ("two.txt", "0.5 0.5\n0.2 0.2\n", "need 3 coordinates"),
    ("nan.xyz", "0.5 0.5 0.5\n0.5 nan 0.5\n", "offending vertices: [1]"),
    ("words.txt", "a b c\n", "cannot read points"),
    ("bad.vtu", "garbage", "cannot read the points"),
    ("missing.pts", None, "no such file"),
])
def test_bad_interior_points_files(tmp_path, capsys, name, content, needle):
    surface_path, _ = cube_files(tmp_path)
    if content is not None:
        (tmp_path / name).write_text(content)
    refused(capsys, tmp_path, ["tetrahedralize", surface_path, "-o", tmp_path / "o.mesh",
                               "--interior-points", tmp_path / name], needle)


def test_interior_points_files_that_work(tmp_path, capsys):
    surface_path, _ = cube_files(tmp_path)
    (tmp_path / "none.txt").write_text("")
    (tmp_path / "one.csv").write_text("0.5,0.25,0.5,7\n")  # extra columns are ignored
    status, stdout, _ = run(capsys, "tetrahedralize", surface_path, "-o", tmp_path / "a.mesh",
                            "--interior-points", tmp_path / "none.txt")
    assert status == 0 and "(0 interior)" in stdout
    status, stdout, _ = run(capsys, "tetrahedralize", surface_path, "-o", tmp_path / "b.mesh",
                            "--interior-points", tmp_path / "one.csv")
    assert status == 0 and "(1 interior)" in stdout
    assert meshio.read(tmp_path / "b.mesh").points[-1].tolist() == [0.5, 0.25, 0.5]


@pytest.mark.parametrize("suffix", SURFACE_FORMATS)
def test_corrupt_surface_files(tmp_path, capsys, suffix):
    bad = tmp_path / f"bad{suffix}"
    bad.write_bytes(b"\x00garbage\xff" * 7)
    err = refused(capsys, tmp_path, ["tetrahedralize", bad, "-o", tmp_path / "o.mesh"], bad.name)
    assert "cannot read the surface" in err or "truncated or corrupt" in err


_CUBE_OBJ = "".join(f"v {x} {y} {z}\n" for z in (0, 1) for y in (0, 1) for x in (0, 1))
_CUBE_OFF_HEAD = "OFF\n8 12 0\n" + _CUBE_OBJ.replace("v ", "")
_CUBE_OFF_FACES = "".join(f"3 {a} {b} {c}\n" for a, b, c in cube_mesh()[2][1:])

_CUBE_PLY = ("ply\nformat ascii 1.0\nelement vertex 8\nproperty double x\nproperty double y\n"
             "property double z\nelement face 12\nproperty list uchar int vertex_indices\n"
             "end_header\n" + _CUBE_OBJ.replace("v ", "")
             + "".join(f"3 {a} {b} {c}\n" for a, b, c in cube_mesh()[2]))

def _binary_ply(faces, order="<") -> bytes:
    """The cube's vertices and the given faces (lists of any length) as binary PLY."""
    endian = "little" if order == "<" else "big"
    head = (f"ply\nformat binary_{endian}_endian 1.0\nelement vertex 8\nproperty double x\n"
            f"property double y\nproperty double z\nelement face {len(faces)}\n"
            f"property list uchar int vertex_indices\nend_header\n").encode()
    rows = b"".join(bytes([len(f)]) + np.asarray(f, order + "i4").tobytes() for f in faces)
    return head + cube_mesh()[0].astype(order + "f8").tobytes() + rows


_CUBE_FACES = [list(map(int, f)) for f in cube_mesh()[2]]

# Files on which MeshLab's importers (C++, in this process) crash, abort, hang or misread:
# each must be refused before MeshLab sees it, with the reason (and the face) named.
MESHLAB_TRAPS = {
    "ply_header_cut.ply": ("ply\nformat ascii 1.0\nelement vert", "no complete PLY header"),
    "ply_no_count.ply": ("ply\nformat ascii 1.0\nelement vertex\nproperty float x\n"
                         "end_header\n", "PLY header line 'element vertex'"),
    "ply_huge_count.ply": ("ply\nformat ascii 1.0\nelement vertex 300000000\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\n0 0 0\n",
                           "needing at least"),
    "ply_bad_row.ply": (_CUBE_PLY.replace("0 1 0\n", "0 1..0 0\n", 1),
                        "body row 3 does not match its vertex properties"),
    "ply_row_cut.ply": (_CUBE_PLY.replace("1 1 1\n", "1 1\n"), "body row 8 does not match"),
    "ply_faces_renamed.ply": (_CUBE_PLY.replace("vertex_indices", "ertex_indices"),
                              "PLY faces without a vertex_indices list"),
    "ply_binary_index_out.ply": (_binary_ply(_CUBE_FACES[:-1] + [[0, 1, 99]]), "faces 11"),
    "ply_binary_polygon_out.ply": (_binary_ply(_CUBE_FACES[:-1] + [[0, 1, 5, 99]]), "faces 11"),
    "ply_binary_list_count.ply": (_binary_ply(_CUBE_FACES).replace(b"\x03\x00\x00\x00\x00",
                                                                   b"\xc8\x00\x00\x00\x00", 1),
                                  "a list of 200"),
    "ply_binary_edge.ply": (_binary_ply(_CUBE_FACES[:-1] + [[0, 1]]), "face 11 has 2 vertices"),
    "off_huge_count.off": ("OFF\n300000000 1 0\n0 0 0\n", "the header counts 300000000"),
    "off_index_out.off": (_CUBE_OFF_HEAD + "3 0 1 99\n" + _CUBE_OFF_FACES, "faces 0"),
    "off_polygon_out.off": (_CUBE_OFF_HEAD + "4 0 1 3 99\n" + _CUBE_OFF_FACES, "faces 0"),
    "off_face_split.off": (_CUBE_OFF_HEAD + "3 0 1\n2\n" + _CUBE_OFF_FACES, "face line 11"),
    "off_colour_index.off": (_CUBE_OFF_HEAD + "3 0 2 1 2147483647\n" + _CUBE_OFF_FACES,
                             "a colour of 1 numbers"),
    "off_inline_comment.off": (_CUBE_OFF_HEAD.replace("0 0 0\n", "0 0 0 # origin\n", 1)
                               + "3 0 2 1\n" + _CUBE_OFF_FACES, "line 3 is not numbers"),
    "obj_index_out.obj": (_CUBE_OBJ + "f 1 3 300000000\n", "faces 0"),
    "obj_index_zero.obj": (_CUBE_OBJ + "f 0 1 2\n", "faces 0"),
    "obj_word.obj": (_CUBE_OBJ + "f 1 x 3\n", "line 9 is not numbers"),
    "obj_texture_out.obj": (_CUBE_OBJ + "vt 0 0\nf 1/1 3/1 2/7\n", "faces 0"),
    "stl_huge_count.stl": (b"x" * 80 + (300000000).to_bytes(4, "little") + bytes(100),
                           "counts 300000000 facets"),
}


def test_files_that_trap_meshlab_are_refused_before_it_reads_them(tmp_path):
    """Run in a child process: should a check be lost, a crash fails this test, not the run."""
    for name, (content, _) in MESHLAB_TRAPS.items():
        path = tmp_path / name
        path.write_bytes(content if isinstance(content, bytes) else content.encode())
    script = (
        "import json, sys\n"
        "from lastresort.io import read_surface\n"
        "import lastresort\n"
        "out = {}\n"
        "for path in sys.argv[1:]:\n"
        "    try:\n"
        "        read_surface(path)\n"
        "        out[path] = None\n"
        "    except lastresort.LastResortError as exc:\n"
        "        out[path] = [type(exc).__name__, str(exc), exc.elements]\n"
        "print(json.dumps(out))\n")
    paths = [str(tmp_path / name) for name in MESHLAB_TRAPS]
    done = subprocess.run([sys.executable, "-c", script, *paths], capture_output=True, text=True,
                          timeout=300, env=dict(os.environ))
    assert done.returncode == 0, done.stderr[-2000:]
    results = json.loads(done.stdout)
    for name, (_, needle) in MESHLAB_TRAPS.items():
        outcome = results[str(tmp_path / name)]
        assert outcome is not None, f"{name} was read"
        kind, message, elements = outcome
        assert needle in message and name in message, (name, message)
        if needle == "faces 0":
            assert kind == "InputError" and elements == [[0]]


def test_valid_files_pass_the_meshlab_checks(tmp_path, pymeshlab_samples, samples):
    # Every sample pymeshlab bundles, and what pymeshlab writes (binary PLY and STL, OBJ with
    # normals, OFF with colours and normals), still loads.
    for path in sorted(pymeshlab_samples.iterdir()):
        if path.suffix.lower() in SURFACE_FORMATS:
            points, triangles = read_surface(path)
            assert len(triangles) > 0
    points, triangles = read_surface(samples / "folded_sphere_small.ply")
    for suffix in SURFACE_FORMATS:
        lastresort.io.write_surface(tmp_path / f"out{suffix}", points, triangles)
        again, again_triangles = read_surface(tmp_path / f"out{suffix}")
        assert len(again) == len(points) and len(again_triangles) == len(triangles)
    # Comment lines, CR LF line ends, polygons with valid indices.
    text = ("# a cube\r\n" + _CUBE_OFF_HEAD.replace("8 12 0", "8 11 0").replace("\n", "\r\n")
            + "4 0 2 3 1\r\n" + _CUBE_OFF_FACES[8:].replace("\n", "\r\n"))
    quad = tmp_path / "quad.off"
    quad.write_text(text)
    assert len(read_surface(quad)[1]) == 12
    # The untouched files the traps above are made from.
    (tmp_path / "cube.ply").write_text(_CUBE_PLY)
    (tmp_path / "cube.off").write_text(_CUBE_OFF_HEAD + "3 0 2 1\n" + _CUBE_OFF_FACES)
    # Binary PLY in both byte orders, with a quad among the triangles (triangulated by MeshLab).
    (tmp_path / "big_endian.ply").write_bytes(_binary_ply(_CUBE_FACES, ">"))
    (tmp_path / "quad.ply").write_bytes(_binary_ply([[0, 2, 3, 1]] + _CUBE_FACES[2:]))
    assert np.array_equal(read_surface(tmp_path / "big_endian.ply")[1], _CUBE_FACES)
    assert len(read_surface(tmp_path / "quad.ply")[1]) == 12
    surface = cube_mesh()[2]
    assert np.array_equal(read_surface(tmp_path / "cube.ply")[1], surface)
    assert np.array_equal(read_surface(tmp_path / "cube.off")[1], [[0, 2, 1], *surface[1:]])


def test_binary_ply_with_a_nan_vertex(tmp_path, capsys):
    points, tets, surface = cube_mesh()
    points[2, 0] = np.nan
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty double x\n"
              "property double y\nproperty double z\nelement face 12\n"
              "property list uchar int vertex_indices\nend_header\n").encode()
    faces = b"".join(b"\x03" + np.asarray(t, "<i4").tobytes() for t in surface)
    path = tmp_path / "bin.ply"
    path.write_bytes(header + points.astype("<f8").tobytes() + faces)
    refused(capsys, tmp_path, ["tetrahedralize", path, "-o", tmp_path / "o.mesh"],
            "offending vertices: [2]")


# --- outputs ---------------------------------------------------------------------------------

@pytest.mark.parametrize("command", ["tetrahedralize", "recover", "improve"])
@pytest.mark.parametrize("where", ["folder", "under_a_file", "unsupported"])
def test_unwritable_or_unsupported_outputs(tmp_path, capsys, command, where):
    surface_path, mesh_path = cube_files(tmp_path)
    if where == "folder":  # an existing folder where the output file should go
        (tmp_path / "taken.mesh").mkdir()
        out, needle = tmp_path / "taken.mesh", "cannot write"
    elif where == "under_a_file":
        out, needle = surface_path / "out.mesh", "cannot write"
    else:
        out, needle = tmp_path / "out.xyz", "unsupported tet mesh format"
    args = {"tetrahedralize": ["tetrahedralize", surface_path, "-o", out],
            "recover": ["recover", surface_path, mesh_path, "-o", out],
            "improve": ["improve", mesh_path, "-o", out]}[command]
    refused(capsys, tmp_path, args, needle, str(out))
    if where == "folder":
        assert list((tmp_path / "taken.mesh").iterdir()) == []


@pytest.mark.parametrize("command", ["check", "recover", "improve"])
def test_an_unwritable_report_is_refused_before_anything_is_written(tmp_path, capsys, command):
    surface_path, mesh_path = cube_files(tmp_path)
    (tmp_path / "taken.json").mkdir()
    args = command_args(command, surface_path, mesh_path, tmp_path / "out.mesh")
    if command == "check":
        args += ["--report", tmp_path / "taken.json"]
    else:
        args[args.index("--report") + 1] = tmp_path / "taken.json"
    refused(capsys, tmp_path, args, "taken.json: cannot write")
    assert not (tmp_path / "out.mesh").exists()


def test_outputs_get_a_plain_file_mode(tmp_path, capsys):
    surface_path, mesh_path = cube_files(tmp_path)
    for name in ("a.mesh", "a.vtu", "a.node"):
        assert run(capsys, "recover", surface_path, mesh_path, "-o", tmp_path / name)[0] == 0
    assert run(capsys, "check", surface_path, mesh_path, "--report", tmp_path / "r.json")[0] == 0
    mask = os.umask(0)
    os.umask(mask)
    for name in ("a.mesh", "a.vtu", "a.node", "a.ele", "r.json"):
        assert (tmp_path / name).stat().st_mode & 0o777 == 0o666 & ~mask, name


# --- degenerate lattices must work ----------------------------------------------------------

def lattice_surface(n):
    """The boundary of the n^3 integer grid as triangles (two per boundary square, outward),
    with every grid point (interior ones too) listed as a vertex."""
    index = {p: i for i, p in enumerate(np.ndindex(n, n, n))}
    points = np.array(list(index), float)
    triangles = []
    for axis in range(3):
        u, v = [k for k in range(3) if k != axis]
        for side in (0, n - 1):
            for i in range(n - 1):
                for j in range(n - 1):
                    quad = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = [0, 0, 0]
                        p[axis], p[u], p[v] = side, i + di, j + dj
                        quad.append(index[tuple(p)])
                    triangles += [[quad[0], quad[1], quad[2]], [quad[0], quad[2], quad[3]]]
    return points, np.array(orient_outward(points, np.array(triangles)))


def test_coplanar_lattice_surface_through_the_cli(tmp_path, capsys):
    points, surface = lattice_surface(4)
    surface_path = write_surface_file(tmp_path / "lattice.ply", points, surface)
    raw, out = tmp_path / "raw.vtu", tmp_path / "out.mesh"
    status, stdout, _ = run(capsys, "tetrahedralize", surface_path, "-o", raw)
    assert status == 0 and stdout.startswith(f"{len(points)} points")
    tets = meshio.read(raw).cells_dict["tetra"]
    assert lastresort.validate(points, tets).valid and len(np.unique(tets)) == len(points)
    assert run(capsys, "recover", surface_path, raw, "-o", out)[0] == 0
    assert lastresort.validate(points, meshio.read(out).cells_dict["tetra"], surface).valid


def test_cospherical_points_through_the_cli(tmp_path, capsys):
    # All integer points at distance 5 from the centre: cospherical, with coplanar subsets.
    sphere = np.array([p for p in np.ndindex(11, 11, 11) if sum((np.array(p) - 5) ** 2) == 25], float)
    hull = __import__("scipy.spatial", fromlist=["ConvexHull"]).ConvexHull(sphere)
    surface = np.array(orient_outward(sphere, hull.simplices))
    surface_path = write_surface_file(tmp_path / "sphere.off", sphere, surface)
    raw = tmp_path / "raw.mesh"
    assert run(capsys, "tetrahedralize", surface_path, "-o", raw)[0] == 0
    tets = meshio.read(raw).cells_dict["tetra"]
    assert lastresort.validate(sphere, tets).valid and len(np.unique(tets)) == len(sphere)


# --- the console script, as a separate process ----------------------------------------------

def console_script():
    script = Path(sys.executable).parent / "lastresort"
    assert script.is_file(), f"the console script is not installed beside {sys.executable}"
    return script


def test_console_script_exit_statuses(tmp_path, samples):
    points, tets, surface = cube_mesh()
    good_surface, good_mesh = cube_files(tmp_path)
    nan_points = points.copy()
    nan_points[5] = np.nan
    nan_surface = write_surface_file(tmp_path / "nan.obj", nan_points, surface)
    inputs = files_of(tmp_path)
    env = dict(os.environ)

    def call(*args):
        done = subprocess.run([str(console_script()), *map(str, args)], capture_output=True,
                              text=True, env=env, timeout=300)
        return done.returncode, done.stderr

    assert call("check", good_surface, good_mesh)[0] == 0
    status, err = call("tetrahedralize", nan_surface, "-o", tmp_path / "o.mesh")
    assert status == 3 and "offending vertices: [5]" in err
    status, err = call("recover", good_surface, tmp_path / "missing.vtu", "-o", tmp_path / "o.mesh")
    assert status == 3 and "no such file" in err
    assert call("recover", good_surface)[0] == 2  # usage: argparse's own status
    assert call()[0] == 2
    # Partial recovery: exit 1 with the output written.
    cow = Path(__import__("pymeshlab").__file__).parent / "tests" / "sample_meshes" / "cow.obj"
    assert call("tetrahedralize", cow, "-o", tmp_path / "cow.mesh")[0] == 0
    assert call("recover", cow, tmp_path / "cow.mesh", "-o", tmp_path / "cow_out.mesh")[0] == 1
    assert (tmp_path / "cow_out.mesh").is_file()
    now = files_of(tmp_path)
    assert {k: now[k] for k in inputs} == inputs


# --- determinism ----------------------------------------------------------------------------

def test_same_input_gives_byte_identical_files_in_every_output_format(tmp_path, capsys, samples):
    """tetrahedralize, check, recover --improve and improve twice each, into every format the
    CLI writes: the tet mesh files and the JSON reports (minus the timing) are byte-identical."""
    surface = samples / "folded_sphere_small.ply"

    def outputs(run_dir: Path) -> dict:
        run_dir.mkdir()
        raw = run_dir / "raw.mesh"
        assert run(capsys, "tetrahedralize", surface, "-o", raw, "--interior-points", "auto")[0] == 0
        assert run(capsys, "check", surface, raw, "--report", run_dir / "check.json")[0] == 1
        for suffix in TET_FORMATS:
            out = run_dir / f"recovered{suffix}"
            assert run(capsys, "recover", surface, raw, "-o", out, "--improve",
                       "--report", run_dir / f"recover{suffix}.json")[0] == 0
            assert run(capsys, "improve", out, "--surface", surface, "-o",
                       run_dir / f"improved{suffix}", "--report",
                       run_dir / f"improve{suffix}.json")[0] == 0
        found = {}
        for path in sorted(run_dir.iterdir()):
            data = path.read_bytes()
            if path.suffix == ".json":
                report = json.loads(data)
                assert report.pop("seconds", 0.0) >= 0.0
                assert report.get("improvement", {}).pop("seconds", 0.0) >= 0.0  # timings differ
                assert all(t >= 0.0 for t in report.pop("timings", {}).values())
                data = json.dumps(report).encode()
            found[path.name] = data
        return found

    # The same folder both times: the reports name their input and output paths.
    first = outputs(tmp_path / "run")
    __import__("shutil").rmtree(tmp_path / "run")
    second = outputs(tmp_path / "run")
    expected = ({"raw.mesh", "check.json"}
                | {f"{kind}{suffix}" for kind in ("recovered", "improved") for suffix in TET_FORMATS}
                | {"recovered.ele", "improved.ele"}
                | {f"{kind}{suffix}.json" for kind in ("recover", "improve") for suffix in TET_FORMATS})
    assert set(first) == expected
    for name in sorted(first):
        assert first[name] == second[name], name
    # Every format holds the same mesh.
    meshes = [lastresort.TetMesh.read(tmp_path / "run" / f"improved{s}") for s in TET_FORMATS]
    for mesh in meshes[1:]:
        assert np.array_equal(mesh.points, meshes[0].points)
        assert np.array_equal(mesh.tets, meshes[0].tets)
        assert np.array_equal(mesh.materials, meshes[0].materials)
