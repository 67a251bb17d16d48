"""Tests of quatbook.hopf: the Hopf map q i q̄, its fibres, stereographic projection from -1."""

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import quatbook as qb

EPS = np.finfo(np.float64).eps
ATOL = 1e-14

finite = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)
points_st = st.tuples(finite, finite, finite).map(np.array).filter(lambda p: np.linalg.norm(p) > 1e-3)


def unit_points(rng, n):
    p = rng.normal(size=(n, 3))
    return p / np.linalg.norm(p, axis=-1, keepdims=True)


def test_hopf_is_rotation_of_ex(unit_quaternions):
    np.testing.assert_allclose(qb.hopf(unit_quaternions), qb.rotate(unit_quaternions, [1, 0, 0]), atol=ATOL)


def test_hopf_is_q_i_qbar(unit_quaternions, basis_units):
    i = basis_units[1]
    sandwich = qb.multiply(qb.multiply(unit_quaternions, i), qb.conjugate(unit_quaternions))
    np.testing.assert_allclose(sandwich[:, 0], 0.0, atol=ATOL)
    np.testing.assert_allclose(qb.hopf(unit_quaternions), sandwich[:, 1:], atol=ATOL)


def test_hopf_lands_on_sphere(unit_quaternions):
    np.testing.assert_allclose(np.linalg.norm(qb.hopf(unit_quaternions), axis=-1), 1.0, atol=ATOL)


def test_hopf_of_basis_units(basis_units):
    np.testing.assert_allclose(qb.hopf(basis_units), [[1, 0, 0], [1, 0, 0], [-1, 0, 0], [-1, 0, 0]], atol=0)


def test_hopf_constant_on_fibres(unit_quaternions, rng):
    t = rng.uniform(0, 2 * np.pi, size=200)
    phase = np.stack([np.cos(t), np.sin(t), np.zeros(200), np.zeros(200)], axis=-1)
    np.testing.assert_allclose(
        qb.hopf(qb.multiply(unit_quaternions, phase)), qb.hopf(unit_quaternions), atol=ATOL
    )


def test_hopf_same_for_antipodal(antipodal_pairs):
    q, minus_q = antipodal_pairs
    np.testing.assert_array_equal(qb.hopf(q), qb.hopf(minus_q))


def test_hopf_zero_message(zero_quaternion):
    with pytest.raises(ValueError, match=r"Expected `q` to be a nonzero quaternion"):
        qb.hopf(zero_quaternion)


def test_hopf_fiber_lies_over_point(rng):
    points = np.concatenate([unit_points(rng, 50), [[1, 0, 0], [-1, 0, 0], [0, 0, 1], [-1, 1e-9, 0]]])
    points = points / np.linalg.norm(points, axis=-1, keepdims=True)
    t = np.linspace(0, 2 * np.pi, 9)
    fibre = qb.hopf_fiber(points, t)
    assert fibre.shape == (54, 9, 4)
    np.testing.assert_allclose(np.linalg.norm(fibre, axis=-1), 1.0, atol=ATOL)
    np.testing.assert_allclose(qb.hopf(fibre), np.broadcast_to(points[:, None], (54, 9, 3)), atol=ATOL)


def test_hopf_fiber_near_minus_ex_is_accurate():
    for eps in [1e-4, 1e-8, 1e-12]:
        p = np.array([-1.0, eps, 0.0])
        p /= np.linalg.norm(p)
        np.testing.assert_allclose(qb.hopf(qb.hopf_fiber(p, [0.0, 1.0])), [p, p], atol=ATOL)


def test_hopf_fiber_is_great_circle(rng):
    # q0 (cos t, sin t, 0, 0) = cos t q0 + sin t (q0 i): the unit circle of a 2-plane through 0.
    p = unit_points(rng, 1)[0]
    t = np.linspace(0, 2 * np.pi, 13)
    fibre = qb.hopf_fiber(p, t)
    a, b = fibre[0], qb.hopf_fiber(p, np.pi / 2)
    np.testing.assert_allclose(np.dot(a, b), 0.0, atol=ATOL)
    np.testing.assert_allclose(fibre, np.cos(t)[:, None] * a + np.sin(t)[:, None] * b, atol=ATOL)


def test_hopf_fiber_t_shape(rng):
    assert qb.hopf_fiber([0, 1, 0], np.zeros((2, 5))).shape == (2, 5, 4)
    assert qb.hopf_fiber(unit_points(rng, 3).reshape(3, 1, 3), 0.0).shape == (3, 1, 4)


