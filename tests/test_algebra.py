"""Tests of quatbook.algebra: Hamilton product, conjugate, norm, inverse, exp, log, power."""

import mpmath
import numpy as np
import pytest
import quaternion as npq
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from sympy.algebras.quaternion import Quaternion as SymQ

import quatbook as qb

EPS = np.finfo(np.float64).eps
#: Products and sums of O(1) numbers: a few ulp.
ATOL = 1e-14
#: Relative accuracy expected of norm, log and exp: a few ulp.
RTOL = 8 * EPS

# The lecture's multiplication table: row * column, as (sign, index of 1, i, j, k).
LECTURE_TABLE = {
    (0, 0): (1, 0), (0, 1): (1, 1), (0, 2): (1, 2), (0, 3): (1, 3),
    (1, 0): (1, 1), (1, 1): (-1, 0), (1, 2): (1, 3), (1, 3): (-1, 2),
    (2, 0): (1, 2), (2, 1): (-1, 3), (2, 2): (-1, 0), (2, 3): (1, 1),
    (3, 0): (1, 3), (3, 1): (1, 2), (3, 2): (-1, 1), (3, 3): (-1, 0),
}  # fmt: skip

finite = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)
quaternions = st.tuples(finite, finite, finite, finite).map(np.array)
nonzero_quaternions = quaternions.filter(lambda q: np.linalg.norm(q) > 1e-3)


def sympy_quaternion(q):
    return SymQ(*(sympy.Float(float(c), 30) for c in q))


def test_multiply_matches_lecture_table(basis_units):
    for (a, b), (sign, c) in LECTURE_TABLE.items():
        np.testing.assert_array_equal(qb.multiply(basis_units[a], basis_units[b]), sign * basis_units[c])


def test_multiply_ijk_is_minus_one(basis_units):
    _, i, j, k = basis_units
    np.testing.assert_array_equal(qb.multiply(qb.multiply(i, j), k), [-1.0, 0.0, 0.0, 0.0])


def test_multiply_identity_is_neutral(identity, unit_quaternions):
    np.testing.assert_array_equal(qb.multiply(identity, unit_quaternions), unit_quaternions)
    np.testing.assert_array_equal(qb.multiply(unit_quaternions, identity), unit_quaternions)


def test_multiply_is_not_commutative(basis_units):
    _, i, j, _ = basis_units
    assert not np.array_equal(qb.multiply(i, j), qb.multiply(j, i))


def test_multiply_matches_scalar_vector_formula(rng):
    p, q = rng.normal(size=(2, 100, 4))
    s1, v1, s2, v2 = p[:, 0], p[:, 1:], q[:, 0], q[:, 1:]
    expected_s = s1 * s2 - np.einsum("ij,ij->i", v1, v2)
    expected_v = s1[:, None] * v2 + s2[:, None] * v1 + np.cross(v1, v2)
    r = qb.multiply(p, q)
    np.testing.assert_allclose(r[:, 0], expected_s, atol=ATOL)
    np.testing.assert_allclose(r[:, 1:], expected_v, atol=ATOL)


def test_multiply_matches_numpy_quaternion(rng):
    p, q = rng.normal(size=(2, 1000, 4))
    theirs = npq.as_float_array(npq.as_quat_array(p) * npq.as_quat_array(q))
    np.testing.assert_allclose(qb.multiply(p, q), theirs, atol=ATOL)


def test_multiply_matches_sympy(rng):
    p, q = rng.normal(size=(2, 20, 4))
    for a, b in zip(p, q):
        r = sympy_quaternion(a) * sympy_quaternion(b)
        expected = np.array([float(r.a), float(r.b), float(r.c), float(r.d)])
        np.testing.assert_allclose(qb.multiply(a, b), expected, atol=ATOL)


def test_multiply_broadcasts(rng):
    p = rng.normal(size=(3, 1, 4))
    q = rng.normal(size=(5, 4))
    r = qb.multiply(p, q)
    assert r.shape == (3, 5, 4)
    np.testing.assert_allclose(r[2, 4], qb.multiply(p[2, 0], q[4]), atol=ATOL)


