"""Quality: lastresort (Delaunay + recovery + LAST RESORT improvement) against TetGen -pYQ's
constrained Delaunay, on the same vertex sets (neither adds a point), in one run.

    python bench/quality.py [--sizes 4 5] [--threshold 0.3] [--json out.json]

Prints worst and mean volume ratio, min and max dihedral angle and sliver counts
(volume ratio < 0.05 or a dihedral angle below 5 degrees) of both, and the time
the improvement took beside the recovery's.
"""
from __future__ import annotations

import argparse
import json
import time

import numpy as np

from inputs import standard_inputs
from peers import tetgen_mesh


def stats(points, tets):
    import lastresort

    s = lastresort.quality_stats(points, tets)
    return {"min": s["min"], "mean": s["mean"], "min_dihedral": s["min_dihedral_deg"],
            "max_dihedral": s["max_dihedral_deg"], "slivers": s["slivers"], "tets": s["count"]}


def main() -> None:
    import lastresort

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[4, 5])
    parser.add_argument("--threshold", type=float, default=0.3)
    parser.add_argument("--json")
    args = parser.parse_args()
    rows = []
    print(f"{'input':>16} | {'who':>10} {'qmin':>7} {'qmean':>6} {'dih min':>7} {'dih max':>7} "
          f"{'slivers':>7} {'tets':>7} {'seconds':>8}")
    for name, points, triangles in standard_inputs(args.sizes):
        start = time.perf_counter()
        tets, materials, report = lastresort.recover_boundary(points, lastresort.delaunay(points), triangles)
        recovered = time.perf_counter()
        improved, materials, improve_report = lastresort.improve_quality(
            points, tets, triangles, materials, threshold=args.threshold)
        done = time.perf_counter()
        assert lastresort.validate(points, improved, triangles).valid
        nodes, elems, tg_seconds = tetgen_mesh(points, triangles)
        row = {"input": name, "recovered": stats(points, tets), "improved": stats(points, improved),
               "tetgen": stats(nodes, elems), "tetgen_steiner": int(len(nodes) - len(points)),
               "recovery_seconds": recovered - start, "improve_seconds": done - recovered,
               "tetgen_seconds": tg_seconds}
        rows.append(row)
        for who, key, secs in (("recovered", "recovered", recovered - start),
                               ("improved", "improved", done - recovered),
                               ("TetGen", "tetgen", tg_seconds)):
            s = row[key]
            print(f"{name:>16} | {who:>10} {s['min']:>7.4f} {s['mean']:>6.3f} {s['min_dihedral']:>7.2f} "
                  f"{s['max_dihedral']:>7.2f} {s['slivers']:>7} {s['tets']:>7} {secs:>8.3f}")
        better = row["improved"]["min"] > row["tetgen"]["min"] and row["improved"]["mean"] > row["tetgen"]["mean"]
        print(f"{name:>16} | worst and mean better than TetGen: {better}; improvement took "
              f"{row['improve_seconds'] / row['recovery_seconds']:.2f}x the recovery time")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)


if __name__ == "__main__":
    main()
