"""Tests of quatbook.interpolation: lerp, nlerp, slerp, piecewise_slerp, spline (squad)."""

import mpmath
import numpy as np
import pytest
import quaternionic
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, Slerp

import quatbook as qb

EPS = np.finfo(np.float64).eps
ATOL = 1e-14
#: slerp results are unit to within this many ulp.
UNIT_ULPS = 4
#: One-sided difference quotients at a knot, step DERIVATIVE_STEP: for a C1
#: curve they agree to O(step); a jump in velocity shows as an O(1) gap.
DERIVATIVE_STEP = 1e-6
C1_GAP = 1e-4
KINK_GAP = 1e-2

finite = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)
unit_st = (
    st.tuples(finite, finite, finite, finite)
    .map(np.array)
    .filter(lambda q: np.linalg.norm(q) > 1e-3)
    .map(lambda q: q / np.linalg.norm(q))
)


def flipped(p, q):
    return np.where((np.sum(p * q, axis=-1) < 0)[..., None], -q, q)


def one_sided_gap(f, keys, knot, h=DERIVATIVE_STEP):
    left = (f(keys, knot) - f(keys, knot - h)) / h
    right = (f(keys, knot + h) - f(keys, knot)) / h
    return np.max(np.abs(left - right))


def test_lerp_is_lecture_formula(unit_quaternions):
    p, q = unit_quaternions[:100], unit_quaternions[100:]
    t = np.linspace(0, 1, 100)
    np.testing.assert_allclose(qb.lerp(p, q, t), (1 - t)[:, None] * p + t[:, None] * q, atol=ATOL)


def test_lerp_endpoints_exact(unit_quaternions):
    p, q = unit_quaternions[:100], unit_quaternions[100:]
    np.testing.assert_array_equal(qb.lerp(p, q, 0.0), p)
    np.testing.assert_array_equal(qb.lerp(p, q, 1.0), q)


def test_nlerp_is_unit_and_same_direction_as_lerp(unit_quaternions):
    p, q = unit_quaternions[:100], flipped(unit_quaternions[:100], unit_quaternions[100:])
    t = np.linspace(0, 1, 100)
    n = qb.nlerp(p, q, t)
    np.testing.assert_allclose(qb.norm(n), 1.0, rtol=4 * EPS)
    lerped = qb.lerp(p, q, t)
    np.testing.assert_allclose(n, lerped / np.linalg.norm(lerped, axis=-1, keepdims=True), atol=ATOL)


def test_nlerp_traces_same_rotations_as_slerp(unit_quaternions):
    # Lecture: "SLERP a LERP probíhá stejné polohy" -- same path, another speed.
    p, q = unit_quaternions[0], unit_quaternions[1]
    n = qb.nlerp(p, q, np.linspace(0, 1, 50))
    theta = qb.angle_between(p, n)
    along = qb.slerp(p, q, theta / qb.angle_between(p, q))
    np.testing.assert_allclose(np.abs(np.sum(n * along, axis=-1)), 1.0, atol=1e-12)


def test_nlerp_antipodal_without_shortest_message(identity):
    with pytest.raises(ValueError, match=r"Expected `lerp\(p, q, t\)` to be a nonzero quaternion"):
        qb.nlerp(identity, -identity, 0.5, shortest=False)


def test_slerp_endpoints_exact(unit_quaternions):
    p, q = unit_quaternions[:100], unit_quaternions[100:]
    np.testing.assert_array_equal(qb.slerp(p, q, 0.0), p)
    np.testing.assert_array_equal(qb.slerp(p, q, 1.0), flipped(p, q))
    np.testing.assert_array_equal(qb.slerp(p, q, 1.0, shortest=False), q)


def test_slerp_unit_norm_within_few_ulp(unit_quaternions, rng):
    p, q = unit_quaternions[:100, None], unit_quaternions[None, 100:]
    t = rng.uniform(0, 1, size=(100, 100))
    r = qb.slerp(p, q, t)
    assert np.max(np.abs(np.linalg.norm(r, axis=-1) - 1)) <= UNIT_ULPS * EPS


