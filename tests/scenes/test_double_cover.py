"""Tests of quatbook.scenes.double_cover: q and -q, the full turn, the belt frames."""

import numpy as np

import quatbook as qb
from quatbook.scenes import double_cover as dc

ATOL = 1e-12


def test_antipodal_minus_q_is_the_long_turn_about_the_opposite_axis():
    g = dc.antipodal_paths()
    np.testing.assert_allclose(g["minus_q"], -g["q"], atol=ATOL)
    v = np.array([0.3, -0.7, 0.2])
    np.testing.assert_allclose(qb.rotate(g["q"], v), qb.rotate(g["minus_q"], v), atol=ATOL)
    np.testing.assert_allclose(g["short"][-1], g["long"][-1], atol=1e-12)
    short = np.linalg.norm(np.diff(g["short"], axis=0), axis=1).sum()
    long = np.linalg.norm(np.diff(g["long"], axis=0), axis=1).sum()
    np.testing.assert_allclose(long / short, (2 * np.pi - dc.ANGLE) / dc.ANGLE, rtol=1e-3)


def test_full_turn_ends_at_minus_one_in_the_start_pose():
    s, q = dc.full_turn_path()
    np.testing.assert_allclose(q[0], [1, 0, 0, 0], atol=ATOL)
    np.testing.assert_allclose(q[-1], [-1, 0, 0, 0], atol=ATOL)
    v = np.array([0.2, 0.5, -0.4])
    np.testing.assert_allclose(qb.rotate(q[-1], v), v, atol=ATOL)
    assert np.abs(qb.rotate(q[len(q) // 2], v) - v).max() > 0.1


def test_belt_loops_fix_both_ends_and_deform_720_into_flat():
    u = np.linspace(0, 1, 65)
    for lam in (0.0, 0.3, 0.7, 1.0):
        f = dc.belt_loops(lam, u)
        np.testing.assert_allclose(np.linalg.norm(f, axis=1), 1.0, atol=ATOL)
        np.testing.assert_allclose(f[0], [1, 0, 0, 0], atol=ATOL)
        np.testing.assert_allclose(f[-1], [1, 0, 0, 0], atol=ATOL)
    np.testing.assert_allclose(dc.belt_loops(0.0, u), dc.belt_frames(4 * np.pi, u), atol=1e-12)
    np.testing.assert_allclose(dc.belt_loops(1.0, u), np.tile([1, 0, 0, 0], (65, 1)), atol=ATOL)
    # The deformation is continuous in lambda.
    a, b = dc.belt_loops(0.50, u), dc.belt_loops(0.51, u)
    assert np.abs(a - b).max() < 0.05


def test_belt_360_ends_at_minus_one():
    f = dc.belt_frames(2 * np.pi, np.linspace(0, 1, 9))
    np.testing.assert_allclose(f[-1], [-1, 0, 0, 0], atol=ATOL)
