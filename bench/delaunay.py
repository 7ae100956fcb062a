"""Delaunay throughput: lastresort against its peers, same points, one run.

    python bench/delaunay.py [--sizes 10000 100000 1000000] [--repeat 3] [--json out.json]

Peers: scipy.spatial.Delaunay (qhull), Gmsh's gmsh.algorithm.tetrahedralize, and
CGAL's Delaunay_triangulation_3 (range insertion with its own spatial sort; only the
insertion is timed, not building the Point_3 objects) twice: through the optional
`cgal` package (the CGAL SWIG bindings) when it is installed, and compiled natively
(bench/native, built here on first use) when CGAL's headers are (Debian:
libcgal-dev). CGAL is the reference for speed, so its ratio says how this machine
compares with published figures. TetGen is left out: PyPI tetgen crashes when asked
for a plain Delaunay (without -p).

Prints points/s of each and the ratio peer time / ours; the best of --repeat runs
is taken for each (scipy and Gmsh run once above 100k points: they are slow).
"""
from __future__ import annotations

import argparse
import functools
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent


def best_time(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def scipy_delaunay(points):
    from scipy.spatial import Delaunay

    return lambda: Delaunay(points)


def gmsh_delaunay(points):
    import gmsh

    flat = np.ascontiguousarray(points).ravel()

    def run():
        gmsh.initialize(["-noenv"], readConfigFiles=False)
        try:
            gmsh.option.setNumber("General.Terminal", 0)
            gmsh.option.setNumber("General.NumThreads", 1)
            gmsh.algorithm.tetrahedralize(flat)
        finally:
            gmsh.finalize()

    return run


def cgal_delaunay(points):
    try:
        from CGAL.CGAL_Kernel import Point_3
        from CGAL.CGAL_Triangulation_3 import Delaunay_triangulation_3
    except ImportError:
        return None
    cgal_points = [Point_3(float(x), float(y), float(z)) for x, y, z in points]
    return lambda: Delaunay_triangulation_3().insert(cgal_points)


PEERS = {"scipy": scipy_delaunay, "gmsh": gmsh_delaunay, "cgal": cgal_delaunay}


@functools.lru_cache(maxsize=None)
def native_cgal_program() -> Path | None:
    """bench/native/cgal_delaunay, configured and built once into build/bench-native;
    None (said once) when CMake cannot find CGAL."""
    build = HERE.parent / "build" / "bench-native"
    steps = (["cmake", "-S", str(HERE / "native"), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release"],
             ["cmake", "--build", str(build)])
    for step in steps:
        try:
            done = subprocess.run(step, capture_output=True, text=True)
        except FileNotFoundError:  # no cmake
            done = subprocess.CompletedProcess(step, 1, "", "cmake not found")
        if done.returncode != 0:
            print(f"native CGAL peer skipped ({' '.join(step[:2])} failed; Debian: apt install "
                  f"libcgal-dev):\n{done.stdout[-400:]}{done.stderr[-400:]}", file=sys.stderr)
            return None
    return build / "cgal_delaunay"


def native_cgal_seconds(points, repeat: int) -> float:
    """The best of `repeat` natively compiled CGAL triangulations of the points, timed
    inside the program (not its start-up or its reading of the points); nan without CGAL."""
    program = native_cgal_program()
    if program is None:
        return float("nan")
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "points.f64"
        np.ascontiguousarray(points, dtype=np.float64).tofile(path)
        done = subprocess.run([str(program), str(path), str(repeat)], capture_output=True,
                              text=True, check=True)
    return float(json.loads(done.stdout)["seconds"])


def main() -> None:
    import lastresort

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[10_000, 100_000, 1_000_000])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--slow-max", type=int, default=1_000_000,
                        help="skip scipy and Gmsh above this size (they are slow)")
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args()

    rows = []
    header = f"{'points':>10} {'tets':>9} {'lastresort pts/s':>17}"
    for name in PEERS:
        header += f" {name + ' pts/s':>12} {name + '/ours':>10}"
    header += f" {'cgal_native pts/s':>17} {'cgal_native/ours':>16}"
    print(header)
    for n in args.sizes:
        points = np.random.default_rng(n).uniform(0.0, 1.0, (n, 3))
        tets = lastresort.delaunay(points)
        ours = best_time(lambda: lastresort.delaunay(points), args.repeat)
        row = {"points": n, "tets": int(len(tets)), "lastresort_seconds": ours,
               "lastresort_points_per_second": n / ours}
        line = f"{n:>10} {len(tets):>9} {n / ours:>17,.0f}"
        for name, make in PEERS.items():
            slow = name != "cgal"
            run = make(points) if not (slow and n > args.slow_max) else None
            if run is None:
                seconds = float("nan")
            else:
                seconds = best_time(run, 1 if slow and n > 100_000 else args.repeat)
            row[f"{name}_seconds"] = seconds
            row[f"{name}_points_per_second"] = n / seconds
            row[f"{name}_ratio"] = seconds / ours
            line += f" {n / seconds:>12,.0f} {seconds / ours:>10.2f}"
        seconds = native_cgal_seconds(points, args.repeat)
        row.update(cgal_native_seconds=seconds, cgal_native_points_per_second=n / seconds,
                   cgal_native_ratio=seconds / ours)
        line += f" {n / seconds:>17,.0f} {seconds / ours:>16.2f}"
        rows.append(row)
        print(line, flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)


if __name__ == "__main__":
    main()
