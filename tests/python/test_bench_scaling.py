"""The scaling benchmark stays runnable (bench/run.py calls it with --improve): on its
smallest folded surface (5k triangles: the warm measurement needs a mesh well above
its 320-triangle warm-up) each case recovers every face with no new point, and the
memory and improvement figures it prints are measured, not left out."""
import importlib.util

from conftest import REPO


def load_scaling():
    spec = importlib.util.spec_from_file_location("scaling", REPO / "bench" / "scaling.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_scaling_series_measures_recovery_memory_and_improvement(capsys):
    rows = load_scaling().series([4], repeat=1, improve=True)  # 5,120 triangles
    assert [r["interior_points"] for r in rows] == [False, True]
    for r in rows:
        assert r["valid"] and r["left"] == 0 and r["steiner"] == 0 and r["missing"] > 0
        assert r["bytes_per_tet"] > 0 and r["bytes_per_tet_warm"] > 0
        i = r["improvement"]
        assert i["valid"] and i["seconds"] > 0 and i["bytes_per_tet"] >= 0
        assert i["min_after"] > i["min_before"] and i["slivers_after"] <= i["slivers_before"]
    printed = capsys.readouterr().out
    assert "B/tet warm" in printed and "improve_quality on the recovered mesh" in printed
