"""Boundary recovery end to end: every missing face recovered, no Steiner point, the exact
validator passes, materials right; on both paths, with and without interior points."""
import functools
import json

import meshio
import numpy as np
import pytest

import lastresort
from lastresort.cli import main
from lastresort.interior import auto_interior_points
from conftest import read_surface


def with_interior(points, surface, interior):
    if not interior:
        return points
    return np.concatenate([points, auto_interior_points(points, surface, seed=3)])


def scipy_delaunay(points):
    from scipy.spatial import Delaunay

    tets = Delaunay(points).simplices.astype(np.int64)
    negative = lastresort.tet_quality(points, tets) < 0
    tets[negative] = tets[negative][:, [0, 2, 1, 3]]
    return tets


def check_recovered(points, surface, tets, report):
    assert report["missing_faces_after"] == 0 and report["unrecovered"] == []
    assert report["steiner_points"] == 0 and report["valid"]
    validation = lastresort.validate(points, tets, surface)
    assert validation.valid, validation.summary
    assert len(lastresort.missing_faces(tets, surface)) == 0


@pytest.mark.parametrize("interior", [False, True])
@pytest.mark.parametrize("generator", ["lastresort", "scipy"])
def test_hull_path_on_folded_sphere(samples, interior, generator):
    points, surface = read_surface(samples / "folded_sphere_small.ply")
    points = with_interior(points, surface, interior)
    tets = lastresort.delaunay(points) if generator == "lastresort" else scipy_delaunay(points)
    assert len(lastresort.missing_faces(tets, surface)) > 50
    new_tets, materials, report = lastresort.recover_boundary(points, tets, surface)
    assert report["path"] == "hull"
    check_recovered(points, surface, new_tets, report)
    assert report["recovered_faces"] == report["missing_faces_before"]
    # Some faces came from flips, the rest from cavity searches.
    assert report["flips"] > 0 and report["cavities"] > 0


@pytest.mark.parametrize("interior", [False, True])
def test_carved_path_on_folded_sphere(samples, interior):
    points, surface = read_surface(samples / "folded_sphere_small.ply")
    points = with_interior(points, surface, interior)
    carved = lastresort.carve(points, lastresort.delaunay(points), surface)
    new_tets, materials, report = lastresort.recover_boundary(points, carved, surface)
    assert report["path"] == "carved"
    check_recovered(points, surface, new_tets, report)


def region_boundaries(tets, materials):
    """Per material: the set of sorted boundary triangles of its tets."""
    out = {}
    for m in np.unique(materials):
        faces, _ = lastresort.boundary_faces(tets[materials == m])
        out[int(m)] = {tuple(sorted(f)) for f in faces.tolist()}
    return out


@pytest.mark.parametrize("path", ["hull", "carved"])
def test_nested_shells_give_two_materials_bounded_by_their_shells(samples, path):
    points, surface = read_surface(samples / "nested_shells.ply")
    points = with_interior(points, surface, True)
    tets = lastresort.delaunay(points)
    if path == "carved":
        tets = lastresort.carve(points, tets, surface)
    new_tets, materials, report = lastresort.recover_boundary(points, tets, surface, path=path)
    check_recovered(points, surface, new_tets, report)
    outer = {tuple(sorted(f)) for f in surface[:1280].tolist()}  # the first shell: 1,280 triangles
    inner = {tuple(sorted(f)) for f in surface[1280:].tolist()}
    boundaries = sorted(region_boundaries(new_tets, materials).values(), key=len)
    assert len(boundaries) == 2
    assert boundaries[0] == inner and boundaries[1] == outer | inner


def test_twin_boxes_interface_is_kept_between_two_materials(samples):
    points, surface = read_surface(samples / "twin_boxes.ply")
    tets = lastresort.delaunay(points)
    new_tets, materials, report = lastresort.recover_boundary(points, tets, surface)
    check_recovered(points, surface, new_tets, report)
    assert len(np.unique(materials)) == 2
    validation = lastresort.validate(points, new_tets, surface, materials)
    assert validation.valid, validation.summary


