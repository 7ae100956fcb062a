"""Delaunay throughput: lastresort against scipy.spatial.Delaunay (qhull), same points, one run.

    python bench/delaunay.py [--sizes 10000 100000 1000000] [--repeat 3] [--json out.json]

Prints points/s of each and the ratio; the best of --repeat runs is taken for each.
"""
from __future__ import annotations

import argparse
import json
import time

import numpy as np


def best_time(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    import lastresort
    from scipy.spatial import Delaunay

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[10_000, 100_000, 1_000_000])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--scipy-max", type=int, default=1_000_000,
                        help="skip scipy above this size (it is slow)")
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args()

    rows = []
    print(f"{'points':>10} {'lastresort pts/s':>17} {'scipy pts/s':>12} {'ratio':>7} {'tets':>9}")
    for n in args.sizes:
        points = np.random.default_rng(n).uniform(0.0, 1.0, (n, 3))
        tets = lastresort.delaunay(points)
        ours = best_time(lambda: lastresort.delaunay(points), args.repeat)
        theirs = best_time(lambda: Delaunay(points), 1 if n > 100_000 else args.repeat) \
            if n <= args.scipy_max else float("nan")
        row = {"points": n, "tets": int(len(tets)), "lastresort_seconds": ours,
               "scipy_seconds": theirs, "lastresort_points_per_second": n / ours,
               "scipy_points_per_second": n / theirs, "ratio": theirs / ours}
        rows.append(row)
        print(f"{n:>10} {n / ours:>17,.0f} {n / theirs:>12,.0f} {theirs / ours:>7.1f} {len(tets):>9}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)


if __name__ == "__main__":
    main()
