"""Making and repairing tet meshes: Delaunay, the LAST RESORT cavity fill, boundary recovery."""
from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from . import _core
from ._arrays import as_indices, as_materials, as_points, as_surface, as_tets
from .errors import InputError

__all__ = ["delaunay", "CavityFill", "fill_cavity", "RecoveryResult", "recover_boundary", "carve",
           "ImproveResult", "improve_quality"]


def delaunay(points, seed: int = 0, return_duplicates: bool = False):
    """Delaunay tetrahedralization of a point set, with exact predicates.

    Parameters
    ----------
    points : (n, 3) float array
    seed : int
        Seed of the randomized insertion order; the output depends only on the
        points and the seed.
    return_duplicates : bool
        Also return the (k, 2) array of (duplicate, kept) point index pairs:
        points whose coordinates repeat an earlier point are not used.

    Returns
    -------
    tets : (m, 4) int32 array
        Positively oriented tets covering the convex hull; every distinct point is
        a vertex. Ties (cospherical points) are broken by a symbolic perturbation.
    duplicates : (k, 2) int32 array, only with ``return_duplicates``
    """
    points = as_points(points)
    tets, duplicates = _core.delaunay(points, int(seed))
    return (tets, duplicates) if return_duplicates else tets


@dataclass(frozen=True)
class CavityFill:
    """The result of ``fill_cavity``.

    status : "optimal" (worst then mean quality proven best), "feasible" (a fill,
        budget ended before optimality was proven), "infeasible" (proven: no fill
        above the threshold with these vertices), "budget" (no fill found in budget).
    dead_faces : (k, 3) int array, k <= 1. When "infeasible" was proven before any
        tet was placed: a cavity face that no valid tet can take, oriented outward
        from the side that cannot be filled (a shell triangle as given). Growing
        the cavity across it is the cheapest next try.
    """

    status: str
    tets: np.ndarray
    min_quality: float
    mean_quality: float
    nodes: int
    dead_faces: np.ndarray

    @property
    def filled(self) -> bool:
        return self.status in ("optimal", "feasible")


def _seed(order_seed) -> int:
    seed = int(order_seed)
    if not 0 <= seed < 2 ** 64:
        raise InputError(f"order_seed must be in [0, 2**64), got {order_seed}")
    return seed


def fill_cavity(points, shell, constraints=None, free_points=None, threshold: float = 0.0,
                budget: int | None = None, measure: str = "volume_ratio",
                time_budget: float | None = None, optimize: bool = True, fail_first: bool = True,
                transposition_table: bool = True, probes: bool = True,
                top_probes: bool = True, order_seed: int = 0) -> CavityFill:
    """Fills a closed cavity with tetrahedra on its own vertices (LAST RESORT).

    Parameters
    ----------
    points : (n, 3) float array
        Coordinates; the other arrays index into it.
    shell : (f, 3) int array
        The cavity's closed boundary, triangles oriented outward.
    constraints : (c, 3) int array, optional
        Triangles inside the cavity that must become faces (one tet on each side).
    free_points : (p,) int array, optional
        Points strictly inside the cavity that must be used as vertices.
    threshold : float
        Only tets with quality strictly above this are used (the paper's η).
    budget : int, optional
        Search nodes (tets placed) before giving up; default 200000. 0: unlimited.
    measure : str
        Quality measure, see ``tet_quality``.
    time_budget : float, optional
        Seconds; makes the result depend on machine speed (the node budget does not).
    optimize, fail_first, transposition_table, probes, top_probes : bool
        Keep improving after the first fill (branch and bound); expand the face with
        fewest candidates first (the paper's rule); remember dead fronts; when branch
        and bound is slow, halve the gap to the upper bound by decision searches;
        ``top_probes`` (with ``probes``): before any fill, search with the bound near
        the upper bound (the worst face's best tet: a cavity's optimum is typically
        close to it) instead of halving the gap later.
    order_seed : int
        0: each face's candidates best quality first. Otherwise, with ``optimize=False``
        (any fill will do), a pseudo-random order from this seed: restarts with other
        seeds explore other parts of the search (the recovery's largest budgets do so).
    """
    points = as_points(points)
    n = len(points)
    shell = as_surface(shell, n)
    constraints = as_indices(np.empty((0, 3)) if constraints is None else constraints, 3,
                             "constraints", n)
    free = as_indices(np.empty(0) if free_points is None else free_points, None, "free_points", n,
                      kind="vertex")
    result = _core.fill_cavity(points, shell, constraints, free, float(threshold), measure,
                               200000 if budget is None else int(budget),
                               0.0 if time_budget is None else float(time_budget),
                               bool(optimize), bool(fail_first), bool(transposition_table),
                               bool(probes), bool(top_probes), _seed(order_seed))
    return CavityFill(**result)