def test_multiply_large_arrays_match_row_by_row(rng):
    n = 20000  # more than two blocks
    p, q = rng.normal(size=(2, n, 4))
    r = qb.multiply(p, q)
    rows = rng.choice(n, size=50, replace=False)
    for row in rows:
        np.testing.assert_array_equal(r[row], qb.multiply(p[row], q[row]))


def test_multiply_does_not_modify_arguments(rng):
    p, q = rng.normal(size=(2, 10, 4))
    p0, q0 = p.copy(), q.copy()
    qb.multiply(p, q)
    np.testing.assert_array_equal(p, p0)
    np.testing.assert_array_equal(q, q0)


def test_multiply_wrong_shape_message():
    with pytest.raises(ValueError, match=r"Expected `q` to have shape \(\.\.\., 4\), got \(3,\)\."):
        qb.multiply([1, 0, 0, 0], [1, 0, 0])


def test_multiply_nonbroadcasting_message(rng):
    with pytest.raises(ValueError, match=r"leading shapes of `p`, `q` to broadcast, got \(2,\), \(3,\)"):
        qb.multiply(rng.normal(size=(2, 4)), rng.normal(size=(3, 4)))


def test_multiply_nonfinite_message(nonfinite_quaternion):
    with pytest.raises(ValueError, match=r"Expected `p` to contain only finite values"):
        qb.multiply(nonfinite_quaternion, [1, 0, 0, 0])


@settings(deadline=None)
@given(quaternions, quaternions)
def test_multiply_norm_is_multiplicative(p, q):
    np.testing.assert_allclose(qb.norm(qb.multiply(p, q)), qb.norm(p) * qb.norm(q), rtol=1e-12, atol=1e-12)


@settings(deadline=None)
@given(quaternions, quaternions, quaternions)
def test_multiply_is_associative(p, q, r):
    left = qb.multiply(qb.multiply(p, q), r)
    right = qb.multiply(p, qb.multiply(q, r))
    np.testing.assert_allclose(left, right, rtol=1e-12, atol=1e-9)


def test_conjugate_negates_vector_part():
    np.testing.assert_array_equal(qb.conjugate([1, 2, -3, 4]), [1, -2, 3, -4])


def test_conjugate_product_is_squared_norm(rng):
    q = rng.normal(size=(100, 4))
    r = qb.multiply(q, qb.conjugate(q))
    np.testing.assert_allclose(r[:, 0], np.sum(q * q, axis=-1), rtol=RTOL)
    np.testing.assert_allclose(r[:, 1:], 0.0, atol=ATOL)


def test_conjugate_of_product_reverses_order(rng):
    p, q = rng.normal(size=(2, 50, 4))
    np.testing.assert_allclose(
        qb.conjugate(qb.multiply(p, q)), qb.multiply(qb.conjugate(q), qb.conjugate(p)), atol=ATOL
    )


def test_norm_is_not_squared():
    assert qb.norm([1, 2, 2, 4]) == 5.0


def test_norm_large_components_do_not_overflow():
    assert qb.norm([3e300, 4e300, 0, 0]) == pytest.approx(5e300, rel=RTOL)


def test_norm_small_components_do_not_underflow():
    assert qb.norm([3e-300, 0, 4e-300, 0]) == pytest.approx(5e-300, rel=RTOL)


def test_norm_subnormal_components():
    assert qb.norm([0, 0, 0, 5e-324]) == 5e-324


def test_norm_zero_is_zero(zero_quaternion):
    assert qb.norm(zero_quaternion) == 0.0


def test_norm_mixed_scales_in_one_array():
    q = np.array([[3e200, 4e200, 0, 0], [1, 2, 2, 4], [3e-200, 4e-200, 0, 0], [0, 0, 0, 0]])
    np.testing.assert_allclose(qb.norm(q), [5e200, 5.0, 5e-200, 0.0], rtol=RTOL)


