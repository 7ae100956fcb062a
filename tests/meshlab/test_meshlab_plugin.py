"""The MeshLab 2020.09 plugin run by the real meshlabserver under Xvfb.

Each test writes its own inputs (a bumpy sphere surface PLY and a Delaunay tet
mesh of its vertices), runs an .mlx script with filter_lastresort, reads the
saved PLY (selection flags, face quality) and compares it with the core's own
answer for the same input, given by the C++ helper lastresort_meshlab_test_tool.

Needs: meshlabserver and xvfb-run (.ci/meshlab_sdk.sh installs them), the
plugin and the helper built (cmake -DLASTRESORT_BUILD_MESHLAB=ON ...). Found in
build*/ under the repository, or named by LASTRESORT_MESHLAB_PLUGIN and
LASTRESORT_MESHLAB_TEST_TOOL. When they are missing the tests are skipped,
unless LASTRESORT_REQUIRE_MESHLAB=1 (CI), where that is a failure.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from sample_inputs import bumpy_sphere, write_medit, write_surface_ply

ROOT = Path(__file__).resolve().parents[2]
SYSTEM_MESHLAB_LIB = Path("/usr/lib/x86_64-linux-gnu/meshlab")
SELECTED = 0x20  # vcg::tri face/vertex flag bit SELECTED
REQUIRED = os.environ.get("LASTRESORT_REQUIRE_MESHLAB") == "1"


def _find(env: str, pattern: str) -> Path | None:
    if os.environ.get(env):
        path = Path(os.environ[env])
        return path if path.exists() else None
    found = sorted(ROOT.glob(pattern), key=lambda p: p.stat().st_mtime, reverse=True)
    return found[0] if found else None


def _missing_requirement() -> str | None:
    if shutil.which("meshlabserver") is None or shutil.which("xvfb-run") is None:
        return "meshlabserver or xvfb-run not installed (bash .ci/meshlab_sdk.sh)"
    if not (SYSTEM_MESHLAB_LIB / "libmeshlab-common.so").exists():
        return "libmeshlab-common.so not installed"
    if _find("LASTRESORT_MESHLAB_PLUGIN", "build*/**/plugin/meshlab/libfilter_lastresort.so") is None:
        return "plugin not built (cmake -DLASTRESORT_BUILD_MESHLAB=ON -DMESHLAB_SDK_DIR=...)"
    if _find("LASTRESORT_MESHLAB_TEST_TOOL", "build*/**/tests/meshlab/lastresort_meshlab_test_tool") is None:
        return "lastresort_meshlab_test_tool not built"
    return None


_reason = _missing_requirement()
if _reason and REQUIRED:
    raise RuntimeError(f"LASTRESORT_REQUIRE_MESHLAB=1 but {_reason}")
pytestmark = pytest.mark.skipif(_reason is not None, reason=_reason or "")


# ---------------------------------------------------------------- MeshLab


@pytest.fixture(scope="session")
def meshlab(tmp_path_factory) -> Path:
    """A private MeshLab with the system plugins plus ours (plugin/meshlab/private_meshlab.sh)."""
    root = tmp_path_factory.mktemp("meshlab")
    ours = _find("LASTRESORT_MESHLAB_PLUGIN", "build*/**/plugin/meshlab/libfilter_lastresort.so")
    subprocess.run(["bash", str(ROOT / "plugin/meshlab/private_meshlab.sh"), str(root), str(ours)],
                   check=True, capture_output=True)
    return root / "bin" / "meshlabserver"


def run_meshlab(server: Path, inputs: list[Path], script: Path, outputs: list[tuple[Path, int]],
                cwd: Path) -> subprocess.CompletedProcess:
    """meshlabserver -i INPUTS -s SCRIPT and, per output, -o FILE -l LAYER -m vf ff fq fc (ASCII PLY)."""
    cmd = ["xvfb-run", "-a", str(server)]
    for path in inputs:
        cmd += ["-i", str(path)]
    cmd += ["-s", str(script)]
    for path, layer in outputs:
        cmd += ["-o", str(path), "-l", str(layer), "-m", "vf", "ff", "fq", "fc", "sa"]
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=300)


MISSING = "Select Missing Boundary Faces"
LOW_QUALITY = "Select Low-Quality Tetrahedra"
RECOVERY = "Tetrahedral Boundary Recovery (LAST RESORT)"
IMPROVEMENT = "Tetrahedral Quality Improvement (LAST RESORT)"


def mlx(filter_name: str, **values) -> str:
    """One filter of an .mlx script with every parameter (meshlabserver 2020.09
    aborts on a script that leaves one out): the plugin's defaults, then `values`."""
    params = {"tet_mesh_file": ("RichOpenFile", ""), "delaunay": ("RichBool", False),
              "interior_points": ("RichMesh", 0)}
    if filter_name != MISSING:
        params["threshold"] = ("RichFloat", 0.1)
    if filter_name in (RECOVERY, IMPROVEMENT):
        params["output_tet_mesh_file"] = ("RichSaveFile", "")
        params["time_budget"] = ("RichFloat", 0.0)
    if filter_name == RECOVERY:
        params["improve_after"] = ("RichBool", False)
        params["improve_threshold"] = ("RichFloat", 0.3)
    for name, value in values.items():
        assert name in params, name
        params[name] = (params[name][0], value)
    lines = [f' <filter name="{filter_name}">']
    for name, (kind, value) in params.items():
        if isinstance(value, bool):
            value = "true" if value else "false"
        extra = ' exts_cardinality="1" exts_val0="*.mesh"' if kind == "RichOpenFile" else ""
        extra += ' ext="*.mesh"' if kind == "RichSaveFile" else ""
        lines.append(f'  <Param type="{kind}" value="{value}" name="{name}"{extra}/>')
    lines.append(" </filter>")
    return "\n".join(lines)


