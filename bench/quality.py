"""Quality: lastresort (Delaunay + recovery + LAST RESORT improvement) against TetGen -pYQ's
constrained Delaunay, on the same vertex sets (neither adds a point), in one run.

    python bench/quality.py [--sizes 4 5] [--threshold 0.3] [--json out.json]

Prints worst and mean volume ratio, min and max dihedral angle and sliver counts
(volume ratio < 0.05 or a dihedral angle below 5 degrees) of both, and the time
the improvement took beside the recovery's; then the same of an improvement
given half the recovery's time as its time budget (it takes the worst elements
first, so a budgeted run keeps the gains that matter most).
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


def beats_tetgen(row, who: str) -> bool:
    """Whether `who`'s worst and mean element are both better than TetGen's."""
    return row[who]["min"] > row["tetgen"]["min"] and row[who]["mean"] > row["tetgen"]["mean"]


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
        tets, _, report = lastresort.recover_delaunay(points, triangles)
        recovery_seconds = time.perf_counter() - start
        # The improvement in the recovery's call (as `lastresort mesh --improve` runs
        # it): its own time, checks and validation included, is in its report.
        improved, _, full = lastresort.recover_delaunay(points, triangles,
                                                        improve={"threshold": args.threshold})
        assert lastresort.validate(points, improved, triangles).valid
        # The improvement is anytime (worst elements first): the same run given
        # half the recovery's time as its budget.
        quick, _, budgeted = lastresort.recover_delaunay(
            points, triangles, improve={"threshold": args.threshold,
                                        "time_budget": 0.5 * recovery_seconds})
        assert lastresort.validate(points, quick, triangles).valid
        nodes, elems, tg_seconds = tetgen_mesh(points, triangles)
        row = {"input": name, "recovered": stats(points, tets), "improved": stats(points, improved),
               "tetgen": stats(nodes, elems), "tetgen_steiner": int(len(nodes) - len(points)),
               "budgeted": stats(points, quick), "recovery_seconds": recovery_seconds,
               "improve_seconds": full["improvement"]["seconds"],
               "budgeted_seconds": budgeted["improvement"]["seconds"], "tetgen_seconds": tg_seconds}
        rows.append(row)
        for who, key, secs in (("recovered", "recovered", recovery_seconds),
                               ("improved", "improved", row["improve_seconds"]),
                               ("budgeted", "budgeted", row["budgeted_seconds"]),
                               ("TetGen", "tetgen", tg_seconds)):
            s = row[key]
            print(f"{name:>16} | {who:>10} {s['min']:>7.4f} {s['mean']:>6.3f} {s['min_dihedral']:>7.2f} "
                  f"{s['max_dihedral']:>7.2f} {s['slivers']:>7} {s['tets']:>7} {secs:>8.3f}")
        print(f"{name:>16} | worst and mean better than TetGen: {beats_tetgen(row, 'improved')}; "
              f"improvement took {row['improve_seconds'] / row['recovery_seconds']:.2f}x the recovery time")
        print(f"{name:>16} | budgeted to half the recovery's time: better than TetGen: "
              f"{beats_tetgen(row, 'budgeted')}, in {row['budgeted_seconds'] / row['recovery_seconds']:.2f}x "
              f"the recovery time")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)


if __name__ == "__main__":
    main()
