"""The ``lastresort`` command line: a thin layer over the Python API.

Exit status: 0 success; 1 the result is incomplete (``check``: faces or edges
missing, the surface has problems or the tet mesh is not conforming; ``recover``:
faces left unrecovered; ``improve``: the result does not validate);
2 bad usage; 3 bad input (file, surface or mesh, with the offending elements
named); 4 internal error.
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

from . import analysis, meshing
from .errors import InternalError, LastResortError
from .interior import auto_interior_points
from .io import (match_vertices, read_points, read_surface, read_tetmesh, require_writable,
                 tetmesh_format, unique_rows, write_tetmesh)
from .report import quality_summary, write_json
from .tetmesh import TetMesh

_DEFAULT_SAMPLE = Path(__file__).parent / "samples" / "folded_sphere.ply"

EXIT_OK, EXIT_INCOMPLETE, EXIT_USAGE, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3, 4


def main(argv=None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    if not hasattr(args, "run"):
        parser.print_help()
        return EXIT_USAGE
    try:
        return args.run(args)
    except InternalError as exc:
        _error(f"internal error (please report): {exc}")
        return EXIT_INTERNAL
    except LastResortError as exc:
        _error(str(exc), exc)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        _error("interrupted; no output was written")
        return 130


def _error(message: str, exc: LastResortError | None = None) -> None:
    print(f"lastresort: error: {message}", file=sys.stderr)
    if exc is not None and exc.elements:
        shown = ", ".join(str(list(e)) for e in exc.elements[:20])
        more = f" (+{len(exc.elements) - 20} more)" if len(exc.elements) > 20 else ""
        kind = _PLURAL.get(exc.element_kind, f"{exc.element_kind}s")
        print(f"lastresort: offending {kind}: {shown}{more}", file=sys.stderr)


_PLURAL = {"vertex": "vertices"}


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="lastresort",
        description="Boundary recovery and quality repair of tetrahedral meshes, adding no vertex.")
    sub = parser.add_subparsers(title="commands")

    p = sub.add_parser("tetrahedralize", help="Delaunay of a surface's vertices (+ interior points)",
                       description="Delaunay tetrahedralization of the surface's vertices, plus "
                       "interior points, covering their convex hull: the raw input for recovery. "
                       "Duplicate vertex positions are merged.")
    p.add_argument("surface", help="surface file pymeshlab reads (.ply .obj .off .stl ...)")
    p.add_argument("-o", "--output", required=True, help="tet mesh (.mesh .vtu .vtk .msh .node)")
    _interior_options(p)
    p.add_argument("--carve", action="store_true",
                   help="keep only the tets whose centroid is inside the surface (the paper's "
                   "preliminary carve, decided exactly): the input of 'recover --path carved'")
    p.set_defaults(run=_tetrahedralize)

    p = sub.add_parser("mesh", help="surface in, boundary-conforming tet mesh out (one step)",
                       description="Delaunay tetrahedralization of the surface's vertices (plus "
                       "interior points) and recovery of every surface triangle in it, in one "
                       "step: the same mesh as 'tetrahedralize' then 'recover', faster. Duplicate "
                       "vertex positions are merged; the output carries per-tet material ids.")
    p.add_argument("surface", help="surface file pymeshlab reads (.ply .obj .off .stl ...)")
    p.add_argument("-o", "--output", required=True, help="tet mesh (.mesh .vtu .vtk .msh .node)")
    p.add_argument("--report", metavar="R.json")
    _interior_options(p)
    _quality_options(p)
    _recovery_run_options(p)
    _improve_options(p)
    p.set_defaults(run=_mesh)

    p = sub.add_parser("check", help="what a tet mesh lacks of a surface",
                       description="Missing surface faces and edges, surface problems, "
                       "non-conforming tets (inverted, flat, overshared faces, overlaps) and "
                       "quality. Exit status 0 only when nothing is missing and no problem found.")
    p.add_argument("surface")
    p.add_argument("tetmesh")
    p.add_argument("--report", metavar="R.json", help="write the JSON report here")
    _quality_options(p)
    p.set_defaults(run=_check)

    p = sub.add_parser("recover", help="recover every missing surface face (LAST RESORT)",
                       description="Recovers every surface triangle as a mesh face without new "
                       "vertices. The output keeps the input points' coordinates and order and "
                       "carries per-tet material ids.")
    p.add_argument("surface")
    p.add_argument("tetmesh")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--report", metavar="R.json")
    p.add_argument("--path", choices=("auto", "hull", "carved"), default="auto",
                   help="hull: the mesh covers the convex hull (any Delaunay); carved: it is "
                   "already the volume inside the surface; auto: decided from the mesh")
    _quality_options(p)
    _recovery_run_options(p)
    _improve_options(p)
    p.set_defaults(run=_recover)

    p = sub.add_parser("improve", help="raise the worst elements (LAST RESORT cavity refills)",
                       description="Elements with quality <= threshold are re-meshed worst first "
                       "by the cavity search; surface triangles and material interfaces stay "
                       "faces; no vertex is added or moved.")
    p.add_argument("tetmesh")
    p.add_argument("--surface", help="the surface whose triangles must stay faces (and be checked)")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--report", metavar="R.json")
    p.add_argument("--threshold", type=float, default=0.3, help="η: elements at or below it are targets")
    p.add_argument("--measure", choices=analysis.QUALITY_MEASURES, default="volume_ratio")
    _run_options(p)
    p.set_defaults(run=_improve)

    p = sub.add_parser("demo", help="the main job on a bundled sample, into a folder",
                       description="Tetrahedralizes a bundled sample surface (with interior "
                       "points), checks it, recovers every missing face, and writes the repaired "
                       "mesh, a JSON report and a before/after picture into a folder.")
    p.add_argument("--sample", default=str(_DEFAULT_SAMPLE),
                   help="surface to use (default: the bundled folded_sphere.ply)")
    p.add_argument("--out", default="demo_out", help="output folder (default: demo_out)")
    p.set_defaults(run=_demo)
    return parser


def _interior_options(p) -> None:
    p.add_argument("--interior-points", metavar="FILE|auto",
                   help="extra points: a text file of x y z rows, any mesh file whose points are "
                   "used, or 'auto' for a seeded jittered lattice inside the surface at its mean "
                   "edge length, kept at least half a spacing away from the surface vertices")
    p.add_argument("--seed", type=int, default=0, help="seed of the insertion order and of 'auto'")


def _non_negative(kind):
    """argparse type: a number of `kind` that is finite and >= 0."""
    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
        if not math.isfinite(value) or value < 0:
            raise argparse.ArgumentTypeError(f"must be a finite number >= 0, got {text}")
        return value
    return parse


def _run_options(p) -> None:
    p.add_argument("--time-budget", type=_non_negative(float), default=0.0, metavar="SECONDS",
                   help="stop after this long and keep what is done (0: no limit; with a limit "
                   "the result depends on the machine's speed). With --improve, the "
                   "improvement gets the same budget")
    p.add_argument("--threads", type=_non_negative(int), default=0,
                   help="threads to use (0: every core); the result is the same for any count")


def _recovery_run_options(p) -> None:
    _run_options(p)
    p.add_argument("--allow-steiner", action="store_true",
                   help="opt-in: a cavity proven infeasible without new vertices may get one "
                   "point strictly inside it (never on the surface); every point added is "
                   "reported")


def _improve_options(p) -> None:
    p.add_argument("--improve", action="store_true",
                   help="then improve quality (see 'improve'); its threshold is --improve-threshold")
    p.add_argument("--improve-threshold", type=float, default=0.3)


def _quality_options(p) -> None:
    p.add_argument("--threshold", type=float, default=0.0,
                   help="quality threshold (count below it; tets built must exceed it)")
    p.add_argument("--measure", choices=analysis.QUALITY_MEASURES, default="volume_ratio")


class _Stages:
    """A tqdm bar over the stages of a long command, shown only on a terminal."""

    def __init__(self, names):
        from tqdm import tqdm

        self.names = list(names)
        self.bar = tqdm(total=len(self.names), desc=self.names[0], unit="stage", leave=False,
                        disable=not sys.stderr.isatty())

    def next(self) -> None:
        self.bar.update(1)
        if self.bar.n < len(self.names):
            self.bar.set_description(self.names[self.bar.n])

    def close(self) -> None:
        self.bar.update(len(self.names) - self.bar.n)
        self.bar.close()


def _check_outputs(args) -> None:
    """Refuses an unsupported or unwritable output before the work, so that a failing run
    writes nothing rather than the mesh without its report."""
    tetmesh_format(args.output)
    for path in (args.output, getattr(args, "report", None)):
        if path:
            require_writable(path)


def _surface_and_points(args):
    """The surface's triangles on the points to tetrahedralize: the surface vertices first
    (duplicate positions merged), then the interior points; and the number of the latter."""
    surface_points, triangles = read_surface(args.surface)
    interior = np.empty((0, 3))
    if args.interior_points == "auto":
        interior = auto_interior_points(surface_points, triangles, seed=args.seed)
    elif args.interior_points:
        interior = read_points(args.interior_points)
    points = unique_rows(np.concatenate([surface_points, interior]))
    return points, match_vertices(surface_points, points)[triangles], len(interior)


def _tetrahedralize(args) -> int:
    _check_outputs(args)
    points, surface, interior = _surface_and_points(args)
    tets = meshing.delaunay(points, seed=args.seed)
    if args.carve:
        tets = meshing.carve(points, tets, surface)
    write_tetmesh(args.output, TetMesh(points, tets))
    print(f"{len(points)} points ({interior} interior), {len(tets)} tets -> {args.output}")
    return EXIT_OK


def _mesh(args) -> int:
    _check_outputs(args)
    start = time.perf_counter()
    points, surface, interior = _surface_and_points(args)
    tets, materials, report = meshing.recover_delaunay(
        points, surface, seed=args.seed, threshold=args.threshold, measure=args.measure,
        time_budget=args.time_budget, threads=args.threads, allow_steiner=args.allow_steiner,
        improve=_improvement(args))
    report["interior_points"] = interior
    return _finish_recovery(args, tets, materials, report, start)


def _load_pair(surface_path: str, tetmesh_path: str):
    """The tet mesh and the surface's triangles re-indexed onto its points (exact match)."""
    surface_points, triangles = read_surface(surface_path)
    mesh = read_tetmesh(tetmesh_path)
    to_tet_point = match_vertices(surface_points, mesh.points)
    return mesh, to_tet_point[triangles]


