"""Delaunay against scipy (general position: the same tets) and on degenerate lattices."""
import numpy as np
import pytest
from scipy.spatial import Delaunay

import lastresort
from conftest import print_seed


def canonical(tets):
    return {tuple(sorted(t)) for t in np.asarray(tets).tolist()}


def signed_volumes(points, tets):
    a, b, c, d = (points[tets[:, i]] for i in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a))


@pytest.mark.parametrize("n", [50, 1000, 5000])
def test_same_tets_as_scipy_in_general_position(n):
    rng = print_seed(n)
    points = rng.uniform(-1, 1, (n, 3))
    ours = lastresort.delaunay(points)
    theirs = Delaunay(points).simplices
    assert canonical(ours) == canonical(theirs)
    assert np.all(signed_volumes(points, ours) > 0)


def test_lattice_is_valid_delaunay_and_uses_every_point():
    points = np.array([[x, y, z] for x in range(5) for y in range(5) for z in range(5)], float) * 0.3
    tets = lastresort.delaunay(points)
    report = lastresort.validate(points, tets)
    assert report.valid, report.summary
    assert set(np.unique(tets)) == set(range(len(points)))
    # The lattice cube is tiled exactly: total volume equals the hull's.
    assert np.isclose(signed_volumes(points, tets).sum() / 6, 1.2 ** 3)
    # Empty sphere: no vertex strictly inside any tet's circumsphere (exact predicate).
    import lastresort._core as core
    rng = np.random.default_rng(0)
    for t in tets[rng.choice(len(tets), 40, replace=False)]:
        a, b, c, d = points[t]
        others = np.setdiff1d(np.arange(len(points)), t)
        assert all(core.insphere(a, b, c, d, points[o]) <= 0 for o in others)


def test_duplicates_reported_and_skipped():
    rng = print_seed(7)
    points = rng.uniform(0, 1, (100, 3))
    points = np.concatenate([points, points[[3, 50]]])
    tets, duplicates = lastresort.delaunay(points, return_duplicates=True)
    assert sorted(map(tuple, duplicates.tolist())) == [(100, 3), (101, 50)]
    assert 100 not in tets and 101 not in tets


def test_deterministic():
    rng = print_seed(9)
    points = rng.uniform(0, 1, (2000, 3))
    assert np.array_equal(lastresort.delaunay(points), lastresort.delaunay(points))


def test_errors_name_points():
    points = np.random.default_rng(1).uniform(0, 1, (10, 3))
    points[4, 1] = np.nan
    with pytest.raises(lastresort.InputError) as info:
        lastresort.delaunay(points)
    assert info.value.code == "non_finite" and info.value.elements == [(4,)]
    flat = np.c_[np.random.default_rng(2).uniform(0, 1, (10, 2)), np.zeros(10)]
    with pytest.raises(lastresort.InputError) as info:
        lastresort.delaunay(flat)
    assert info.value.code == "degenerate_input"