def test_slerp_is_lecture_formula_3(unit_quaternions):
    p, q = unit_quaternions[:100], flipped(unit_quaternions[:100], unit_quaternions[100:])
    t = np.linspace(0, 1, 100)[:, None]
    theta = np.arccos(np.clip(np.sum(p * q, axis=-1), -1, 1))[:, None]
    expected = np.sin((1 - t) * theta) / np.sin(theta) * p + np.sin(t * theta) / np.sin(theta) * q
    np.testing.assert_allclose(qb.slerp(p, q, t[:, 0]), expected, atol=1e-12)


def test_slerp_is_power_form(unit_quaternions):
    p, q = unit_quaternions[:100], flipped(unit_quaternions[:100], unit_quaternions[100:])
    t = np.linspace(0, 1, 100)
    expected = qb.multiply(p, qb.power(qb.multiply(qb.conjugate(p), q), t))
    np.testing.assert_allclose(qb.slerp(p, q, t), expected, atol=1e-13)


def test_slerp_constant_angular_speed(unit_quaternions):
    p, q = unit_quaternions[3], unit_quaternions[4]
    t = np.linspace(0, 1, 11)
    r = qb.slerp(p, q, t)
    steps = qb.angle_between(r[:-1], r[1:])
    np.testing.assert_allclose(steps, qb.angle_between(p, q) / 10, atol=1e-13)


def test_slerp_takes_short_arc(unit_quaternions):
    p, q = unit_quaternions[:100], unit_quaternions[100:]
    mid = qb.slerp(p, q, 0.5)
    np.testing.assert_allclose(qb.angle_between(p, mid), qb.angle_between(p, q) / 2, atol=1e-13)
    assert np.all(qb.angle_between(p, q) <= np.pi + 1e-15)


def test_slerp_long_arc_when_not_shortest():
    p = np.array([1.0, 0.0, 0.0, 0.0])
    q = -qb.from_axis_angle([0, 0, 1], 0.5)  # the rotation by 0.5, written the long way
    mid = qb.slerp(p, q, 0.5, shortest=False)
    # The long way passes rotations by (2π - 0.5) / 2 about z.
    np.testing.assert_allclose(qb.angle_between(p, mid), np.pi - 0.25, atol=1e-13)
    np.testing.assert_allclose(qb.angle_between(p, qb.slerp(p, q, 0.5)), 0.25, atol=1e-13)


def test_slerp_antipodal_keys_shortest_stays_put(antipodal_pairs):
    q, minus_q = antipodal_pairs
    t = np.linspace(0, 1, len(q))
    np.testing.assert_allclose(qb.slerp(q, minus_q, t), q, rtol=0, atol=EPS)


def test_slerp_antipodal_keys_not_shortest_message(identity):
    with pytest.raises(ValueError, match=r"Expected `p` and `q` not to be antipodal when shortest=False"):
        qb.slerp(identity, -identity, 0.5, shortest=False)


def test_slerp_identical_keys(unit_quaternions):
    t = np.linspace(0, 1, 200)
    np.testing.assert_allclose(qb.slerp(unit_quaternions, unit_quaternions, t), unit_quaternions, atol=ATOL)


def test_slerp_small_angle_is_continuous_and_accurate():
    # As θ -> 0 the coefficients sin(tθ)/sin θ tend to t; compare with mpmath.
    p = np.array([1.0, 0.0, 0.0, 0.0])
    for half in [1e-4, 1e-8, 1e-12, 1e-16, 1e-200]:
        q = np.array([float(mpmath.cos(half)), float(mpmath.sin(half)), 0.0, 0.0])
        for t in [0.25, 0.5, 0.9]:
            got = qb.slerp(p, q, t)
            # The exact arc point is (cos tθ, sin tθ, 0, 0) with θ = atan2(q_x, q_w).
            theta = mpmath.atan2(q[1], q[0])
            expected = [float(mpmath.cos(t * theta)), float(mpmath.sin(t * theta)), 0.0, 0.0]
            np.testing.assert_allclose(got, expected, rtol=4 * EPS, atol=0)