def _check(args) -> int:
    if args.report:
        require_writable(args.report)
    mesh, surface = _load_pair(args.surface, args.tetmesh)
    missing = analysis.missing_faces(mesh.tets, surface)
    missing_e = analysis.missing_edges(mesh.tets, surface)
    problems = analysis.check_surface(mesh.points, surface)
    mesh_problems = _mesh_problems(mesh)
    stats = analysis.quality_stats(mesh.points, mesh.tets, args.measure, args.threshold)
    report = {
        "surface": str(args.surface),
        "tetmesh": str(args.tetmesh),
        "points": len(mesh.points),
        "tets": len(mesh.tets),
        "surface_triangles": len(surface),
        "missing_faces": int(len(missing)),
        "missing_edges": int(len(missing_e)),
        "missing_face_indices": missing.tolist(),
        "missing_edge_vertices": missing_e.tolist(),
        "surface_problems": problems.problems(),
        "interface_twins": problems.interface_twins.tolist(),
        "mesh_problems": mesh_problems,
        "quality": quality_summary(stats),
    }
    if args.report:
        write_json(args.report, report)
    print(f"{len(surface)} surface triangles: {len(missing)} missing faces, {len(missing_e)} "
          f"missing edges; {len(mesh.tets)} tets, {args.measure} min {stats['min']:.4f} mean "
          f"{stats['mean']:.4f}, {stats['below_threshold']} <= {args.threshold}")
    if len(problems.interface_twins):
        print(f"{len(problems.interface_twins)} triangles given twice in opposite orientations "
              "(each material's own surface): taken as one interface triangle each")
    for what, found in (("surface", report["surface_problems"]), ("mesh", mesh_problems)):
        for kind, items in found.items():
            more = f" (+{len(items) - 10} more)" if len(items) > 10 else ""
            print(f"{what} problem: {len(items)} {kind.replace('_', ' ')}: "
                  f"{', '.join(str(i) for i in items[:10])}{more}")
    complete = (len(missing) == 0 and len(missing_e) == 0 and not report["surface_problems"]
                and not mesh_problems)
    return EXIT_OK if complete else EXIT_INCOMPLETE