class RecoveryResult(NamedTuple):
    """``recover_boundary``'s result; unpacks as ``tets, materials, report``."""

    tets: np.ndarray
    materials: np.ndarray
    report: dict


def recover_boundary(points, tets, surface, materials=None, path: str = "auto",
                     threshold: float = 0.0, measure: str = "volume_ratio",
                     cavity_budget: int = 100000, max_growth: int = 3, total_budget: int = 0,
                     time_budget: float = 0.0, allow_steiner: bool = False,
                     optimize: bool = False, threads: int = 0,
                     improve: bool | dict = False) -> RecoveryResult:
    """Recovers every surface triangle as a face of the tet mesh, adding no vertex.

    Parameters
    ----------
    points : (n, 3) float array
    tets : (m, 4) int array
        A tet mesh over ``points``: a Delaunay covering the convex hull ("hull"
        path) or a mesh of the volume inside the surface ("carved" path).
    surface : (f, 3) int array
        Closed shells, outward oriented; material interfaces listed once, or
        each material's own closed surface (an interface triangle then comes
        twice, in opposite orientations: taken as one, both copies reported).
    materials : (m,) int array, optional
        Input material ids; regions of the output take their majority id.
    path : {"auto", "hull", "carved"}
    threshold : float
        Quality floor for the tets the cavity search builds.
    cavity_budget, max_growth, total_budget, time_budget
        Search nodes per cavity, layers a failed cavity may grow, nodes for the
        whole run (0: unlimited) and seconds (0: unlimited). On exhaustion the
        faces recovered so far are kept.
    allow_steiner : bool
        Opt-in: a cavity proven infeasible may get one point strictly inside it.
    optimize : bool
        Search each cavity for its best fill (worst, then mean quality) rather than
        the first valid one; slower. ``improve_quality`` afterwards is the usual way.
    threads : int
        Threads searching the cavities of far-apart faces at once (0: every
        core). The result is the same for every thread count.
    improve : bool or dict
        Then raise the recovered mesh's quality in the same call: ``True``, or a
        dict of ``improve_quality``'s options (``threshold``, ``time_budget``, ...;
        ``threads`` defaults to this call's). The same mesh as ``improve_quality``
        on the result, in less time: the recovery has just validated the mesh,
        so it is not checked again.

    Returns
    -------
    RecoveryResult
        ``tets`` (k, 4) int32, ``materials`` (k,) int32 and ``report``: a dict
        with ``path``, ``missing_faces_before``, ``missing_faces_after``,
        ``recovered_faces``, ``steiner_points``, ``valid``, ``unrecovered`` (list of
        ``{face: [i, j, k], index, reason}``), ``reversed_faces`` (indices of the
        triangles of shells given inward oriented, which were reversed),
        ``quality_before``, ``quality_after``, ``cavities`` (cavity searches run),
        ``flips`` (smallest cavities, 2-3 and 3-2 flips, refilled without a search),
        ``nodes`` (search nodes),
        ``timings`` (seconds per phase: ``delaunay`` (``recover_delaunay`` only),
        ``input_check``, ``setup``, ``faces`` (the missing faces' cavities),
        ``regions``, ``validation``, ``improvement``, and ``total``),
        ``points`` (the output points; equal to the input unless Steiner points were allowed).
        With ``improve``: the tets and materials are the improved ones,
        ``quality_after`` and ``valid`` are theirs, and ``improvement`` is
        ``improve_quality``'s report (its ``quality_before`` is the recovered mesh's).
    """
    points = as_points(points)
    tets = as_tets(tets, len(points))
    surface = as_surface(surface, len(points))
    material_ids = as_materials(materials, len(tets))
    out = _core.recover_boundary(points, tets, surface, material_ids, _recovery_options(
        path, threshold, measure, cavity_budget, max_growth, total_budget, time_budget,
        allow_steiner, optimize, threads, improve))
    return _recovery_result(out)


def _recovery_result(out: dict) -> RecoveryResult:
    """The binding's dict as the RecoveryResult of recover_boundary and recover_delaunay."""
    new_points = out.pop("points")
    new_tets = out.pop("tets")
    new_materials = out.pop("materials")
    report = {
        "path": out["path"],
        "missing_faces_before": out["missing_faces_before"],
        "missing_faces_after": out["missing_faces_after"],
        "recovered_faces": out["recovered_faces"],
        "steiner_points": out["steiner_points"],
        "valid": out["valid"],
        "unrecovered": [{"face": list(u["vertices"]), "index": u["face"], "reason": u["reason"],
                         "intersecting_faces": u["intersecting_faces"]} for u in out["unrecovered"]],
        "quality_before": _summary(out["quality_before"]),
        "quality_after": _summary(out["quality_after"]),
        "reversed_faces": out["reversed_faces"].tolist(),
        "cavities": out["cavities"],
        "flips": out["flips"],
        "nodes": out["nodes"],
        "timings": dict(out["timings"]),
        "points": new_points,
    }
    if "improvement" in out:
        report["improvement"] = _improve_report(out["improvement"])
    return RecoveryResult(new_tets, new_materials, report)