def test_slerp_matches_scipy(unit_quaternions, rng):
    p, q = unit_quaternions[0], unit_quaternions[1]
    t = rng.uniform(0, 1, size=50)
    keys = Rotation.from_quat(np.stack([p, q]), scalar_first=True)
    theirs = Slerp([0, 1], keys)(t).as_matrix()
    np.testing.assert_allclose(qb.as_matrix(qb.slerp(p, q, t)), theirs, atol=1e-13)


def test_slerp_matches_quaternionic(unit_quaternions, rng):
    p, q = unit_quaternions[:100], flipped(unit_quaternions[:100], unit_quaternions[100:])
    t = rng.uniform(0, 1, size=100)
    theirs = np.array(
        [quaternionic.slerp(quaternionic.array(a), quaternionic.array(b), s).ndarray for a, b, s in zip(p, q, t)]
    )
    np.testing.assert_allclose(qb.slerp(p, q, t), theirs, atol=1e-13)


def test_slerp_does_not_mutate_inputs(unit_quaternions):
    p, q = unit_quaternions[:100].copy(), unit_quaternions[100:].copy()
    t = np.linspace(0, 1, 100)
    p0, q0, t0 = p.copy(), q.copy(), t.copy()
    qb.slerp(p, q, t)
    qb.slerp(p, q, t, shortest=False)
    np.testing.assert_array_equal(p, p0)
    np.testing.assert_array_equal(q, q0)
    np.testing.assert_array_equal(t, t0)


def test_slerp_shapes_broadcast(unit_quaternions):
    p, q = unit_quaternions[0], unit_quaternions[1]
    assert qb.slerp(p, q, np.linspace(0, 1, 7)).shape == (7, 4)
    assert qb.slerp(unit_quaternions[:5], unit_quaternions[5:10], 0.3).shape == (5, 4)
    assert qb.slerp(unit_quaternions[:5, None], unit_quaternions[5:10, None], np.linspace(0, 1, 3)).shape == (5, 3, 4)


def test_slerp_wrong_t_shape_message(unit_quaternions):
    with pytest.raises(
        ValueError, match=r"Expected the leading shapes of `p`, `q`, `t` to broadcast, got \(5,\), \(5,\), \(3,\)\."
    ):
        qb.slerp(unit_quaternions[:5], unit_quaternions[5:10], [0.0, 0.5, 1.0])


def test_slerp_nonfinite_t_message(identity):
    with pytest.raises(ValueError, match=r"Expected `t` to contain only finite values"):
        qb.slerp(identity, identity, np.nan)


def test_slerp_zero_key_message(identity, zero_quaternion):
    with pytest.raises(ValueError, match=r"Expected `q` to be a nonzero quaternion"):
        qb.slerp(identity, zero_quaternion, 0.5)


@settings(deadline=None)
@given(unit_st, unit_st, st.floats(0, 1))
def test_slerp_stays_unit_and_between(p, q, t):
    r = qb.slerp(p, q, t)
    assert abs(np.linalg.norm(r) - 1) <= UNIT_ULPS * EPS
    total = qb.angle_between(p, q)
    np.testing.assert_allclose(qb.angle_between(p, r) + qb.angle_between(r, q), total, atol=1e-9)


def test_piecewise_slerp_hits_keys(unit_quaternions):
    keys = unit_quaternions[:6]
    got = qb.piecewise_slerp(keys, np.arange(6.0))
    np.testing.assert_allclose(qb.angle_between(got, keys), 0.0, atol=1e-15)


def test_piecewise_slerp_is_slerp_on_each_segment(unit_quaternions):
    keys = unit_quaternions[:4]
    t = np.array([1.25, 1.5, 1.75])
    expected = qb.slerp(keys[1], keys[2], t - 1)
    np.testing.assert_allclose(qb.as_matrix(qb.piecewise_slerp(keys, t)), qb.as_matrix(expected), atol=1e-14)


