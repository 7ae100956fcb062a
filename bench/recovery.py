"""Boundary recovery: lastresort (Delaunay + LAST RESORT recovery, recover_delaunay) against TetGen -pYQ, same surfaces, one run.

    python bench/recovery.py [--sizes 4 5 6] [--repeat 3] [--json out.json]

For each surface: wall time of each (ours in total and recovery alone), the
ratio TetGen/ours (> 2 meets the target "at most half of TetGen's time"),
Steiner points added, faces recovered, validity and quality (volume ratio).
Each tool runs --repeat times on the same input and its best time is kept
(the first run of a process also pays one-off costs); Gmsh, far slower, once.
A second table splits our best call into its phases (the report's timings).
"""
from __future__ import annotations

import argparse
import json
import time

import numpy as np

from inputs import standard_inputs
from peers import gmsh_recover, tetgen_recover


def ours(points, triangles, repeat: int = 1):
    import lastresort

    # In total: one call (Delaunay and recovery, recover_delaunay), as TetGen -p is
    # one; recovery alone: recover_boundary on a Delaunay mesh computed before.
    best, best_recovery = float("inf"), float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        new_tets, materials, run = lastresort.recover_delaunay(points, triangles)
        seconds = time.perf_counter() - start
        if seconds < best:
            best, report = seconds, run
        tets = lastresort.delaunay(points)
        start = time.perf_counter()
        lastresort.recover_boundary(points, tets, triangles)
        best_recovery = min(best_recovery, time.perf_counter() - start)
    missing_before = report["missing_faces_before"]
    valid = lastresort.validate(points, new_tets, triangles).valid
    q = lastresort.tet_quality(points, new_tets)
    return {"seconds": best, "recovery_seconds": best_recovery, "missing_before": missing_before,
            "missing_after": report["missing_faces_after"], "steiner": report["steiner_points"],
            "valid": bool(valid), "tets": int(len(new_tets)), "min_quality": float(q.min()),
            "mean_quality": float(q.mean()), "timings": report["timings"]}


def _guarded(peer, points, triangles, repeat: int = 1) -> dict:
    """A peer that refuses the input (e.g. self-intersections) is recorded, not fatal."""
    try:
        runs = [peer(points, triangles) for _ in range(repeat)]
        return min(runs, key=lambda r: r["seconds"])
    except Exception as exc:  # noqa: BLE001 - peers raise RuntimeError, ValueError, gmsh's Exception
        nan = float("nan")
        return {"seconds": nan, "steiner": -1, "min_quality": nan, "mean_quality": nan, "error": str(exc)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[4, 5],
                        help="folded surfaces at 20*4^s triangles")
    parser.add_argument("--repeat", type=int, default=3, help="runs of ours and TetGen (best time)")
    parser.add_argument("--json")
    args = parser.parse_args()
    rows = []
    header = (f"{'input':>16} {'tris':>7} {'missing':>7} | {'ours s':>7} {'recov s':>7} {'us/face':>7} "
              f"{'Steiner':>7} {'left':>4} {'valid':>5} {'qmin':>6} {'qmean':>6} | {'TetGen s':>8} "
              f"{'Steiner':>7} {'qmin':>6} {'qmean':>6} | {'TetGen/ours':>11} | Gmsh")
    print(header)
    for name, points, triangles in standard_inputs(args.sizes):
        a = ours(points, triangles, args.repeat)
        b = _guarded(tetgen_recover, points, triangles, args.repeat)
        c = _guarded(gmsh_recover, points, triangles)
        per_face = 1e6 * a["recovery_seconds"] / max(a["missing_before"], 1)
        print(f"{name:>16} {len(triangles):>7} {a['missing_before']:>7} | {a['seconds']:>7.3f} "
              f"{a['recovery_seconds']:>7.3f} {per_face:>7.1f} {a['steiner']:>7} {a['missing_after']:>4} "
              f"{str(a['valid']):>5} {a['min_quality']:>6.3f} {a['mean_quality']:>6.3f} | "
              f"{b['seconds']:>8.3f} {b['steiner']:>7} {b['min_quality']:>6.3f} {b['mean_quality']:>6.3f} | "
              f"{b['seconds'] / a['seconds']:>11.2f} | Gmsh {c['seconds']:.3f} s, {c['steiner']} Steiner")
        rows.append({"input": name, "triangles": int(len(triangles)), "ours": a, "tetgen": b, "gmsh": c})
    phases = list(rows[0]["ours"]["timings"]) if rows else []
    print(f"\nour best call by phase, ms\n{'input':>16} " + " ".join(f"{p:>11}" for p in phases))
    for row in rows:
        timings = row["ours"]["timings"]
        print(f"{row['input']:>16} " + " ".join(f"{1e3 * timings[p]:>11.2f}" for p in phases))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)


if __name__ == "__main__":
    main()