def recover_delaunay(points, surface, seed: int = 0, path: str = "auto", threshold: float = 0.0,
                     measure: str = "volume_ratio", cavity_budget: int = 100000, max_growth: int = 3,
                     total_budget: int = 0, time_budget: float = 0.0, allow_steiner: bool = False,
                     optimize: bool = False, threads: int = 0,
                     improve: bool | dict = False) -> RecoveryResult:
    """Delaunay tetrahedralization of ``points`` and recovery of ``surface`` in it, in one call.

    The same result as ``recover_boundary(points, delaunay(points, seed), surface, ...)``,
    in less time: the triangulation is valid by construction and knows its
    adjacency, so the input mesh is not checked again, and surface triangles that
    are already faces of it are not tested for crossings with each other (faces of
    one valid mesh meet only where they share). The output is validated as always.

    Parameters
    ----------
    points : (n, 3) float array
        The surface's vertices and any interior points.
    surface : (f, 3) int array
        Closed shells, outward oriented; material interfaces listed once, or
        each material's own closed surface (an interface triangle then comes
        twice, in opposite orientations: taken as one, both copies reported).
    seed : int
        The Delaunay insertion order's seed (see ``delaunay``).
    path, threshold, measure, cavity_budget, max_growth, total_budget, time_budget, allow_steiner,
    optimize, threads, improve
        As for ``recover_boundary``.

    Returns
    -------
    RecoveryResult
        As ``recover_boundary``'s; regions are numbered 1, 2, ...
    """
    points = as_points(points)
    surface = as_surface(surface, len(points))
    out = _core.recover_delaunay(points, surface, int(seed), _recovery_options(
        path, threshold, measure, cavity_budget, max_growth, total_budget, time_budget,
        allow_steiner, optimize, threads, improve))
    return _recovery_result(out)


def carve(points, tets, surface) -> np.ndarray:
    """The paper's preliminary carve: the tets whose centroid is inside the surface.

    The inclusion test is exact: a point exactly inside each tet stands for its
    centroid (which doubles cannot represent) and exact rays count signed
    crossings of the surface (nested shells and interfaces given once work).
    The result is the input of the "carved" recovery path.

    Returns
    -------
    (k, 4) int32 array: the kept tets, in input order.
    """
    points = as_points(points)
    tets = as_tets(tets, len(points))
    surface = as_surface(surface, len(points))
    return _core.carve_by_centroid(points, tets, surface)


class ImproveResult(NamedTuple):
    """``improve_quality``'s result; unpacks as ``tets, materials, report``."""

    tets: np.ndarray
    materials: np.ndarray
    report: dict