def test_piecewise_slerp_is_not_c1(unit_quaternions):
    keys = unit_quaternions[:5]
    for knot in (1.0, 2.0, 3.0):
        assert one_sided_gap(qb.piecewise_slerp, keys, knot) > KINK_GAP


def test_piecewise_slerp_is_continuous(unit_quaternions):
    keys = unit_quaternions[:5]
    for knot in (1.0, 2.0, 3.0):
        gap = qb.piecewise_slerp(keys, knot + 1e-9) - qb.piecewise_slerp(keys, knot - 1e-9)
        assert np.max(np.abs(gap)) < 1e-8


def test_spline_hits_keys(unit_quaternions):
    keys = unit_quaternions[:6]
    got = qb.spline(keys, np.arange(6.0))
    np.testing.assert_allclose(qb.angle_between(got, keys), 0.0, atol=1e-15)


def test_spline_is_c1_at_knots(unit_quaternions):
    keys = unit_quaternions[:6]
    for knot in (1.0, 2.0, 3.0, 4.0):
        assert one_sided_gap(qb.spline, keys, knot) < C1_GAP


def test_spline_second_derivative_jumps(unit_quaternions):
    # Squad is C1, not C2: document what we get, measured.
    keys = unit_quaternions[:5]
    h = 1e-3

    def second(t):
        return (qb.spline(keys, t + h) - 2 * qb.spline(keys, t) + qb.spline(keys, t - h)) / h**2

    jump = np.max(np.abs(second(2.0 - 2 * h) - second(2.0 + 2 * h)))
    assert jump > 1e-2


def test_spline_of_two_keys_is_slerp(unit_quaternions):
    keys = unit_quaternions[:2]
    t = np.linspace(0, 1, 20)
    np.testing.assert_allclose(qb.spline(keys, t), qb.slerp(keys[0], keys[1], t), atol=1e-14)


def test_spline_is_unit(unit_quaternions):
    r = qb.spline(unit_quaternions[:10], np.linspace(0, 9, 200))
    np.testing.assert_allclose(np.linalg.norm(r, axis=-1), 1.0, atol=UNIT_ULPS * EPS)


def test_spline_keeps_t_shape(unit_quaternions):
    assert qb.spline(unit_quaternions[:4], np.zeros((2, 3))).shape == (2, 3, 4)
    assert qb.spline(unit_quaternions[:4], 1.5).shape == (4,)


def test_spline_ignores_key_signs(unit_quaternions):
    keys = unit_quaternions[:5]
    signs = np.array([1, -1, -1, 1, -1])[:, None]
    t = np.linspace(0, 4, 30)
    np.testing.assert_allclose(
        qb.as_matrix(qb.spline(keys, t)), qb.as_matrix(qb.spline(signs * keys, t)), atol=1e-13
    )


def test_spline_t_out_of_range_message(unit_quaternions):
    with pytest.raises(ValueError, match=r"Expected `t` to lie in \[0, 3\] \(the knots 0, 1, \.\.\., n - 1 of the keys\), got values from -0\.5 to 2"):
        qb.spline(unit_quaternions[:4], [-0.5, 2.0])


def test_piecewise_slerp_t_out_of_range_message(unit_quaternions):
    with pytest.raises(ValueError, match=r"Expected `t` to lie in \[0, 2\]"):
        qb.piecewise_slerp(unit_quaternions[:3], 2.5)


@pytest.mark.parametrize("shape", [(4,), (1, 4), (3, 2, 4)])
def test_spline_bad_keys_message(shape):
    with pytest.raises(ValueError, match=r"Expected `keys` to have shape \(n, 4\) with n >= 2"):
        qb.spline(np.ones(shape), 0.0)


def test_piecewise_slerp_zero_key_message(unit_quaternions, zero_quaternion):
    keys = np.stack([unit_quaternions[0], zero_quaternion])
    with pytest.raises(ValueError, match=r"Expected `keys` to be a nonzero quaternion, got a zero quaternion at index \(1,\)"):
        qb.piecewise_slerp(keys, 0.5)
