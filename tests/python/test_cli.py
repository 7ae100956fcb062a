"""The command line, run as a user would (console script entry point in-process)."""
import json

import meshio
import numpy as np
import pytest

import lastresort
from lastresort.cli import main
from conftest import face_set, read_surface


def test_tetrahedralize_then_check_reports_exactly_the_missing_faces(samples, tmp_path):
    surface_path = samples / "folded_sphere_small.ply"
    out = tmp_path / "raw.mesh"
    assert main(["tetrahedralize", str(surface_path), "-o", str(out)]) == 0
    report_path = tmp_path / "check.json"
    status = main(["check", str(surface_path), str(out), "--report", str(report_path)])
    report = json.loads(report_path.read_text())
    points, surface = read_surface(surface_path)
    mesh = meshio.read(out)
    faces = face_set(mesh.cells_dict["tetra"])
    expected = [i for i, f in enumerate(surface.tolist()) if tuple(sorted(f)) not in faces]
    assert status == 1 and report["missing_faces"] == len(expected) > 0
    assert report["missing_face_indices"] == expected
    assert {"missing_edges", "surface_problems", "quality"} <= report.keys()
    assert set(report["quality"]) >= {"measure", "min", "mean", "below_threshold"}


def test_tetrahedralize_with_auto_interior_points(samples, tmp_path):
    surface_path = samples / "folded_sphere_small.ply"
    out = tmp_path / "raw.vtu"
    assert main(["tetrahedralize", str(surface_path), "-o", str(out), "--interior-points", "auto"]) == 0
    mesh = meshio.read(out)
    points, _ = read_surface(surface_path)
    assert len(mesh.points) > len(points)
    assert np.array_equal(mesh.points[:len(points)], points)


def test_check_names_unmatched_vertex(samples, tmp_path, capsys):
    surface_path = samples / "folded_sphere_small.ply"
    out = tmp_path / "raw.mesh"
    main(["tetrahedralize", str(surface_path), "-o", str(out)])
    mesh = meshio.read(out)
    mesh.points[5] += 1e-9
    moved = tmp_path / "moved.vtu"
    meshio.write(moved, mesh)
    assert main(["check", str(surface_path), str(moved)]) == 3
    err = capsys.readouterr().err
    assert "surface vertices have no tet mesh point" in err and "[5]" in err


def test_missing_and_corrupt_files_are_errors(samples, tmp_path, capsys):
    assert main(["check", str(tmp_path / "nope.ply"), str(tmp_path / "nope.mesh")]) == 3
    bad = tmp_path / "bad.mesh"
    bad.write_text("MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 1\n")
    assert main(["check", str(samples / "schonhardt.ply"), str(bad)]) == 3
    assert "cannot read the tet mesh" in capsys.readouterr().err


def test_demo_writes_mesh_report_and_picture(samples, tmp_path):
    out = tmp_path / "demo"
    assert main(["demo", "--sample", str(samples / "folded_sphere_small.ply"), "--out", str(out)]) == 0
    names = {p.name for p in out.iterdir()}
    assert {"delaunay.mesh", "recovered.mesh", "recovered.vtu", "report.json", "recovery.png"} <= names
    report = json.loads((out / "report.json").read_text())
    assert report["missing_faces_after"] == 0 and report["improvement"]["valid"]
    assert report["improvement"]["quality_after"]["min"] > report["quality_after"]["min"]
    assert (out / "recovery.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_improve_command(samples, tmp_path):
    surface_path = samples / "folded_sphere_small.ply"
    raw, fixed, better, report_path = (tmp_path / n for n in ("raw.mesh", "fixed.mesh", "better.mesh", "i.json"))
    main(["tetrahedralize", str(surface_path), "-o", str(raw)])
    assert main(["recover", str(surface_path), str(raw), "-o", str(fixed)]) == 0
    assert main(["improve", str(fixed), "--surface", str(surface_path), "-o", str(better),
                 "--report", str(report_path)]) == 0
    report = json.loads(report_path.read_text())
    for key in ("quality_before", "quality_after", "valid", "seconds", "improved_elements",
                "slivers_before", "slivers_after"):
        assert key in report
    assert report["quality_after"]["min"] > report["quality_before"]["min"]
    assert report["slivers_after"] <= report["slivers_before"]


def test_python_dash_m_runs_the_command_line(samples, tmp_path):
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "lastresort", "recover", "--help"],
                         capture_output=True, text=True)
    assert out.returncode == 0
    assert "--time-budget" in out.stdout and "--threads" in out.stdout


def test_recover_gives_the_same_mesh_on_one_thread_and_on_every_core(samples, tmp_path):
    surface_path = str(samples / "folded_sphere_small.ply")
    raw = tmp_path / "raw.mesh"
    assert main(["tetrahedralize", surface_path, "-o", str(raw), "--interior-points", "auto"]) == 0
    for threads in ("1", "0"):
        assert main(["recover", surface_path, str(raw), "-o", str(tmp_path / f"t{threads}.mesh"),
                     "--threads", threads]) == 0
    assert (tmp_path / "t1.mesh").read_bytes() == (tmp_path / "t0.mesh").read_bytes()


def test_recover_out_of_time_still_writes_what_it_recovered(samples, tmp_path):
    """A budget too small for any search: the output and report come anyway, the missing
    faces named with the reason "budget", and the exit status says the job is incomplete."""
    surface_path = str(samples / "folded_sphere_small.ply")
    raw, out, report_path = tmp_path / "raw.mesh", tmp_path / "out.mesh", tmp_path / "r.json"
    assert main(["tetrahedralize", surface_path, "-o", str(raw)]) == 0
    status = main(["recover", surface_path, str(raw), "-o", str(out), "--report", str(report_path),
                   "--time-budget", "1e-9"])
    report = json.loads(report_path.read_text())
    assert status == 1 and out.exists()
    assert report["missing_faces_after"] > 0
    assert {u["reason"] for u in report["unrecovered"]} == {"budget"}
    assert len(report["unrecovered"]) == report["missing_faces_after"]


@pytest.mark.parametrize("option, value", [("--threads", "-1"), ("--time-budget", "-2"),
                                           ("--time-budget", "nan"), ("--threads", "two")])
def test_run_options_must_be_non_negative_numbers(samples, tmp_path, capsys, option, value):
    surface_path = str(samples / "folded_sphere_small.ply")
    with pytest.raises(SystemExit) as exit_info:
        main(["mesh", surface_path, "-o", str(tmp_path / "out.mesh"), option, value])
    assert exit_info.value.code == 2
    assert option in capsys.readouterr().err
    assert not (tmp_path / "out.mesh").exists()