def _mesh_problems(mesh: TetMesh) -> dict:
    """What makes the tet mesh non-conforming, naming the elements (the exact validator,
    without a surface): inverted or flat tets, faces in three tets or shared with one
    orientation, parts lying over others or folding over themselves."""
    report = analysis.validate(mesh.points, mesh.tets).as_dict()
    return {k: v for k, v in report.items() if k not in ("valid", "summary") and len(v)}


def _recover(args) -> int:
    _check_outputs(args)
    start = time.perf_counter()
    mesh, surface = _load_pair(args.surface, args.tetmesh)
    tets, materials, report = meshing.recover_boundary(
        mesh.points, mesh.tets, surface, None if np.all(mesh.materials == 0) else mesh.materials,
        path=args.path, threshold=args.threshold, measure=args.measure,
        time_budget=args.time_budget, threads=args.threads, allow_steiner=args.allow_steiner,
        improve=_improvement(args))
    return _finish_recovery(args, tets, materials, report, start)


def _improvement(args):
    """--improve as recover_*'s ``improve``: the improvement runs in the recovery's call
    (its report under "improvement"; quality_after and valid are the improved mesh's)."""
    if not args.improve:
        return None
    return {"threshold": args.improve_threshold, "measure": args.measure,
            "time_budget": args.time_budget}