def test_each_materials_own_surface_gives_the_same_mesh(samples, tmp_path):
    # The inner shell once more, inward: the outer material's own closed surface.
    points, surface = read_surface(samples / "nested_shells.ply")
    per_material = np.concatenate([surface, surface[1280:, ::-1]])
    points = with_interior(points, surface, True)
    tets = lastresort.delaunay(points)
    once = lastresort.recover_boundary(points, tets, surface)
    twice = lastresort.recover_boundary(points, tets, per_material)
    assert np.array_equal(once.tets, twice.tets) and np.array_equal(once.materials, twice.materials)
    assert twice.report["missing_faces_before"] == len(lastresort.missing_faces(tets, per_material))
    assert twice.report["missing_faces_after"] == 0 and twice.report["valid"]
    # The command line takes such a file as it is.
    surface_path, raw, out = tmp_path / "per_material.ply", tmp_path / "raw.mesh", tmp_path / "out.mesh"
    meshio.write(surface_path, meshio.Mesh(points[: surface.max() + 1], [("triangle", per_material)]))
    assert main(["mesh", str(surface_path), "-o", str(out), "--interior-points", "auto"]) == 0
    assert set(np.unique(meshio.read(out).cell_data["medit:ref"][0])) == {1, 2}
    # `check` takes the pairs as interfaces too: complete, not a surface problem.
    report_path = tmp_path / "check.json"
    assert main(["check", str(surface_path), str(out), "--report", str(report_path)]) == 0
    report = json.loads(report_path.read_text())
    assert report["surface_problems"] == {} and report["missing_faces"] == 0
    assert report["interface_twins"] == list(range(len(surface), len(per_material)))
    assert lastresort.check_surface(points, per_material).ok
    assert not lastresort.check_surface(points, per_material, allow_interfaces=False).ok


@pytest.mark.parametrize("name", ["bone.ply", "airplane.obj"])
def test_closed_pymeshlab_samples(pymeshlab_samples, name):
    points, surface = read_surface(pymeshlab_samples / name)
    tets = lastresort.delaunay(points)
    new_tets, materials, report = lastresort.recover_boundary(points, tets, surface)
    check_recovered(points, surface, new_tets, report)


def test_self_intersecting_cow_recovers_the_rest_and_names_the_crossings(pymeshlab_samples):
    points, surface = read_surface(pymeshlab_samples / "cow.obj")
    # cow.obj repeats one vertex position: merge it, as `lastresort tetrahedralize` does.
    unique, inverse = np.unique(points, axis=0, return_inverse=True)
    surface = inverse.reshape(-1)[surface]
    tets = lastresort.delaunay(unique)
    new_tets, materials, report = lastresort.recover_boundary(unique, tets, surface)
    crossing_faces = set(np.unique(lastresort.check_surface(unique, surface).intersecting_pairs).tolist())
    assert crossing_faces
    named = {u["index"] for u in report["unrecovered"] if u["reason"] == "intersecting_input"}
    assert named and named <= crossing_faces
    # What is still missing is exactly what the report names, and only crossing triangles are left.
    still_missing = set(lastresort.missing_faces(new_tets, surface).tolist())
    assert still_missing == {u["index"] for u in report["unrecovered"]}
    assert still_missing <= crossing_faces
    assert report["missing_faces_after"] == len(still_missing) and not report["valid"]


@pytest.mark.parametrize("name", ["folded_sphere.ply", "nested_shells.ply", "twin_boxes.ply", "cow.obj"])
def test_recover_delaunay_is_delaunay_then_recover_boundary(samples, pymeshlab_samples, name):
    path = pymeshlab_samples / name if name == "cow.obj" else samples / name
    points, surface = read_surface(path)
    unique, inverse = np.unique(points, axis=0, return_inverse=True)
    points, surface = unique, inverse.reshape(-1)[surface]
    two = lastresort.recover_boundary(points, lastresort.delaunay(points, seed=5), surface)
    one = lastresort.recover_delaunay(points, surface, seed=5)
    np.testing.assert_array_equal(one.tets, two.tets)
    np.testing.assert_array_equal(one.materials, two.materials)
    for key in ("missing_faces_before", "missing_faces_after", "valid", "unrecovered",
                "reversed_faces", "quality_before", "quality_after"):
        assert one.report[key] == two.report[key], key
    if name == "cow.obj":  # crossings found although faces already in the mesh are not paired
        assert one.report["unrecovered"]
    else:
        check_recovered(points, surface, one.tets, one.report)


def test_recovery_is_deterministic(samples):
    points, surface = read_surface(samples / "folded_sphere_small.ply")
    tets = lastresort.delaunay(points)
    a = lastresort.recover_boundary(points, tets, surface)
    b = lastresort.recover_boundary(points, tets, surface)
    assert np.array_equal(a.tets, b.tets) and np.array_equal(a.materials, b.materials)


