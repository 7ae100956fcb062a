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
    points, shell = read_surface(samples / "folded_sphere_small.ply")
    # A vertex star of the small folded sphere's Delaunay mesh: a real cavity.
    tets = lastresort.delaunay(points)
    star = tets[np.any(tets == 7, axis=1)]
    shell_of_star, _ = lastresort.boundary_faces(star)
    free = np.setdiff1d(np.unique(star), np.unique(shell_of_star))
    for seed in (0, 1, 2):
        fill = lastresort.fill_cavity(points, shell_of_star, free_points=free, optimize=False,
                                      order_seed=seed)
        again = lastresort.fill_cavity(points, shell_of_star, free_points=free, optimize=False,
                                       order_seed=seed)
        assert fill.filled
        assert np.array_equal(fill.tets, again.tets) and fill.nodes == again.nodes
        assert lastresort.validate(points, fill.tets, shell_of_star).valid
    with pytest.raises(ValueError, match="order_seed"):
        lastresort.fill_cavity(points, shell_of_star, order_seed=-1)