def _finish_recovery(args, tets, materials, report, start) -> int:
    """recover's and mesh's last steps: the output and the report."""
    points = report.pop("points")
    write_tetmesh(args.output, TetMesh(points, tets, materials))
    report["seconds"] = time.perf_counter() - start
    if args.report:
        write_json(args.report, report)
    print(f"path {report['path']}: {report['missing_faces_before']} missing faces, "
          f"{report['recovered_faces']} recovered, {report['missing_faces_after']} left, "
          f"{report['steiner_points']} Steiner points, valid={report['valid']} -> {args.output}")
    if report["reversed_faces"]:
        print(f"note: {len(report['reversed_faces'])} surface triangles form shells oriented "
              f"inward; they were reversed (first: {report['reversed_faces'][:5]})")
    for u in report["unrecovered"]:
        print(f"unrecovered face {u['index']} {u['face']}: {u['reason']}")
    return EXIT_OK if report["missing_faces_after"] == 0 and report["valid"] else EXIT_INCOMPLETE


def _improve(args) -> int:
    _check_outputs(args)
    start = time.perf_counter()
    if args.surface:
        mesh, surface = _load_pair(args.surface, args.tetmesh)
    else:
        mesh, surface = read_tetmesh(args.tetmesh), None
    tets, materials, report = meshing.improve_quality(mesh.points, mesh.tets, surface, mesh.materials,
                                                      threshold=args.threshold, measure=args.measure,
                                                      time_budget=args.time_budget,
                                                      threads=args.threads)
    write_tetmesh(args.output, TetMesh(mesh.points, tets, materials))
    report["seconds"] = time.perf_counter() - start
    if args.report:
        write_json(args.report, report)
    b, a = report["quality_before"], report["quality_after"]
    print(f"improved {report['improved_elements']} elements: {args.measure} min {b['min']:.4f} -> "
          f"{a['min']:.4f}, mean {b['mean']:.4f} -> {a['mean']:.4f}, slivers "
          f"{report['slivers_before']} -> {report['slivers_after']}, valid={report['valid']} -> {args.output}")
    left = report["unimproved"]
    if left:
        on_surface = sum(u["on_surface"] for u in left)
        print(f"{len(left)} elements left at or below {args.threshold}; {on_surface} of them have all four "
              "vertices on the surface (interior points would give them room)")
    if not report["valid"]:
        # Say why, naming the elements (e.g. an open --surface leaves boundary faces unmatched).
        verdict = analysis.validate(mesh.points, tets, surface, materials)
        print(f"lastresort: the result does not validate: {verdict.summary}", file=sys.stderr)
    return EXIT_OK if report["valid"] else EXIT_INCOMPLETE