def write_script(path: Path, *filters: str) -> Path:
    path.write_text("<!DOCTYPE FilterScript>\n<FilterScript>\n" + "\n".join(filters) + "\n</FilterScript>\n")
    return path


def read_ply(path: Path) -> dict:
    """Vertices, faces and their properties from an ASCII or binary PLY."""
    data = path.read_bytes()
    end = data.index(b"end_header") + len(b"end_header")
    end = data.index(b"\n", end) + 1
    header = data[:end].decode("ascii").splitlines()
    fmt = header[1].split()[1]
    elements = []  # (name, count, [(prop, type) or (prop, ("list", count_type, item_type))])
    for line in header:
        words = line.split()
        if words[:1] == ["element"]:
            elements.append((words[1], int(words[2]), []))
        elif words[:1] == ["property"]:
            kind = ("list", words[2], words[3]) if words[1] == "list" else words[1]
            elements[-1][2].append((words[-1], kind))
    types = {"char": "i1", "uchar": "u1", "short": "i2", "ushort": "u2", "int": "i4", "uint": "u4",
             "float": "f4", "double": "f8", "int8": "i1", "uint8": "u1", "int16": "i2", "uint16": "u2",
             "int32": "i4", "uint32": "u4", "float32": "f4", "float64": "f8"}
    out = {}
    if fmt == "ascii":
        tokens = data[end:].split()
        pos = 0
        for name, count, props in elements:
            rows = []
            for _ in range(count):
                row = {}
                for prop, kind in props:
                    if isinstance(kind, tuple):
                        n = int(tokens[pos]); pos += 1
                        row[prop] = [int(t) for t in tokens[pos:pos + n]]; pos += n
                    else:
                        row[prop] = float(tokens[pos]); pos += 1
                rows.append(row)
            out[name] = rows
    else:
        assert fmt == "binary_little_endian", fmt
        pos = end
        for name, count, props in elements:
            rows = []
            for _ in range(count):
                row = {}
                for prop, kind in props:
                    if isinstance(kind, tuple):
                        n = int(np.frombuffer(data, "<" + types[kind[1]], 1, pos)[0])
                        pos += np.dtype(types[kind[1]]).itemsize
                        row[prop] = np.frombuffer(data, "<" + types[kind[2]], n, pos).astype(int).tolist()
                        pos += n * np.dtype(types[kind[2]]).itemsize
                    else:
                        row[prop] = float(np.frombuffer(data, "<" + types[kind], 1, pos)[0])
                        pos += np.dtype(types[kind]).itemsize
                rows.append(row)
            out[name] = rows
    return out


def selected(rows: list[dict]) -> list[int]:
    return [i for i, row in enumerate(rows) if int(row["flags"]) & SELECTED]


# ---------------------------------------------------------------- inputs


@pytest.fixture
def sample(tmp_path):
    from scipy.spatial import Delaunay

    points, faces = bumpy_sphere()
    tets = Delaunay(points).simplices.astype(np.int64)  # orientation mixed: the reader fixes it
    write_surface_ply(tmp_path / "surface.ply", points, faces)
    write_medit(tmp_path / "tets.mesh", points, tets)
    (tmp_path / "surface.txt").write_text("\n".join("%d %d %d" % tuple(t) for t in faces) + "\n")
    return {"dir": tmp_path, "points": points, "faces": faces, "tets": tets}


