"""Scaling series: folded surfaces of about 5k, 20k, 80k and 320k triangles, each with
and without interior points: time, time per missing face and peak memory per tet.

    python bench/scaling.py [--sizes 4 5 6 7] [--repeat 3] [--improve] [--json out.json]

Each case runs in a fresh process. Just before the core runs, the process's peak
resident memory (VmHWM) is reset to its current size (Linux: /proc/self/clear_refs),
so that memory freed while the inputs were made cannot hide the core's own; the
baseline is that size (VmRSS: interpreter, numpy, inputs loaded), the peak is VmHWM
after recovery, and bytes per tet = (peak - baseline) / tets, printed per output tet
and per tet of the Delaunay mesh recovery starts from. (getrusage's ru_maxrss is
not used: it keeps the peaks of exited threads, which clear_refs does not reset.)
That peak includes one-off costs: the library's code, paged in on first use
(0.6 MB, 76 bytes per output tet at 5k triangles) and the first thread stacks. A
second, memory-only process per case runs the same calls on the smallest folded
surface (320 triangles) first, hands the heap it freed back to the system
(malloc_trim, so that reusing it counts), and then measures the same way: "B/tet
warm", the memory that grows with the mesh (meaningful well above the warm-up's
size: a 1,280-triangle run fits in what the warm-up left resident).
A second table splits the best run's time per missing face by the report's phases.
--improve also runs improve_quality (its defaults) on each recovered mesh, in the
same process after the recovery, and prints its time against the recovery's, its
own peak memory per tet (measured the same way, from the recovery's end) and
what it did to the worst element and the slivers.
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent

CASE = r"""
import json, sys, time
sys.path.insert(0, {here!r})
import numpy as np
import lastresort
from lastresort.interior import auto_interior_points
from inputs import folded_surface
def load(size):
    points, triangles = folded_surface(size)
    if {interior}:
        points = np.concatenate([points, auto_interior_points(points, triangles, seed=1)])
    return points, triangles
if {warm}:  # pay the one-off costs first: code pages, thread stacks
    small_points, small_triangles = load(2)
    lastresort.recover_boundary(small_points, lastresort.delaunay(small_points), small_triangles)
    del small_points, small_triangles
    # Hand the warm-up's freed heap back (glibc), so that reusing it counts again.
    import ctypes
    ctypes.CDLL("libc.so.6").malloc_trim(0)
points, triangles = load({size})
def status_bytes(field):
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1]) * 1024
def reset_peak():  # VmHWM := VmRSS; returns that size, the baseline of the next peak
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")
    return status_bytes("VmRSS")
baseline = reset_peak()
start = time.perf_counter()
tets = lastresort.delaunay(points)
delaunay_s = time.perf_counter() - start
missing = len(lastresort.missing_faces(tets, triangles))
start = time.perf_counter()
new_tets, materials, report = lastresort.recover_boundary(points, tets, triangles)
recovery_s = time.perf_counter() - start
peak = status_bytes("VmHWM")
# Times: the best of {repeat} runs (the first also pays one-off costs such as
# fresh pages and thread start-up, which would flatter the ratio of small to large).
timings = report["timings"]
for _ in range({repeat} - 1):
    start = time.perf_counter()
    run = lastresort.recover_boundary(points, tets, triangles).report
    seconds = time.perf_counter() - start
    if seconds < recovery_s:
        recovery_s, timings = seconds, run["timings"]
improvement = None
if {improve}:
    before = reset_peak()
    start = time.perf_counter()
    improved = lastresort.improve_quality(points, new_tets, triangles, materials)
    seconds = time.perf_counter() - start
    r = improved.report
    improvement = dict(seconds=seconds, times_recovery=seconds / recovery_s,
        bytes_per_tet=(status_bytes("VmHWM") - before) / max(len(new_tets), 1),
        min_before=r["quality_before"]["min"], min_after=r["quality_after"]["min"],
        mean_before=r["quality_before"]["mean"], mean_after=r["quality_after"]["mean"],
        slivers_before=r["slivers_before"], slivers_after=r["slivers_after"], valid=r["valid"])
