"""Exact predicates against a rational oracle (Python fractions), on random,
near-degenerate, coplanar and cospherical inputs. Seeds are printed."""
from fractions import Fraction

import numpy as np
import pytest

import lastresort._core as core
from conftest import print_seed


def sign(x) -> int:
    return (x > 0) - (x < 0)


def det3(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def orient3d_exact(a, b, c, d):
    a, b, c, d = ([Fraction(x) for x in p] for p in (a, b, c, d))
    return sign(det3([[b[i] - a[i] for i in range(3)], [c[i] - a[i] for i in range(3)],
                      [d[i] - a[i] for i in range(3)]]))


def insphere_exact(a, b, c, d, e):
    """+1 when e is inside the circumsphere of abcd if abcd is positive; the determinant's
    sign flips with the tet's orientation, as lastresort's insphere is specified."""
    rows = []
    for p in (a, b, c, d):
        q = [Fraction(p[i]) - Fraction(e[i]) for i in range(3)]
        rows.append(q + [q[0] ** 2 + q[1] ** 2 + q[2] ** 2])
    # 4x4 determinant by cofactor expansion along the last column.
    total = Fraction(0)
    for r in range(4):
        minor = [row[:3] for k, row in enumerate(rows) if k != r]
        total += (-1) ** (r + 3) * rows[r][3] * det3(minor)
    # With rows (p - e), det > 0 means e is inside for a positively oriented tet in
    # the convention orient3d(a,b,c,d) = sign det[b-a, c-a, d-a]; fix the sign once.
    return -sign(total)


CASES = 400


def near_plane(rng, exponent):
    a, b, c = rng.uniform(-1, 1, (3, 3))
    s, t = rng.uniform(0, 1, 2)
    d = a + s * (b - a) + t * (c - a)
    return a, b, c, d + rng.uniform(-1, 1, 3) * 2.0 ** -exponent


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_orient3d_random_and_near_degenerate(seed):
    rng = print_seed(seed)
    for _ in range(CASES):
        a, b, c, d = rng.uniform(-1, 1, (4, 3))
        assert core.orient3d(a, b, c, d) == orient3d_exact(a, b, c, d)
    for _ in range(CASES):
        a, b, c, d = near_plane(rng, rng.integers(40, 51))
        assert core.orient3d(a, b, c, d) == orient3d_exact(a, b, c, d)


def test_orient3d_coplanar_lattice_and_permutations():
    rng = print_seed(11)
    scale = 0.375  # exact, so lattice coplanarity survives scaling; zeros defeat any filter
    seen_zero = 0
    for _ in range(CASES):
        lattice = rng.integers(-3, 4, (4, 3))
        if rng.random() < 0.7:  # d = a + i(b-a) + j(c-a): exactly coplanar on the lattice
            i, j = rng.integers(-2, 3, 2)
            lattice[3] = lattice[0] + i * (lattice[1] - lattice[0]) + j * (lattice[2] - lattice[0])
        pts = lattice * scale
        expected = orient3d_exact(*pts)
        assert core.orient3d(*pts) == expected
        seen_zero += expected == 0
        # An odd permutation flips the sign, an even one keeps it.
        assert core.orient3d(pts[1], pts[0], pts[2], pts[3]) == -expected
        assert core.orient3d(pts[1], pts[2], pts[0], pts[3]) == expected
    assert seen_zero > CASES // 2


@pytest.mark.parametrize("seed", [4, 5])
def test_insphere_random_near_and_cospherical(seed):
    rng = print_seed(seed)
    for _ in range(CASES):
        a, b, c, d, e = rng.uniform(-1, 1, (5, 3))
        assert core.insphere(a, b, c, d, e) == insphere_exact(a, b, c, d, e)
    # Cospherical: integer points on the sphere x²+y²+z² = 9·25 (exact), perturbed or not.
    sphere = [p for p in np.ndindex(31, 31, 31)]
    sphere = np.array([np.array(p) - 15 for p in sphere if sum((np.array(p) - 15) ** 2) == 225], float)
    zeros = 0
    for _ in range(CASES):
        a, b, c, d, e = sphere[rng.choice(len(sphere), 5, replace=False)] * 0.3
        if rng.random() < 0.5:
            e = e + rng.uniform(-1, 1, 3) * 2.0 ** -rng.integers(40, 51)
        expected = insphere_exact(a, b, c, d, e)
        assert core.insphere(a, b, c, d, e) == expected
        zeros += expected == 0 and orient3d_exact(a, b, c, d) != 0
    assert zeros > 0