def test_hopf_fiber_normalises_point():
    np.testing.assert_allclose(qb.hopf_fiber([0, 0, 7], [0.3]), qb.hopf_fiber([0, 0, 1], [0.3]), atol=ATOL)


def test_hopf_fiber_zero_point_message():
    with pytest.raises(ValueError, match=r"Expected `point` to be a nonzero vector, got a zero vector\."):
        qb.hopf_fiber([0, 0, 0], 0.0)


def test_hopf_fiber_wrong_shape_message():
    with pytest.raises(ValueError, match=r"Expected `point` to have shape \(\.\.\., 3\), got \(4,\)\."):
        qb.hopf_fiber([1, 0, 0, 0], 0.0)


def test_hopf_fiber_nonfinite_t_message():
    with pytest.raises(ValueError, match=r"Expected `t` to contain only finite values"):
        qb.hopf_fiber([1, 0, 0], [0.0, np.inf])


@settings(deadline=None)
@given(points_st, st.floats(-10, 10))
def test_hopf_of_fiber_is_point(point, t):
    p = point / np.linalg.norm(point)
    np.testing.assert_allclose(qb.hopf(qb.hopf_fiber(point, t)), p, atol=1e-14 * 4)


def test_stereographic_special_points(basis_units):
    np.testing.assert_array_equal(qb.stereographic(basis_units), [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])


def test_stereographic_formula(unit_quaternions):
    w, v = unit_quaternions[:, 0], unit_quaternions[:, 1:]
    np.testing.assert_allclose(qb.stereographic(unit_quaternions), v / (1 + w)[:, None], rtol=1e-12)


def test_stereographic_round_trip(unit_quaternions):
    np.testing.assert_allclose(qb.inverse_stereographic(qb.stereographic(unit_quaternions)), unit_quaternions, atol=ATOL)


def test_inverse_stereographic_round_trip(rng):
    x = rng.normal(size=(200, 3)) * 10.0 ** rng.uniform(-3, 3, size=(200, 1))
    np.testing.assert_allclose(qb.stereographic(qb.inverse_stereographic(x)), x, rtol=1e-13)


def test_inverse_stereographic_lands_on_sphere(rng):
    x = rng.normal(size=(200, 3)) * 10.0 ** rng.uniform(-5, 5, size=(200, 1))
    np.testing.assert_allclose(np.linalg.norm(qb.inverse_stereographic(x), axis=-1), 1.0, atol=4 * EPS)


def test_inverse_stereographic_huge_points_do_not_overflow():
    q = qb.inverse_stereographic([[1e300, 0, 0], [0, -1e200, 1e200]])
    np.testing.assert_allclose(q[:, 0], -1.0, atol=0)
    np.testing.assert_allclose(q[0, 1:], [2e-300, 0, 0], rtol=4 * EPS)


def test_stereographic_near_pole_keeps_digits():
    # q = (-cos a, sin a, 0, 0) projects to sin a / (1 - cos a) ~ 2 / a: in floats
    # 1 + w cancels. Reference: the float q's own projection v / (‖q‖ + w), at 50 digits.
    for a in [1e-3, 1e-6, 1e-9]:
        am = mpmath.mpf(a)
        q = np.array([-float(mpmath.cos(am)), float(mpmath.sin(am)), 0.0, 0.0])
        with mpmath.workdps(50):
            w, x = mpmath.mpf(q[0]), mpmath.mpf(q[1])
            expected = float(x / (mpmath.sqrt(w * w + x * x) + w))
        assert qb.stereographic(q)[0] == pytest.approx(expected, rel=8 * EPS)


def test_stereographic_pole_message():
    with pytest.raises(ValueError, match=r"Expected `q` not to be the pole \(-1, 0, 0, 0\) of the projection, got it\."):
        qb.stereographic([-2, 0, 0, 0])


def test_stereographic_pole_message_names_index(identity):
    with pytest.raises(ValueError, match=r"got it at index \(1,\)\."):
        qb.stereographic([identity, -identity])


def test_stereographic_of_fibre_through_pole_is_a_line():
    # The fibre over hopf(-1) = (1, 0, 0) passes through -1 and projects to the x axis.
    t = np.linspace(0.1, np.pi - 0.1, 7)
    x = qb.stereographic(qb.hopf_fiber([1, 0, 0], t))
    np.testing.assert_allclose(x[:, 1:], 0.0, atol=ATOL)