def _demo(args) -> int:
    from .plots import plot_recovery

    out = Path(args.out)
    start = time.perf_counter()
    stages = _Stages(["read", "tetrahedralize", "recover", "improve", "write"])
    surface_points, triangles = read_surface(args.sample)
    interior = auto_interior_points(surface_points, triangles)
    points = unique_rows(np.concatenate([surface_points, interior]))
    surface = match_vertices(surface_points, points)[triangles]
    stages.next()
    raw = meshing.delaunay(points)
    write_tetmesh(out / "delaunay.mesh", TetMesh(points, raw))
    missing = analysis.missing_faces(raw, surface)
    stages.next()
    recovered, materials, report = meshing.recover_boundary(points, raw, surface)
    report.pop("points")
    stages.next()
    tets, materials, improvement = meshing.improve_quality(points, recovered, surface, materials)
    report["improvement"] = improvement
    stages.next()
    result = TetMesh(points, tets, materials)
    write_tetmesh(out / "recovered.mesh", result)
    write_tetmesh(out / "recovered.vtu", result)
    report["seconds"] = time.perf_counter() - start
    report["sample"] = str(args.sample)
    report["interior_points"] = int(len(interior))
    write_json(out / "report.json", report)
    plot_recovery(out / "recovery.png", points, surface, missing,
                  analysis.tet_quality(points, recovered), analysis.tet_quality(points, tets),
                  analysis.missing_faces(tets, surface), labels=("recovered", "improved"),
                  title=f"{Path(args.sample).name}: LAST RESORT boundary recovery, no new vertex")
    stages.close()
    q, qi = report["quality_after"], improvement["quality_after"]
    print(f"{Path(args.sample).name}: {len(triangles)} surface triangles, {len(points)} points "
          f"({len(interior)} interior)")
    print(f"Delaunay: {len(raw)} tets, {len(missing)} surface triangles missing")
    print(f"recovered {report['recovered_faces']}, left {report['missing_faces_after']}, "
          f"Steiner points {report['steiner_points']}, valid {report['valid']}; "
          f"{len(recovered)} tets inside, volume ratio min {q['min']:.3f} mean {q['mean']:.3f}")
    print(f"improved {improvement['improved_elements']} elements: volume ratio min {qi['min']:.3f} "
          f"mean {qi['mean']:.3f}, slivers {improvement['slivers_before']} -> "
          f"{improvement['slivers_after']}, valid {improvement['valid']}")
    print(f"wrote {out}/: delaunay.mesh recovered.mesh recovered.vtu report.json recovery.png "
          f"({report['seconds']:.2f} s)")
    ok = report["missing_faces_after"] == 0 and report["valid"] and improvement["valid"]
    return EXIT_OK if ok else EXIT_INCOMPLETE


if __name__ == "__main__":
    sys.exit(main())
