"""Missing faces/edges against an independent set comparison; quality; the validator."""
import numpy as np
import pytest

import lastresort
from conftest import cube_mesh, face_set, read_surface


def test_missing_faces_match_set_comparison(samples):
    points, surface = read_surface(samples / "folded_sphere_small.ply")
    tets = lastresort.delaunay(points)
    faces = face_set(tets)
    expected = [i for i, f in enumerate(surface.tolist()) if tuple(sorted(f)) not in faces]
    assert len(expected) > 100  # the sample is meant to miss faces
    assert lastresort.missing_faces(tets, surface).tolist() == expected


def test_missing_edges_match_set_comparison(samples):
    points, surface = read_surface(samples / "folded_sphere_small.ply")
    tets = lastresort.delaunay(points)
    edges = {tuple(sorted((t[i], t[j]))) for t in tets.tolist() for i in range(4) for j in range(i + 1, 4)}
    surface_edges = sorted({tuple(sorted((f[i], f[(i + 1) % 3]))) for f in surface.tolist() for i in range(3)})
    expected = [e for e in surface_edges if e not in edges]
    assert lastresort.missing_edges(tets, surface).tolist() == [list(e) for e in expected]


def test_quality_of_regular_and_flat_tets():
    regular = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], float)
    tets = np.array([[0, 2, 1, 3], [0, 1, 2, 3]])  # positive, then inverted
    for measure in lastresort.QUALITY_MEASURES:
        q = lastresort.tet_quality(regular, tets, measure)
        assert q[0] == pytest.approx(1.0) and q[1] < 0
    flat = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], float)
    assert lastresort.tet_quality(flat, [[0, 1, 2, 3]])[0] == 0.0


def test_validator_accepts_cube_and_rejects_each_break(cube):
    points, tets, surface = cube
    assert lastresort.validate(points, tets, surface).valid
    flipped = tets.copy()
    flipped[0, [0, 1]] = flipped[0, [1, 0]]
    report = lastresort.validate(points, flipped, surface)
    assert not report.valid and report.non_positive_tets.tolist() == [0]
    report = lastresort.validate(points, tets[1:], surface)
    assert not report.valid and len(report.extra_boundary_faces) > 0
    assert len(report.missing_surface_faces) == 2
    report = lastresort.validate(points, tets, surface[:, ::-1])
    assert not report.valid and len(report.flipped_boundary_faces) == 12


def test_quality_stats_of_a_mesh_of_many_chunks_agree_with_the_per_tet_qualities():
    # Over 65536 tets the statistics are reduced chunk by chunk on several
    # threads: every figure must still be the one of the whole array.
    points = np.random.default_rng(3).uniform(0.0, 1.0, (30_000, 3))
    tets = lastresort.delaunay(points)
    assert len(tets) > 3 * 65536
    q = lastresort.tet_quality(points, tets)
    min_dihedral = lastresort.tet_quality(points, tets, "min_dihedral") * np.degrees(np.arccos(1 / 3))
    s = lastresort.quality_stats(points, tets, threshold=0.3, bins=7)
    assert s["count"] == len(tets)
    assert s["min"] == q.min() and s["max"] == q.max()
    assert s["mean"] == pytest.approx(q.mean(), rel=1e-12)
    assert s["below_threshold"] == int(np.count_nonzero(q <= 0.3))
    assert s["min_dihedral_deg"] == pytest.approx(min_dihedral.min(), rel=1e-9)
    assert s["slivers"] == int(np.count_nonzero((q < 0.05) | (min_dihedral < 5.0)))
    expected = np.bincount(np.minimum(np.floor(q * 7), 6).astype(int), minlength=7)
    assert list(s["histogram"]) == list(expected)
    again = lastresort.quality_stats(points, tets, threshold=0.3, bins=7)  # deterministic
    assert {k: v for k, v in again.items() if k != "histogram"} == \
        {k: v for k, v in s.items() if k != "histogram"}
    assert list(again["histogram"]) == list(s["histogram"])
