"""The LAST RESORT cavity search on cavities cut from real meshes, fail-first, the
transposition table, the top probes and all probes on and off, in one run.

    python bench/cavity.py [--per-kind 150] [--json out.json]

Cavities (as the paper carves them) from Delaunay meshes of the sample surfaces
with interior points: the ball of a vertex, of an edge, of a poor tet (all tets
sharing a vertex with it), the union of the balls of a triangle's three
vertices, and a poor tet's ball grown by a layer of face neighbours (the
improvement's cavity with grow=1; these make the 140-200 face group). Their
shells are the cavities' boundaries; vertices strictly inside are free points
that must be used. Grouped by shell faces; prints median and p99 time and nodes
per group, per configuration.
"""
from __future__ import annotations

import argparse
import json
import time

import numpy as np

from inputs import folded_surface

CONFIGS = {"paper+bnb+tt": dict(fail_first=True, transposition_table=True),
           "no fail-first": dict(fail_first=False, transposition_table=True),
           "no table": dict(fail_first=True, transposition_table=False),
           "no top probes": dict(top_probes=False),
           "no probes": dict(probes=False)}
GROUPS = [(4, 20), (20, 40), (40, 80), (80, 140), (140, 201)]


def cavities(points, tets, per_kind: int, rng):
    """(kind, shell, free points) triples, a few hundred, deterministic for the rng."""
    import lastresort

    incident = [[] for _ in range(len(points))]
    for t, tet in enumerate(tets.tolist()):
        for v in tet:
            incident[v].append(t)

    def cavity(chosen):
        """The shell of the tets `chosen` and the vertices strictly inside it."""
        sub = tets[sorted(chosen)]
        shell, _ = lastresort.boundary_faces(sub)
        return shell, np.setdiff1d(np.unique(sub), np.unique(shell))

    def ball(vertices):
        return cavity({t for v in vertices for t in incident[v]})

    face_tets = {}
    for t, tet in enumerate(tets.tolist()):
        for k in range(4):
            face_tets.setdefault(tuple(sorted(tet[:k] + tet[k + 1:])), []).append(t)

    def grown(vertices):
        """The ball of `vertices` and one layer of face neighbours (improvement's grow=1)."""
        chosen = {t for v in vertices for t in incident[v]}
        return cavity(chosen | {n for t in chosen for k in range(4)
                                for n in face_tets[tuple(sorted(np.delete(tets[t], k).tolist()))]})

    q = lastresort.tet_quality(points, tets)
    poor = np.argsort(q)[:per_kind]
    for v in rng.choice(len(points), per_kind, replace=False):
        yield ("vertex", *ball([v]))
    for t in rng.choice(len(tets), per_kind, replace=False):
        a, b = tets[t][:2]
        yield ("edge", *ball([a, b]))
    for t in poor:
        yield ("poor tet", *ball(tets[t]))
    for t in rng.choice(len(tets), per_kind, replace=False):
        yield ("triangle", *ball(tets[t][:3]))
    for t in poor:
        yield ("grown poor tet", *grown(tets[t]))


def _manifold(shell) -> bool:
    """Unions of balls can pinch (an edge in four shell faces); such shells are not cavities."""
    edges = np.sort(np.concatenate([shell[:, [0, 1]], shell[:, [1, 2]], shell[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    return bool(np.all(counts == 2))


def main() -> None:
    import lastresort
    from lastresort.interior import auto_interior_points

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-kind", type=int, default=150)
    parser.add_argument("--budget", type=int, default=20000, help="search nodes per cavity")
    parser.add_argument("--json")
    args = parser.parse_args()

    surface_points, triangles = folded_surface(3)
    interior = auto_interior_points(surface_points, triangles, seed=1)
    points = np.concatenate([surface_points, interior])
    tets = lastresort.delaunay(points)
    rng = np.random.default_rng(5)
    work = [c for c in cavities(points, tets, args.per_kind, rng)
            if len(c[1]) <= 200 and _manifold(c[1])]
    print(f"{len(work)} cavities from a Delaunay mesh of {len(points)} points ({len(tets)} tets)")

    results = {name: [] for name in CONFIGS}
    for name, options in CONFIGS.items():
        for kind, shell, free in work:
            start = time.perf_counter()
            fill = lastresort.fill_cavity(points, shell, free_points=free, budget=args.budget, **options)
            seconds = time.perf_counter() - start
            results[name].append({"kind": kind, "faces": len(shell), "points": len(np.unique(shell)) + len(free),
                                  "seconds": seconds, "nodes": fill.nodes, "status": fill.status,
                                  "min_quality": fill.min_quality})

    print(f"{'shell faces':>12} {'n':>4} {'max pts':>7} | " + " | ".join(
        f"{name:^38}" for name in CONFIGS))
    print(f"{'':>12} {'':>4} {'':>7} | " + " | ".join(
        f"{'med ms':>8} {'p99 ms':>8} {'med nodes':>9} {'unsolved':>8}" for _ in CONFIGS))
    for lo, hi in GROUPS:
        cells = []
        for name in CONFIGS:
            group = [r for r in results[name] if lo <= r["faces"] < hi]
            if not group:
                cells.append(f"{'-':>8} {'-':>8} {'-':>9} {'-':>8}")
                continue
            ms = np.array([r["seconds"] for r in group]) * 1e3
            nodes = np.array([r["nodes"] for r in group])
            unsolved = sum(r["status"] not in ("optimal", "feasible") for r in group)
            cells.append(f"{np.median(ms):>8.3f} {np.percentile(ms, 99):>8.3f} {np.median(nodes):>9.0f} {unsolved:>8}")
        group0 = [r for r in results["paper+bnb+tt"] if lo <= r["faces"] < hi]
        max_points = max((r["points"] for r in group0), default=0)
        print(f"{f'{lo}-{hi - 1}':>12} {len(group0):>4} {max_points:>7} | " + " | ".join(cells))
    small = [r for r in results["paper+bnb+tt"] if r["points"] <= 40]
    if small:
        ms = np.array([r["seconds"] for r in small]) * 1e3
        print(f"cavities of <= 40 points: {len(small)}, median {np.median(ms):.3f} ms, "
              f"p99 {np.percentile(ms, 99):.3f} ms (targets: 1 ms, 20 ms)")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)


if __name__ == "__main__":
    main()
