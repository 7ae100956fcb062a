"""fill_cavity from Python: the result's fields, the face named by a proof at the root, seeded orders."""
import numpy as np
import pytest

import lastresort
from conftest import read_surface


def test_schonhardt_prism_names_a_shell_face_no_tet_can_take(samples):
    points, shell = read_surface(samples / "schonhardt.ply")
    fill = lastresort.fill_cavity(points, shell)
    assert fill.status == "infeasible"
    assert fill.tets.shape == (0, 4)
    assert fill.dead_faces.shape == (1, 3)
    dead = fill.dead_faces[0].tolist()
    rotations = {tuple(np.roll(row, k).tolist()) for row in shell for k in range(3)}
    assert tuple(dead) in rotations  # a shell triangle, as given (outward)


def test_a_filled_cavity_names_no_dead_face(samples):
    points, shell = read_surface(samples / "schonhardt.ply")
    centre = points.mean(axis=0)
    fill = lastresort.fill_cavity(np.vstack([points, centre]), shell, free_points=[len(points)])
    assert fill.filled
    assert fill.dead_faces.shape == (0, 3)
    assert lastresort.validate(np.vstack([points, centre]), fill.tets, shell).valid


def test_seeded_orders_fill_validly_and_repeat(samples):
    points, _ = read_surface(samples / "folded_sphere_small.ply")
    # Vertex stars of the small folded sphere's Delaunay mesh: real cavities.
    tets = lastresort.delaunay(points)
    differing = 0
    for vertex in (7, 42):
        star = tets[np.any(tets == vertex, axis=1)]
        shell, _ = lastresort.boundary_faces(star)
        free = np.setdiff1d(np.unique(star), np.unique(shell))
        fills = {}
        for seed in (0, 1, 2):
            fill = lastresort.fill_cavity(points, shell, free_points=free, optimize=False,
                                          order_seed=seed)
            again = lastresort.fill_cavity(points, shell, free_points=free, optimize=False,
                                           order_seed=seed)
            assert fill.filled
            assert np.array_equal(fill.tets, again.tets) and fill.nodes == again.nodes
            assert lastresort.validate(points, fill.tets, shell).valid
            fills[seed] = fill.tets
        # Another order finds another fill (else restarts would repeat the search).
        differing += sum(not np.array_equal(fills[0], fills[seed]) for seed in (1, 2))
    assert differing > 0
    with pytest.raises(ValueError, match="order_seed"):
        lastresort.fill_cavity(points, shell, order_seed=-1)


def test_top_probes_keep_the_optimum_in_fewer_nodes(samples):
    points, _ = read_surface(samples / "folded_sphere_small.ply")
    tets = lastresort.delaunay(points)
    nodes = {True: 0, False: 0}
    for vertex in range(0, len(points), max(1, len(points) // 12)):
        star = tets[np.any(tets == vertex, axis=1)]
        shell, _ = lastresort.boundary_faces(star)
        free = np.setdiff1d(np.unique(star), np.unique(shell))
        fills = {top: lastresort.fill_cavity(points, shell, free_points=free, top_probes=top)
                 for top in (True, False)}
        for top, fill in fills.items():
            assert fill.status == "optimal"
            assert lastresort.validate(points, fill.tets, shell).valid
            nodes[top] += fill.nodes
        assert fills[True].min_quality == fills[False].min_quality
    assert nodes[True] < nodes[False]