def improve_quality(points, tets, surface=None, materials=None, threshold: float = 0.3,
                    measure: str = "volume_ratio", cavity_budget: int = 2000, max_passes: int = 3,
                    total_budget: int = 0, time_budget: float = 0.0, grow: int = 0,
                    star_threshold: float = 0.05, star_floor: float = 0.05,
                    threads: int = 0) -> ImproveResult:
    """Raises the worst elements by LAST RESORT cavity refills, adding or moving no vertex.

    Elements with quality <= ``threshold`` are processed worst first: a cavity
    around the element (its face neighbours, then one more layer, then, for
    elements at or below ``star_threshold``, the paper's cavity of every tet
    sharing a vertex with it, grown by ``grow`` layers) is carved out and
    refilled by the search that maximizes the worst quality; a refill is kept
    only when the cavity's worst element strictly improves (and, when its mean
    drops, it adds no sliver; the paper's cavity, only when every new element
    is above ``star_floor``). Surface triangles and material interfaces are
    kept as faces. Sweeps with the two small cavities come before any pass with
    the paper's cavity, and a refill's own poor tets join the pass they were made
    in, so a run cut short by ``time_budget`` has raised the worst elements most.

    Parameters
    ----------
    points : (n, 3) float array
    tets : (m, 4) int array
    surface : (f, 3) int array, optional
        Θ: its triangles stay faces; the validator checks the result against it.
    materials : (m,) int array, optional
        Cavities never cross a material interface.
    threshold : float
        The paper's η_e.
    measure : str
        See ``tet_quality``.
    cavity_budget, max_passes, total_budget, time_budget, grow
        Search nodes per cavity, passes over the targets, nodes for the run (0:
        unlimited), seconds (0: unlimited), cavity growth in layers.
    star_threshold : float
        Elements at or below it also get the paper's (larger, slower) cavity;
        the default 0.05 is the sliver level. ``threshold`` gives it to all.
    star_floor : float
        The paper's cavity is refilled only when every new element is above this
        too (default: the sliver level), so that it removes a sliver rather than
        trading it for several slightly better ones; this keeps its searches short.
        0 accepts any strictly better worst element.
    threads : int
        Threads searching the cavities of far-apart elements at once (0: every
        core). The result is the same for every thread count.

    Returns
    -------
    ImproveResult
        ``tets``, ``materials`` and ``report``: ``improved_elements``,
        ``unimproved`` (list of ``{tet, quality, reason, on_surface}``: ``on_surface``
        when all four vertices are surface vertices, so that no interior vertex is
        there to reconnect to), ``quality_before``,
        ``quality_after``, ``slivers_before``, ``slivers_after``, ``valid``,
        ``cavities``, ``nodes``.
    """
    points = as_points(points)
    tets = as_tets(tets, len(points))
    surface = as_surface(np.empty((0, 3), np.int32) if surface is None else surface, len(points))
    material_ids = as_materials(materials, len(tets))
    options = _improve_options(threshold, measure, cavity_budget, max_passes, total_budget,
                               time_budget, grow, star_threshold, star_floor, threads)
    out = _core.improve_quality(points, tets, surface, material_ids, options)
    report = _improve_report(out)
    new_materials = out["materials"] if len(out["materials"]) else np.zeros(len(out["tets"]), np.int32)
    return ImproveResult(out["tets"], new_materials, report)


def _improve_report(out: dict) -> dict:
    """The binding's improvement dict as improve_quality's report."""
    before, after = out["quality_before"], out["quality_after"]
    return {
        "improved_elements": out["improved_elements"],
        "unimproved": [{"tet": tet, "quality": quality, "reason": out["reasons"][why],
                        "on_surface": bool(on_surface)}
                       for tet, quality, why, on_surface in zip(
                           out["unimproved_tets"].tolist(), out["unimproved_quality"].tolist(),
                           out["unimproved_reason"].tolist(),
                           out["unimproved_on_surface"].tolist())],
        "quality_before": _summary(before),
        "quality_after": _summary(after),
        "slivers_before": before["slivers"],
        "slivers_after": after["slivers"],
        "valid": out["valid"],
        "cavities": out["cavities"],
        "nodes": out["nodes"],
        "seconds": out["seconds"],
    }


def _improve_options(threshold, measure, cavity_budget, max_passes, total_budget, time_budget,
                     grow, star_threshold, star_floor, threads) -> dict:
    """improve_quality's options as the binding's dict."""
    return {"threshold": float(threshold), "measure": measure, "cavity_budget": int(cavity_budget),
            "max_passes": int(max_passes), "total_budget": int(total_budget),
            "time_budget": float(time_budget), "grow": int(grow),
            "star_threshold": float(star_threshold), "star_floor": float(star_floor),
            "threads": int(threads)}


def _improve_request(improve, threads: int):
    """recover_*'s ``improve`` as the binding's improvement options, or None."""
    if improve is None or improve is False:
        return None
    import inspect

    defaults = {name: p.default for name, p in inspect.signature(improve_quality).parameters.items()
                if p.default is not inspect.Parameter.empty and name not in ("surface", "materials")}
    given = {} if improve is True else dict(improve)
    unknown = sorted(set(given) - set(defaults))
    if unknown:
        raise TypeError(f"improve: unknown improve_quality options {unknown}; "
                        f"known: {sorted(defaults)}")
    return _improve_options(**{**defaults, "threads": int(threads), **given})


def _recovery_options(path, threshold, measure, cavity_budget, max_growth, total_budget,
                      time_budget, allow_steiner, optimize, threads, improve) -> dict:
    """recover_boundary's and recover_delaunay's options as the binding's dict."""
    return {"path": path, "threshold": float(threshold), "measure": measure,
            "cavity_budget": int(cavity_budget), "max_growth": int(max_growth),
            "total_budget": int(total_budget), "time_budget": float(time_budget),
            "allow_steiner": bool(allow_steiner), "optimize": bool(optimize),
            "threads": int(threads), "improve": _improve_request(improve, threads)}


def _summary(stats: dict) -> dict:
    return {k: stats[k] for k in ("measure", "min", "mean", "below_threshold", "slivers",
                                  "min_dihedral_deg", "max_dihedral_deg")}