def test_cli_recover_keeps_points_and_writes_materials_and_report(samples, tmp_path):
    surface_path = samples / "nested_shells.ply"
    raw, out, report_path = tmp_path / "raw.mesh", tmp_path / "fixed.vtu", tmp_path / "r.json"
    assert main(["tetrahedralize", str(surface_path), "-o", str(raw), "--interior-points", "auto"]) == 0
    assert main(["recover", str(surface_path), str(raw), "-o", str(out), "--report", str(report_path)]) == 0
    before, after = meshio.read(raw), meshio.read(out)
    assert np.array_equal(before.points, after.points)
    assert set(np.unique(after.cell_data["material"][0])) == {1, 2}
    report = json.loads(report_path.read_text())
    for key in ("path", "missing_faces_before", "missing_faces_after", "recovered_faces", "steiner_points",
                "valid", "unrecovered", "quality_before", "quality_after", "seconds", "timings"):
        assert key in report
    assert report["valid"] and report["missing_faces_after"] == 0
    # The core's phases, laps of one clock inside the CLI's own wall time.
    timings = report["timings"]
    assert set(timings) == {"delaunay", "input_check", "setup", "faces", "regions", "validation",
                            "improvement", "total"}
    phases = [v for k, v in timings.items() if k != "total"]
    assert min(phases) >= 0 and sum(phases) <= timings["total"] * (1 + 1e-12)
    assert timings["faces"] > 0 and timings["delaunay"] == 0 and timings["improvement"] == 0
    assert timings["total"] <= report["seconds"]


def test_cli_mesh_is_tetrahedralize_then_recover(samples, tmp_path):
    surface_path = str(samples / "nested_shells.ply")
    raw, two, one = tmp_path / "raw.mesh", tmp_path / "two.mesh", tmp_path / "one.mesh"
    report_path = tmp_path / "r.json"
    assert main(["tetrahedralize", surface_path, "-o", str(raw), "--interior-points", "auto"]) == 0
    assert main(["recover", surface_path, str(raw), "-o", str(two)]) == 0
    assert main(["mesh", surface_path, "-o", str(one), "--interior-points", "auto",
                 "--report", str(report_path)]) == 0
    assert one.read_bytes() == two.read_bytes()
    report = json.loads(report_path.read_text())
    assert report["valid"] and report["missing_faces_after"] == 0 and report["interior_points"] > 0
    assert set(np.unique(meshio.read(one).cell_data["medit:ref"][0])) == {1, 2}


def test_cli_byte_identical_outputs(samples, tmp_path):
    surface_path = samples / "folded_sphere_small.ply"
    raw = tmp_path / "raw.mesh"
    main(["tetrahedralize", str(surface_path), "-o", str(raw)])
    for name in ("a", "b"):
        main(["recover", str(surface_path), str(raw), "-o", str(tmp_path / f"{name}.mesh")])
    assert (tmp_path / "a.mesh").read_bytes() == (tmp_path / "b.mesh").read_bytes()


def test_cli_carve_then_recover_carved(samples, tmp_path):
    surface_path = samples / "folded_sphere_small.ply"
    carved, out = tmp_path / "carved.mesh", tmp_path / "out.mesh"
    assert main(["tetrahedralize", str(surface_path), "-o", str(carved), "--carve"]) == 0
    assert main(["recover", str(surface_path), str(carved), "-o", str(out), "--path", "carved"]) == 0


def test_paper_cavity_threshold_decides_which_elements_get_the_vertex_stars(samples):
    """Face-neighbour cavities alone leave twin boxes' near-flat interface tets;
    the paper's cavity (the default gives it to slivers) removes every sliver,
    and giving it to every target is better still."""
    points, surface = read_surface(samples / "twin_boxes.ply")
    tets, materials, _ = lastresort.recover_boundary(points, lastresort.delaunay(points), surface)
    after = {}
    for star in (-1.0, 0.05, 0.3):
        result = lastresort.improve_quality(points, tets, surface, materials, threshold=0.3,
                                            star_threshold=star)
        assert result.report["valid"]
        validation = lastresort.validate(points, result.tets, surface, result.materials)
        assert validation.valid, validation.summary
        assert len(lastresort.missing_faces(result.tets, surface)) == 0
        after[star] = result.report["quality_after"]
    assert after[-1.0]["slivers"] > 0 and after[0.05]["slivers"] == 0
    assert after[-1.0]["min"] < after[0.05]["min"] <= after[0.3]["min"]