print(json.dumps(dict(triangles=len(triangles), points=len(points), delaunay_tets=len(tets),
    tets=len(new_tets), missing=missing, left=report["missing_faces_after"],
    steiner=report["steiner_points"], valid=report["valid"], delaunay_seconds=delaunay_s,
    recovery_seconds=recovery_s, us_per_missing_face=1e6 * recovery_s / max(missing, 1),
    peak_bytes=peak - baseline, bytes_per_tet=(peak - baseline) / max(len(new_tets), 1),
    bytes_per_input_tet=(peak - baseline) / max(len(tets), 1), timings=timings,
    improvement=improvement)))
"""


def run_case(size: int, interior: bool, repeat: int, improve: bool = False) -> dict:
    def run(warm: bool, repeat: int) -> dict:
        code = CASE.format(here=str(HERE), size=size, interior=interior, repeat=repeat, warm=warm,
                           improve=improve and not warm)
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
        return json.loads(out.stdout.strip().splitlines()[-1])

    row = run(False, repeat)
    row["interior_points"] = interior
    row["bytes_per_tet_warm"] = run(True, 1)["bytes_per_tet"]
    return row


def series(sizes, repeat: int = 3, improve: bool = False) -> list[dict]:
    rows = []
    print(f"{'triangles':>9} {'interior':>8} {'points':>8} {'tets':>9} {'missing':>7} {'left':>4} "
          f"{'valid':>5} {'Delaunay s':>10} {'recovery s':>10} {'us/face':>8} {'B/tet':>6} {'B/in-tet':>8} "
          f"{'B/tet warm':>10}")
    for size in sizes:
        for interior in (False, True):
            r = run_case(size, interior, repeat, improve)
            rows.append(r)
            print(f"{r['triangles']:>9} {str(interior):>8} {r['points']:>8} {r['tets']:>9} "
                  f"{r['missing']:>7} {r['left']:>4} {str(r['valid']):>5} {r['delaunay_seconds']:>10.3f} "
                  f"{r['recovery_seconds']:>10.3f} {r['us_per_missing_face']:>8.1f} {r['bytes_per_tet']:>6.0f} "
                  f"{r['bytes_per_input_tet']:>8.0f} {r['bytes_per_tet_warm']:>10.0f}")
    print_phases(rows)
    if improve:
        print_improvement(rows)
    return rows


PHASES = ("input_check", "setup", "faces", "regions", "validation")


def print_phases(rows: list[dict]) -> None:
    """µs per missing face in each phase of the best run (the report's timings)."""
    print(f"\nµs per missing face by phase\n{'triangles':>9} {'interior':>8} {'tets':>9} "
          + " ".join(f"{p:>11}" for p in PHASES) + f" {'total':>8}")
    for r in rows:
        per_face = 1e6 / max(r["missing"], 1)
        print(f"{r['triangles']:>9} {str(r['interior_points']):>8} {r['delaunay_tets']:>9} "
              + " ".join(f"{per_face * r['timings'][p]:>11.1f}" for p in PHASES)
              + f" {per_face * r['timings']['total']:>8.1f}")


def print_improvement(rows: list[dict]) -> None:
    """improve_quality on each recovered mesh: time, memory, worst element, slivers."""
    print(f"\nimprove_quality on the recovered mesh\n{'triangles':>9} {'interior':>8} {'tets':>9} "
          f"{'seconds':>8} {'x recovery':>10} {'B/tet':>6} {'worst before -> after':>23} "
          f"{'slivers before -> after':>24} {'valid':>5}")
    for r in rows:
        i = r["improvement"]
        print(f"{r['triangles']:>9} {str(r['interior_points']):>8} {r['tets']:>9} {i['seconds']:>8.2f} "
              f"{i['times_recovery']:>10.1f} {i['bytes_per_tet']:>6.0f} "
              f"{i['min_before']:>10.5f} -> {i['min_after']:>8.5f} "
              f"{i['slivers_before']:>11} -> {i['slivers_after']:>8} {str(i['valid']):>5}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[4, 5, 6, 7])
    parser.add_argument("--repeat", type=int, default=3, help="recovery runs per case (best time)")
    parser.add_argument("--improve", action="store_true",
                        help="also time improve_quality on each recovered mesh")
    parser.add_argument("--json")
    args = parser.parse_args()
    rows = series(args.sizes, args.repeat, args.improve)
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