def core_tool(*args) -> list[str]:
    tool = _find("LASTRESORT_MESHLAB_TEST_TOOL", "build*/**/tests/meshlab/lastresort_meshlab_test_tool")
    result = subprocess.run([str(tool), *map(str, args)], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    return result.stdout.split("\n")[:-1]


# ---------------------------------------------------------------- tests


def test_select_missing_faces_matches_core(meshlab, sample):
    d = sample["dir"]
    expected = [int(x) for x in core_tool("missing", d / "tets.mesh", d / "surface.txt")]
    assert expected, "the sample must miss faces to test anything"
    script = write_script(d / "missing.mlx", mlx(MISSING, tet_mesh_file=d / "tets.mesh"))
    run = run_meshlab(meshlab, [d / "surface.ply"], script, [(d / "out.ply", 0)], d)
    assert run.returncode == 0, run.stdout + run.stderr
    assert f"{len(expected)} of {len(sample['faces'])} surface faces" in run.stdout

    out = read_ply(d / "out.ply")
    assert len(out["vertex"]) == len(sample["points"]) and len(out["face"]) == len(sample["faces"])
    # MeshLab keeps the face order; the selection is exactly the core's missing faces.
    assert [row["vertex_indices"] for row in out["face"]] == sample["faces"].tolist()
    assert selected(out["face"]) == expected
    assert selected(out["vertex"]) == sorted({int(v) for f in expected for v in sample["faces"][f]})


def test_unrelated_tet_mesh_is_a_clear_error_with_vertices_selected(meshlab, sample):
    d = sample["dir"]
    points = sample["points"].copy()
    points[[3, 17]] += 1e-3  # two vertices no longer have a tet point within float rounding
    write_medit(d / "moved.mesh", points, sample["tets"])
    script = write_script(d / "moved.mlx", mlx(MISSING, tet_mesh_file=d / "moved.mesh"))
    run = run_meshlab(meshlab, [d / "surface.ply"], script, [(d / "out.ply", 0)], d)
    assert run.returncode != 0
    assert "2 of 162 surface vertices have no tet point within float rounding (vertices 3, 17)" in run.stdout
    assert "unmatched_vertex" in run.stdout


def test_corrupt_tet_file_names_file_and_line(meshlab, sample):
    d = sample["dir"]
    text = (d / "tets.mesh").read_text().splitlines()
    (d / "cut.mesh").write_text("\n".join(text[:40]) + "\n")  # truncated inside Vertices
    script = write_script(d / "cut.mlx", mlx(MISSING, tet_mesh_file=d / "cut.mesh"))
    run = run_meshlab(meshlab, [d / "surface.ply"], script, [(d / "out.ply", 0)], d)
    assert run.returncode != 0
    assert re.search(re.escape(str(d / "cut.mesh")) + r":41: .*truncated", run.stdout), run.stdout


def test_low_quality_layer_matches_core(meshlab, sample):
    d = sample["dir"]
    threshold = 0.2
    expected = [(int(t), float(q)) for t, q in (line.split() for line in
                                                 core_tool("quality", d / "tets.mesh", threshold))]
    assert expected, "the sample must have tets below the threshold"
    script = write_script(d / "quality.mlx", mlx(LOW_QUALITY, tet_mesh_file=d / "tets.mesh", threshold=threshold))
    run = run_meshlab(meshlab, [d / "surface.ply"], script,
                      [(d / "surface_out.ply", 0), (d / "low.ply", 1)], d)
    assert run.returncode == 0, run.stdout + run.stderr
    assert f"{len(expected)} of {len(sample['tets'])} tets have volume_ratio <= 0.2" in run.stdout
    low = read_ply(d / "low.ply")
    assert len(low["face"]) == 4 * len(expected)
    assert selected(low["face"]) == list(range(len(low["face"])))
    quality = np.array([row["quality"] for row in low["face"]])
    np.testing.assert_allclose(quality, np.repeat([q for _, q in expected], 4), rtol=1e-6, atol=1e-7)
    # The surface layer's selection is left alone.
    assert selected(read_ply(d / "surface_out.ply")["face"]) == []


def write_points_ply(path: Path, points: np.ndarray) -> None:
    lines = ["ply", "format ascii 1.0", f"element vertex {len(points)}", "property float x",
             "property float y", "property float z", "element face 0",
             "property list uchar int vertex_indices", "end_header"]
    lines += [" ".join(repr(float(np.float32(c))) for c in p) for p in points]
    path.write_text("\n".join(lines) + "\n")


def test_delaunay_option_with_interior_points_matches_core(meshlab, sample):
    """'Tetrahedralize this layer's vertices' with a point-cloud layer inside:
    the core's Delaunay of the same float32 points must miss the same faces."""
    d = sample["dir"]
    rng = np.random.default_rng(7)
    interior = rng.uniform(-0.3, 0.3, size=(40, 3)) + np.array([0.1, -0.2, 0.3])
    write_points_ply(d / "inside.ply", interior)
    all_points = np.vstack([sample["points"], interior]).astype(np.float32).astype(np.float64)
    (d / "points.txt").write_text("\n".join("%.17g %.17g %.17g" % tuple(p) for p in all_points) + "\n")
    core_tool("delaunay", d / "points.txt", d / "core_delaunay.mesh")
    expected = [int(x) for x in core_tool("missing", d / "core_delaunay.mesh", d / "surface.txt")]
    assert expected

    current = ' <filter name="Change the current layer">\n  <Param type="RichMesh" value="0" name="layer"/>\n </filter>'
    script = write_script(d / "delaunay.mlx", current, mlx(MISSING, delaunay=True, interior_points=1))
    run = run_meshlab(meshlab, [d / "surface.ply", d / "inside.ply"], script, [(d / "out.ply", 0)], d)
    assert run.returncode == 0, run.stdout + run.stderr
    assert f"Delaunay tetrahedralization of {len(all_points)} points" in run.stdout
    assert selected(read_ply(d / "out.ply")["face"]) == expected


def test_boundary_recovery_matches_core_and_writes_the_mesh(meshlab, sample):
    d = sample["dir"]
    missing = [int(x) for x in core_tool("missing", d / "tets.mesh", d / "surface.txt")]
    counts, *unrecovered = core_tool("recover", d / "tets.mesh", d / "surface.txt", 0.0)
    words = counts.split()
    before, after, tets = int(words[1]), int(words[3]), int(words[5])
    assert before == len(missing)

    script = write_script(d / "recover.mlx", mlx(RECOVERY, tet_mesh_file=d / "tets.mesh", threshold=0.0,
                                                 output_tet_mesh_file=d / "recovered.mesh"))
    run = run_meshlab(meshlab, [d / "surface.ply"], script,
                      [(d / "out.ply", 0), (d / "before.ply", 1), (d / "after.ply", 2)], d)
    assert run.returncode == 0, run.stdout + run.stderr
    assert f"{before} faces missing before, {after} after" in run.stdout
    assert f"wrote {tets} tets to {d / 'recovered.mesh'}" in run.stdout
    # The selection is the core's unrecovered faces (none when all came back).
    assert selected(read_ply(d / "out.ply")["face"]) == sorted(int(f) for f in unrecovered)
    # The written mesh has exactly the faces the core says are still missing.
    assert [int(x) for x in core_tool("missing", d / "recovered.mesh", d / "surface.txt")] == \
        sorted(int(f) for f in unrecovered)
    # "boundary before" is the Delaunay hull; "boundary after" is the surface once all faces are back.
    assert len(read_ply(d / "before.ply")["face"]) < len(sample["faces"])
    if after == 0:
        assert len(read_ply(d / "after.ply")["face"]) == len(sample["faces"])


def test_quality_improvement_after_recovery(meshlab, sample):
    """Recovery, then improvement of the file it wrote, in one script: the
    improved mesh keeps every surface face and its worst tet is no worse."""
    d = sample["dir"]
    threshold = 0.3
    script = write_script(
        d / "improve.mlx",
        mlx(RECOVERY, tet_mesh_file=d / "tets.mesh", threshold=0.0, output_tet_mesh_file=d / "recovered.mesh"),
        mlx(IMPROVEMENT, tet_mesh_file=d / "recovered.mesh", threshold=threshold,
            output_tet_mesh_file=d / "improved.mesh"))
    run = run_meshlab(meshlab, [d / "surface.ply"], script, [(d / "out.ply", 0)], d)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "Tetrahedral Quality Improvement: quality improvement: " in run.stdout
    recovered_missing = core_tool("missing", d / "recovered.mesh", d / "surface.txt")
    assert core_tool("missing", d / "improved.mesh", d / "surface.txt") == recovered_missing

    def worst(path):
        return min(float(q) for _, q in (line.split() for line in core_tool("quality", path, 2.0)))

    assert worst(d / "improved.mesh") >= worst(d / "recovered.mesh")


def test_recovery_with_improve_after(meshlab, sample):
    d = sample["dir"]
    script = write_script(d / "after.mlx", mlx(RECOVERY, tet_mesh_file=d / "tets.mesh", threshold=0.0,
                                               output_tet_mesh_file=d / "both.mesh", improve_after=True,
                                               improve_threshold=0.3))
    run = run_meshlab(meshlab, [d / "surface.ply"], script, [(d / "out.ply", 0)], d)
    assert run.returncode == 0, run.stdout + run.stderr
    line = next(l for l in run.stdout.splitlines() if "quality improvement: " in l)
    before, after = map(float, re.search(r"worst volume_ratio (\S+) -> (\S+),", line).groups())
    assert after >= before
    slivers_before, slivers_after = map(int, re.search(r"slivers (\d+) -> (\d+)", line).groups())
    assert slivers_after <= slivers_before
    core_worst = min(float(q) for _, q in (l.split() for l in core_tool("quality", d / "both.mesh", 2.0)))
    assert core_worst == pytest.approx(after, rel=1e-3)


def test_recovery_out_of_time_keeps_what_it_did_and_selects_the_rest(meshlab, sample):
    """A time budget too small for any search: the filter still succeeds, writes the mesh,
    logs the faces left, and selects exactly those the written mesh lacks."""
    d = sample["dir"]
    script = write_script(d / "budget.mlx", mlx(RECOVERY, tet_mesh_file=d / "tets.mesh", threshold=0.0,
                                                output_tet_mesh_file=d / "partial.mesh",
                                                time_budget=1e-6))
    run = run_meshlab(meshlab, [d / "surface.ply"], script, [(d / "out.ply", 0)], d)
    assert run.returncode == 0, run.stdout + run.stderr
    left = [int(x) for x in core_tool("missing", d / "partial.mesh", d / "surface.txt")]
    assert left
    assert re.search(rf"faces missing before, {len(left)} after", run.stdout), run.stdout
    assert "unrecovered: budget" in run.stdout
    assert selected(read_ply(d / "out.ply")["face"]) == left


def test_open_surface_is_a_clear_error(meshlab, sample):
    """A surface with a hole: the recovery filter refuses it naming the border
    edges (the faces along them are selected on the layer, tested in the glue
    tests), instead of recovering a leaky volume."""
    d = sample["dir"]
    faces = sample["faces"][3:]  # three faces removed: a hole
    write_surface_ply(d / "open.ply", sample["points"], faces)
    script = write_script(d / "open.mlx", mlx(RECOVERY, tet_mesh_file=d / "tets.mesh"))
    run = run_meshlab(meshlab, [d / "open.ply"], script, [(d / "out.ply", 0)], d)
    assert run.returncode != 0
    assert "surface is open (border edges)" in run.stdout and "open_surface" in run.stdout


def test_each_materials_own_surface_is_recovered(meshlab, tmp_path):
    """Nested shells given as each material's own closed surface (the inner
    shell twice, in opposite orientations): the filter takes each pair as one
    interface and recovers every face, as the core does."""
    from scipy.spatial import Delaunay

    outer, faces = bumpy_sphere()
    centre = outer.mean(axis=0)
    inner = centre + 0.4 * (outer - centre)
    points = np.concatenate([outer, inner])
    inner_faces = faces + len(outer)
    surface = np.concatenate([faces, inner_faces, inner_faces[:, ::-1]])
    tets = Delaunay(points).simplices.astype(np.int64)
    write_surface_ply(tmp_path / "surface.ply", points, surface)
    write_medit(tmp_path / "tets.mesh", points, tets)
    (tmp_path / "surface.txt").write_text("\n".join("%d %d %d" % tuple(t) for t in surface) + "\n")
    missing = core_tool("missing", tmp_path / "tets.mesh", tmp_path / "surface.txt")
    assert missing, "the test needs missing faces"
    script = write_script(tmp_path / "recover.mlx",
                          mlx(RECOVERY, tet_mesh_file=tmp_path / "tets.mesh", threshold=0.0,
                              output_tet_mesh_file=tmp_path / "recovered.mesh"))
    run = run_meshlab(meshlab, [tmp_path / "surface.ply"], script, [(tmp_path / "out.ply", 0)], tmp_path)
    assert run.returncode == 0, run.stdout + run.stderr
    assert f"{len(missing)} faces missing before, 0 after" in run.stdout
    assert core_tool("missing", tmp_path / "recovered.mesh", tmp_path / "surface.txt") == []