def test_norm_matches_mpmath(rng):
    q = rng.normal(size=(50, 4)) * 10.0 ** rng.integers(-150, 150, size=(50, 1))
    expected = [float(mpmath.sqrt(sum(mpmath.mpf(float(c)) ** 2 for c in row))) for row in q]
    np.testing.assert_allclose(qb.norm(q), expected, rtol=2 * EPS)


def test_inverse_times_q_is_identity(rng, identity):
    q = rng.normal(size=(100, 4))
    np.testing.assert_allclose(qb.multiply(q, qb.inverse(q)), np.broadcast_to(identity, q.shape), atol=ATOL)
    np.testing.assert_allclose(qb.multiply(qb.inverse(q), q), np.broadcast_to(identity, q.shape), atol=ATOL)


def test_inverse_of_unit_is_conjugate(unit_quaternions):
    np.testing.assert_allclose(qb.inverse(unit_quaternions), qb.conjugate(unit_quaternions), atol=ATOL)


def test_inverse_large_components_do_not_overflow():
    np.testing.assert_allclose(qb.inverse([2e200, 0, 0, 0]), [5e-201, 0, 0, 0], rtol=RTOL)


def test_inverse_zero_message(zero_quaternion):
    with pytest.raises(ValueError, match=r"Expected `q` to be a nonzero quaternion, got a zero quaternion\."):
        qb.inverse(zero_quaternion)


def test_normalize_gives_unit_norm(rng):
    q = rng.normal(size=(1000, 4)) * 10.0 ** rng.integers(-200, 200, size=(1000, 1))
    np.testing.assert_allclose(qb.norm(qb.normalize(q)), 1.0, rtol=4 * EPS)


def test_normalize_zero_message_names_index():
    with pytest.raises(ValueError, match=r"got a zero quaternion at index \(1,\)\."):
        qb.normalize([[1, 0, 0, 0], [0, 0, 0, 0]])


def test_exp_of_zero_is_one():
    # sympy 1.14 returns NaN here (0/0 in the axis).
    np.testing.assert_array_equal(qb.exp([0, 0, 0, 0]), [1, 0, 0, 0])


def test_exp_of_pure_quaternion_is_unit(rng):
    v = rng.normal(size=(100, 3)) * 3
    e = qb.exp(qb.from_scalar_vector(0, v))
    np.testing.assert_allclose(qb.norm(e), 1.0, rtol=4 * EPS)
    theta = np.linalg.norm(v, axis=-1)
    np.testing.assert_allclose(e[:, 0], np.cos(theta), atol=ATOL)


def test_exp_matches_sympy(rng):
    for q in rng.normal(size=(10, 4)):
        r = sympy_quaternion(q).exp()
        expected = np.array([float(r.a), float(r.b), float(r.c), float(r.d)])
        np.testing.assert_allclose(qb.exp(q), expected, rtol=1e-13, atol=ATOL)


def test_exp_tiny_vector_part_is_accurate():
    np.testing.assert_allclose(qb.exp([0, 1e-200, 0, 0]), [1, 1e-200, 0, 0], rtol=RTOL)


def test_log_of_one_is_zero(identity):
    # sympy 1.14 returns NaN here.
    np.testing.assert_array_equal(qb.log(identity), [0, 0, 0, 0])


def test_log_of_minus_one_uses_axis_i():
    np.testing.assert_allclose(qb.log([-1, 0, 0, 0]), [0, np.pi, 0, 0], atol=ATOL)


def test_log_of_positive_real():
    np.testing.assert_allclose(qb.log([np.e, 0, 0, 0]), [1, 0, 0, 0], atol=ATOL)


def test_log_of_subnormal_real_is_finite():
    # Regression: the limit factor 1/s overflowed and 0 * inf gave a NaN axis.
    np.testing.assert_allclose(qb.log([5e-324, 0, 0, 0]), [np.log(5e-324), 0, 0, 0], rtol=RTOL)


