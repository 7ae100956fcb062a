import os
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
SAMPLES = REPO / "sample_meshes"


@pytest.fixture(scope="session")
def samples() -> Path:
    return SAMPLES


@pytest.fixture(scope="session")
def pymeshlab_samples() -> Path:
    import pymeshlab

    return Path(pymeshlab.__file__).parent / "tests" / "sample_meshes"


def read_surface(path):
    from lastresort.io import read_surface as read

    return read(path)


def face_set(tets):
    """Independent reference: every face of every tet as a sorted triple."""
    faces = set()
    for t in np.asarray(tets).tolist():
        for i in range(4):
            faces.add(tuple(sorted(t[:i] + t[i + 1:])))
    return faces


def cube_mesh():
    """The unit cube split into 6 positive tets around the diagonal 0-7, and its 12 outward triangles."""
    points = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1)], dtype=float)
    # vertex i = (i&1, (i>>1)&1, i>>2); six tets around the main diagonal 0-7.
    tets = np.array([[0, 1, 3, 7], [0, 3, 2, 7], [0, 2, 6, 7], [0, 6, 4, 7], [0, 4, 5, 7], [0, 5, 1, 7]])
    for t in tets:  # orient positively
        a, b, c, d = points[t]
        if np.linalg.det(np.array([b - a, c - a, d - a])) < 0:
            t[[2, 3]] = t[[3, 2]]
    surface = []
    for t in tets:
        for skip in range(4):
            f = [v for k, v in enumerate(t) if k != skip]
            on_side = any(np.all(points[f][:, ax] == val) for ax in range(3) for val in (0, 1))
            if on_side:
                opp = points[t[skip]]
                a, b, c = points[f]
                if np.dot(np.cross(b - a, c - a), opp - a) > 0:
                    f = [f[0], f[2], f[1]]
                surface.append(f)
    return points, tets, np.array(surface)


@pytest.fixture
def cube():
    return cube_mesh()


def print_seed(seed):
    print(f"random seed: {seed}")
    return np.random.default_rng(seed)