def test_star_floor_keeps_only_paper_cavity_refills_above_it(samples):
    """The paper's cavity is refilled only when every new tet clears star_floor:
    a floor no tet can clear leaves exactly what face-neighbour cavities give,
    and any floor keeps every refill's tets above it or the cavity as it was."""
    points, surface = read_surface(samples / "twin_boxes.ply")
    tets, materials, _ = lastresort.recover_boundary(points, lastresort.delaunay(points), surface)
    improve = functools.partial(lastresort.improve_quality, points, tets, surface, materials,
                                threshold=0.3, threads=1)
    no_star = improve(star_threshold=-1.0)
    unreachable = improve(star_floor=2.0)  # the volume ratio is at most 1
    assert np.array_equal(unreachable.tets, no_star.tets)
    for floor in (0.0, 0.05, 0.2):
        result = improve(star_floor=floor)
        assert lastresort.validate(points, result.tets, surface, result.materials).valid
        assert result.report["quality_after"]["min"] > no_star.report["quality_after"]["min"]


def test_unimproved_elements_say_whether_all_their_vertices_are_on_the_surface(samples):
    """Elements left poor are flagged when all four vertices are surface vertices
    (no interior vertex to reconnect to); with interior points some are not."""
    surface_points, surface = read_surface(samples / "folded_sphere_small.ply")
    for with_interior in (False, True):
        points = surface_points
        if with_interior:
            points = np.concatenate([surface_points, auto_interior_points(surface_points, surface, seed=1)])
        tets, materials, _ = lastresort.recover_boundary(points, lastresort.delaunay(points), surface)
        report = lastresort.improve_quality(points, tets, surface, materials, threshold=0.3).report
        left = report["unimproved"]
        assert left
        on_surface = np.isin(np.array([u["tet"] for u in left]), np.unique(surface)).all(axis=1)
        assert [u["on_surface"] for u in left] == on_surface.tolist()
        assert on_surface.all() if not with_interior else not on_surface.all()


def test_improvement_report_statistics_are_quality_stats_of_input_and_output(samples):
    points, surface = read_surface(samples / "nested_shells.ply")
    tets, materials, _ = lastresort.recover_boundary(points, lastresort.delaunay(points), surface)
    result = lastresort.improve_quality(points, tets, surface, materials, threshold=0.25,
                                        measure="mean_ratio")
    assert result.report["improved_elements"] > 0
    for key, mesh in (("quality_before", tets), ("quality_after", result.tets)):
        want = lastresort.quality_stats(points, mesh, "mean_ratio", 0.25)
        got = result.report[key]
        assert got == {k: want[k] for k in got}, key
    assert result.report["slivers_after"] == result.report["quality_after"]["slivers"]


@pytest.mark.parametrize("name", ["nested_shells.ply", "twin_boxes.ply"])
def test_improve_in_the_recovery_call_is_recovery_then_improve_quality(samples, name):
    points, surface = read_surface(samples / name)
    options = {"threshold": 0.25, "measure": "mean_ratio", "cavity_budget": 500}
    recovered = lastresort.recover_delaunay(points, surface)
    two = lastresort.improve_quality(points, recovered.tets, surface, recovered.materials, **options)
    one = lastresort.recover_delaunay(points, surface, improve=options)
    np.testing.assert_array_equal(one.tets, two.tets)
    np.testing.assert_array_equal(one.materials, two.materials)
    improvement = one.report["improvement"]
    for key in ("improved_elements", "unimproved", "quality_after", "slivers_after", "valid", "nodes"):
        assert improvement[key] == two.report[key], key
    want = lastresort.quality_stats(points, recovered.tets, "mean_ratio", 0.25)  # the recovered mesh
    assert improvement["quality_before"] == {k: want[k] for k in improvement["quality_before"]}
    assert one.report["quality_after"] == two.report["quality_after"]
    assert one.report["valid"] and improvement["seconds"] > 0
    assert improvement["improved_elements"] > 0
    check_recovered(points, surface, one.tets, one.report)
    boundary = lastresort.recover_boundary(points, lastresort.delaunay(points), surface, improve=options)
    np.testing.assert_array_equal(boundary.tets, one.tets)
    assert "improvement" not in recovered.report


def test_improve_option_names_unknown_keys(samples):
    points, surface = read_surface(samples / "twin_boxes.ply")
    with pytest.raises(TypeError, match="treshold"):
        lastresort.recover_delaunay(points, surface, improve={"treshold": 0.2})