def test_log_near_identity_keeps_digits():
    # A rotation by 2e-10: arccos(cos(1e-10)) would give 0 or ~1.5e-8.
    for a in [1e-5, 1e-10, 1e-15, 1e-100]:
        half = mpmath.mpf(a)
        q = [float(mpmath.cos(half)), float(mpmath.sin(half)), 0.0, 0.0]
        assert qb.log(q)[1] == pytest.approx(a, rel=RTOL)


def test_log_matches_sympy(rng):
    for q in rng.normal(size=(10, 4)):
        r = sympy_quaternion(q).log()
        expected = np.array([float(r.a), float(r.b), float(r.c), float(r.d)])
        np.testing.assert_allclose(qb.log(q), expected, rtol=1e-13, atol=ATOL)


def test_log_zero_message(zero_quaternion):
    with pytest.raises(ValueError, match=r"Expected `q` to be a nonzero quaternion"):
        qb.log(zero_quaternion)


@settings(deadline=None)
@given(nonzero_quaternions)
def test_exp_log_round_trip(q):
    np.testing.assert_allclose(qb.exp(qb.log(q)), q, rtol=1e-12, atol=1e-12 * np.linalg.norm(q))


def test_exp_log_round_trip_antipodal(antipodal_pairs):
    q, minus_q = antipodal_pairs
    np.testing.assert_allclose(qb.exp(qb.log(q)), q, atol=ATOL)
    np.testing.assert_allclose(qb.exp(qb.log(minus_q)), minus_q, atol=ATOL)


def test_power_half_squared_is_q(unit_quaternions):
    root = qb.power(unit_quaternions, 0.5)
    np.testing.assert_allclose(qb.multiply(root, root), unit_quaternions, atol=1e-13)


def test_power_zero_and_one(unit_quaternions):
    np.testing.assert_allclose(qb.power(unit_quaternions, 0), np.tile([1, 0, 0, 0], (200, 1)), atol=ATOL)
    np.testing.assert_allclose(qb.power(unit_quaternions, 1), unit_quaternions, atol=ATOL)


def test_power_integer_matches_repeated_product(rng):
    q = rng.normal(size=(20, 4))
    cube = qb.multiply(qb.multiply(q, q), q)
    np.testing.assert_allclose(qb.power(q, 3), cube, rtol=1e-12, atol=1e-12)


def test_power_broadcasts_t_over_quaternions(rng):
    q = rng.normal(size=(4,))
    assert qb.power(q, np.linspace(0, 1, 7)).shape == (7, 4)


def test_power_wrong_t_shape_message(rng):
    with pytest.raises(ValueError, match=r"leading shapes of `q`, `t` to broadcast, got \(5,\), \(3,\)"):
        qb.power(rng.normal(size=(5, 4)), [0.1, 0.2, 0.3])


def test_from_scalar_vector_round_trip(rng):
    s, v = rng.normal(size=10), rng.normal(size=(10, 3))
    q = qb.from_scalar_vector(s, v)
    np.testing.assert_array_equal(qb.scalar(q), s)
    np.testing.assert_array_equal(qb.vector(q), v)


def test_from_scalar_vector_wrong_vector_message():
    with pytest.raises(ValueError, match=r"Expected `v` to have shape \(\.\.\., 3\), got \(2,\)\."):
        qb.from_scalar_vector(1.0, [1, 2])


def test_scalar_and_vector_return_copies(rng):
    q = rng.normal(size=(3, 4))
    q0 = q.copy()
    qb.scalar(q)[...] = 7
    qb.vector(q)[...] = 7
    np.testing.assert_array_equal(q, q0)


def test_log_of_subnormal_vector_part_near_minus_one():
    """Regression: log of (-1, 0, 0, 2.2e-311) overflowed (theta / |v| = pi / 2.2e-311) and gave NaN;
    found by the exp/log round-trip property."""
    q = np.array([-1.0, 0.0, 0.0, 2.225073858507e-311])
    result = qb.log(q)
    assert np.all(np.isfinite(result))
    np.testing.assert_allclose(result, [0.0, 0.0, 0.0, np.pi], rtol=1e-15, atol=0)
    np.testing.assert_allclose(qb.exp(result), q, rtol=0, atol=1e-15)
