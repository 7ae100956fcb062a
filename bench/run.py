"""The benchmark harness: Delaunay vs scipy, Gmsh and CGAL (when available), recovery vs
TetGen and Gmsh, the scaling series, all in one run; JSON and PNG plots into a folder.

    python bench/run.py [--out bench_out] [--quick]

--quick runs smaller sizes (a few minutes); the full run takes longer (320k triangles, and the
improvement over the scaling series: about 13 minutes on a 2-core machine).
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def run(script: str, *args: str) -> None:
    print(f"\n== {script} {' '.join(args)}", flush=True)
    subprocess.run([sys.executable, str(HERE / script), *args], check=True)


def plot(out: Path) -> None:
    import matplotlib
    import numpy as np

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 4, figsize=(20, 4.5))
    d = json.loads((out / "delaunay.json").read_text())
    ax = axes[0]
    ax.loglog([r["points"] for r in d], [r["lastresort_points_per_second"] for r in d], "o-", label="lastresort")
    peers = (("scipy_points_per_second", "s-", "scipy (qhull)"), ("gmsh_points_per_second", "^-", "Gmsh"),
             ("cgal_points_per_second", "v-", "CGAL (Python bindings)"),
             ("cgal_native_points_per_second", "D-", "CGAL (native)"))
    for key, marker, label in peers:
        if any(np.isfinite(r.get(key, np.nan)) for r in d):
            ax.loglog([r["points"] for r in d], [r.get(key, np.nan) for r in d], marker, label=label)
    ax.set_xlabel("points")
    ax.set_ylabel("points per second")
    ax.set_title("Delaunay 3D")
    ax.legend()
    s = json.loads((out / "scaling.json").read_text())
    for interior, marker, color in ((False, "o-", "C0"), (True, "s-", "C1")):
        rows = [r for r in s if r["interior_points"] == interior]
        label = "with interior points" if interior else "surface points only"
        axes[1].semilogx([r["triangles"] for r in rows], [r["us_per_missing_face"] for r in rows], marker,
                         color=color, label=label)
        axes[2].semilogx([r["tets"] for r in rows], [r["bytes_per_tet"] for r in rows], marker,
                         color=color, label=label)
        if all("bytes_per_tet_warm" in r for r in rows):  # older JSON lacks it
            axes[2].semilogx([r["tets"] for r in rows], [r["bytes_per_tet_warm"] for r in rows],
                             marker.replace("-", ":"), color=color, mfc="none",
                             label=f"{label}, after a warm-up")
    axes[1].set_xlabel("surface triangles")
    axes[1].set_ylabel("recovery µs per missing face")
    axes[1].set_title("recovery time per missing face")
    axes[1].legend()
    axes[2].axhline(250, color="grey", linestyle="--", label="target 250 B/tet")
    axes[2].set_xlabel("tets")
    axes[2].set_ylabel("peak bytes per tet")
    axes[2].set_title("memory")
    axes[2].legend()
    # Where recovery's time goes: µs per missing face by phase, per case of the series.
    ax = axes[3]
    phases = ("input_check", "setup", "faces", "regions", "validation")
    labels = [f"{r['triangles'] // 1000}k{'+i' if r['interior_points'] else ''}" for r in s]
    bottom = np.zeros(len(s))
    for phase in phases:
        heights = np.array([1e6 * r["timings"][phase] / max(r["missing"], 1) for r in s])
        ax.bar(labels, heights, bottom=bottom, label=phase.replace("_", " "))
        bottom += heights
    ax.set_ylabel("µs per missing face")
    ax.set_title("recovery by phase (+i: with interior points)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "bench.png", dpi=100)
    print(f"wrote {out / 'bench.png'}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="bench_out")
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    sizes = ["4", "5"] if args.quick else ["4", "5", "6", "7"]
    run("delaunay.py", "--sizes", "10000", "100000", *([] if args.quick else ["1000000"]),
        "--json", str(out / "delaunay.json"))
    run("recovery.py", "--sizes", *sizes[:3], "--json", str(out / "recovery.json"))
    run("cavity.py", "--per-kind", "30" if args.quick else "150", "--json", str(out / "cavity.json"))
    run("quality.py", "--sizes", *(["3"] if args.quick else ["4", "5"]), "--json", str(out / "quality.json"))
    # The full run also times the improvement over the scaling series (a few minutes more).
    run("scaling.py", "--sizes", *sizes, *([] if args.quick else ["--improve"]),
        "--json", str(out / "scaling.json"))
    plot(out)


if __name__ == "__main__":
    main()
