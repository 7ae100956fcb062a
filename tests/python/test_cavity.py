"""fill_cavity from Python: the result's fields, and the face named by a proof at the root."""
import numpy as np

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
