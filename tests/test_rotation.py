"""Tests of quatbook.rotation: axis-angle, matrices, rotate, canonical, angle_between, scipy."""

import mpmath
import numpy as np
import pytest
import quaternion as npq
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation
from sympy.algebras.quaternion import Quaternion as SymQ

import quatbook as qb

EPS = np.finfo(np.float64).eps
#: Entries of rotation matrices and rotated unit vectors: a few ulp of 1.
ATOL = 1e-14
#: Relative accuracy of small rotation angles.
RTOL = 8 * EPS

finite = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)
unit_quaternions_st = (
    st.tuples(finite, finite, finite, finite)
    .map(np.array)
    .filter(lambda q: np.linalg.norm(q) > 1e-3)
    .map(lambda q: q / np.linalg.norm(q))
)
vectors_st = st.tuples(finite, finite, finite).map(np.array)


def rodrigues(axis, angle, r):
    """The lecture's Rodrigues formula r' = (1 - cos θ)(r·n)n + r cos θ + (n × r) sin θ."""
    n = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    c, s = np.cos(angle)[..., None], np.sin(angle)[..., None]
    return (1 - c) * np.sum(r * n, axis=-1, keepdims=True) * n + r * c + np.cross(n, r) * s


def test_from_axis_angle_is_half_angle_form():
    q = qb.from_axis_angle([0, 2, 0], 1.0)
    np.testing.assert_allclose(q, [np.cos(0.5), 0, np.sin(0.5), 0], atol=ATOL)


def test_from_axis_angle_matches_scipy_rotvec(rng):
    axes = rng.normal(size=(100, 3))
    angles = rng.uniform(-4, 4, size=100)
    n = axes / np.linalg.norm(axes, axis=-1, keepdims=True)
    theirs = Rotation.from_rotvec(n * angles[:, None]).as_matrix()
    np.testing.assert_allclose(qb.as_matrix(qb.from_axis_angle(axes, angles)), theirs, atol=ATOL)


def test_from_axis_angle_rotates_counterclockwise():
    q = qb.from_axis_angle([0, 0, 1], np.pi / 2)
    np.testing.assert_allclose(qb.rotate(q, [1, 0, 0]), [0, 1, 0], atol=ATOL)


def test_from_axis_angle_zero_axis_message():
    with pytest.raises(ValueError, match=r"Expected `axis` to be a nonzero vector, got a zero vector\."):
        qb.from_axis_angle([0, 0, 0], 1.0)


def test_from_axis_angle_wrong_shape_message():
    with pytest.raises(ValueError, match=r"Expected `axis` to have shape \(\.\.\., 3\), got \(4,\)\."):
        qb.from_axis_angle([0, 0, 0, 1], 1.0)


def test_from_axis_angle_nonfinite_angle_message():
    with pytest.raises(ValueError, match=r"Expected `angle` to contain only finite values"):
        qb.from_axis_angle([0, 0, 1], np.nan)


def test_as_axis_angle_round_trip(rng):
    axes = rng.normal(size=(200, 3))
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    angles = rng.uniform(0, np.pi, size=200)
    axis, angle = qb.as_axis_angle(qb.from_axis_angle(axes, angles))
    np.testing.assert_allclose(angle, angles, atol=ATOL)
    np.testing.assert_allclose(axis, axes, atol=1e-12)


def test_as_axis_angle_tiny_angles_keep_digits():
    # arccos(w) would return 0 for all of these.
    for angle in [1e-8, 1e-12, 1e-17, 1e-300]:
        half = mpmath.mpf(angle) / 2
        q = [float(mpmath.cos(half)), 0.0, 0.0, float(mpmath.sin(half))]
        axis, got = qb.as_axis_angle(q)
        assert got == pytest.approx(angle, rel=RTOL)
        np.testing.assert_array_equal(axis, [0, 0, 1])


def test_as_axis_angle_identity_axis_convention(identity):
    axis, angle = qb.as_axis_angle(identity)
    np.testing.assert_array_equal(axis, [1, 0, 0])
    assert angle == 0.0


def test_as_axis_angle_sign_independent(unit_quaternions):
    a1, t1 = qb.as_axis_angle(unit_quaternions)
    a2, t2 = qb.as_axis_angle(-unit_quaternions)
    np.testing.assert_array_equal(a1, a2)
    np.testing.assert_array_equal(t1, t2)
    assert np.all((t1 >= 0) & (t1 <= np.pi))


def test_as_axis_angle_rotation_by_pi(pi_rotations):
    axes, q = pi_rotations
    axis, angle = qb.as_axis_angle(q)
    np.testing.assert_allclose(angle, np.pi, rtol=EPS)
    np.testing.assert_allclose(np.abs(np.sum(axis * axes, axis=-1)), 1.0, atol=ATOL)


def test_as_axis_angle_matches_scipy_rotvec(unit_quaternions):
    axis, angle = qb.as_axis_angle(unit_quaternions)
    theirs = Rotation.from_quat(unit_quaternions, scalar_first=True).as_rotvec()
    np.testing.assert_allclose(axis * angle[:, None], theirs, atol=1e-13)


def test_as_axis_angle_zero_message(zero_quaternion):
    with pytest.raises(ValueError, match=r"Expected `q` to be a nonzero quaternion"):
        qb.as_axis_angle(zero_quaternion)


def test_as_matrix_matches_scipy(unit_quaternions):
    theirs = Rotation.from_quat(unit_quaternions, scalar_first=True).as_matrix()
    np.testing.assert_allclose(qb.as_matrix(unit_quaternions), theirs, atol=ATOL)


def test_as_matrix_matches_numpy_quaternion(unit_quaternions):
    theirs = npq.as_rotation_matrix(npq.as_quat_array(unit_quaternions))
    np.testing.assert_allclose(qb.as_matrix(unit_quaternions), theirs, atol=ATOL)


def test_as_matrix_matches_sympy(unit_quaternions):
    for q in unit_quaternions[:10]:
        m = SymQ(*(sympy.Float(float(c), 30) for c in q)).to_rotation_matrix()
        np.testing.assert_allclose(qb.as_matrix(q), np.array(m.evalf(), dtype=float), atol=ATOL)


def test_as_matrix_is_orthogonal_with_det_one(unit_quaternions):
    m = qb.as_matrix(unit_quaternions)
    np.testing.assert_allclose(m @ np.swapaxes(m, -1, -2), np.broadcast_to(np.eye(3), m.shape), atol=ATOL)
    np.testing.assert_allclose(np.linalg.det(m), 1.0, atol=ATOL)


def test_as_matrix_normalises_nonunit_quaternions(unit_quaternions):
    np.testing.assert_allclose(qb.as_matrix(3.5 * unit_quaternions), qb.as_matrix(unit_quaternions), atol=ATOL)
    np.testing.assert_allclose(qb.as_matrix(1e-250 * unit_quaternions), qb.as_matrix(unit_quaternions), atol=ATOL)


def test_as_matrix_zero_message(zero_quaternion):
    with pytest.raises(ValueError, match=r"Expected `q` to be a nonzero quaternion, got a zero quaternion\."):
        qb.as_matrix(zero_quaternion)


def test_as_matrix_same_for_antipodal(antipodal_pairs):
    q, minus_q = antipodal_pairs
    np.testing.assert_array_equal(qb.as_matrix(q), qb.as_matrix(minus_q))


@settings(deadline=None)
@given(unit_quaternions_st, unit_quaternions_st)
def test_as_matrix_is_homomorphism(p, q):
    np.testing.assert_allclose(
        qb.as_matrix(qb.multiply(p, q)), qb.as_matrix(p) @ qb.as_matrix(q), atol=1e-13
    )


def test_rotate_matches_matrix(unit_quaternions, rng):
    v = rng.normal(size=(200, 3))
    expected = np.einsum("nij,nj->ni", qb.as_matrix(unit_quaternions), v)
    np.testing.assert_allclose(qb.rotate(unit_quaternions, v), expected, atol=ATOL * 10)


def test_rotate_matches_quaternion_sandwich(unit_quaternions, rng):
    v = rng.normal(size=(200, 3))
    pure = qb.from_scalar_vector(0.0, v)
    sandwich = qb.multiply(qb.multiply(unit_quaternions, pure), qb.conjugate(unit_quaternions))
    np.testing.assert_allclose(sandwich[:, 0], 0.0, atol=ATOL * 10)
    np.testing.assert_allclose(qb.rotate(unit_quaternions, v), sandwich[:, 1:], atol=ATOL * 10)


def test_rotate_matches_rodrigues(rng):
    axes, r = rng.normal(size=(2, 100, 3))
    angles = rng.uniform(-np.pi, np.pi, size=100)
    np.testing.assert_allclose(
        qb.rotate(qb.from_axis_angle(axes, angles), r), rodrigues(axes, angles, r), atol=1e-13
    )


def test_rotate_matches_scipy_apply(unit_quaternions, rng):
    v = rng.normal(size=(200, 3))
    theirs = Rotation.from_quat(unit_quaternions, scalar_first=True).apply(v)
    np.testing.assert_allclose(qb.rotate(unit_quaternions, v), theirs, atol=1e-14 * 10)


def test_rotate_nonunit_is_lecture_formula_2(unit_quaternions, rng):
    # p r p^-1 for non-unit p is the rotation by p / |p|.
    p = 7.0 * unit_quaternions
    v = rng.normal(size=(200, 3))
    pure = qb.from_scalar_vector(0.0, v)
    sandwich = qb.multiply(qb.multiply(p, pure), qb.inverse(p))
    np.testing.assert_allclose(qb.rotate(p, v), sandwich[:, 1:], atol=1e-13)


def test_rotate_broadcasts_one_quaternion_over_vectors(rng):
    q = qb.from_axis_angle([1, 1, 1], 2 * np.pi / 3)
    v = rng.normal(size=(4, 5, 3))
    r = qb.rotate(q, v)
    assert r.shape == (4, 5, 3)
    np.testing.assert_allclose(r[..., [1, 2, 0]], v, atol=ATOL * 10)


def test_rotate_zero_quaternion_message(zero_quaternion):
    with pytest.raises(ValueError, match=r"Expected `q` to be a nonzero quaternion"):
        qb.rotate(zero_quaternion, [1, 0, 0])


def test_rotate_wrong_vector_shape_message():
    with pytest.raises(ValueError, match=r"Expected `v` to have shape \(\.\.\., 3\), got \(4,\)\."):
        qb.rotate([1, 0, 0, 0], [1, 0, 0, 0])


def test_rotate_nonfinite_vector_message():
    with pytest.raises(ValueError, match=r"Expected `v` to contain only finite values"):
        qb.rotate([1, 0, 0, 0], [1, np.inf, 0])


@settings(deadline=None)
@given(unit_quaternions_st, vectors_st, vectors_st)
def test_rotate_preserves_length_and_orientation(q, a, b):
    ra, rb = qb.rotate(q, a), qb.rotate(q, b)
    scale = 1 + np.linalg.norm(a) * np.linalg.norm(b)
    np.testing.assert_allclose(np.linalg.norm(ra), np.linalg.norm(a), rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(np.dot(ra, rb), np.dot(a, b), atol=1e-13 * scale)
    np.testing.assert_allclose(np.cross(ra, rb), qb.rotate(q, np.cross(a, b)), atol=1e-13 * scale)


@settings(deadline=None)
@given(unit_quaternions_st, vectors_st)
def test_rotate_same_for_q_and_minus_q(q, v):
    np.testing.assert_allclose(qb.rotate(q, v), qb.rotate(-q, v), atol=1e-13 * (1 + np.linalg.norm(v)))


def test_from_matrix_round_trip(unit_quaternions):
    np.testing.assert_allclose(
        qb.from_matrix(qb.as_matrix(unit_quaternions)), qb.canonical(unit_quaternions), atol=ATOL
    )


def test_from_matrix_matches_scipy(unit_quaternions):
    m = qb.as_matrix(unit_quaternions)
    theirs = qb.canonical(Rotation.from_matrix(m).as_quat(scalar_first=True))
    np.testing.assert_allclose(qb.from_matrix(m), theirs, atol=ATOL)


def test_from_matrix_rotation_by_pi(pi_rotations):
    axes, q = pi_rotations
    m = qb.as_matrix(q)
    got = qb.from_matrix(m)
    np.testing.assert_allclose(got, qb.canonical(q), atol=ATOL)
    np.testing.assert_allclose(qb.as_matrix(got), m, atol=ATOL)


def test_from_matrix_pi_about_110_where_sympy_returns_zero():
    # Regression guard: sympy 1.14's Quaternion.from_rotation_matrix returns the
    # zero quaternion for the rotation by π about (1, 1, 0); ours must not.
    m = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    np.testing.assert_allclose(qb.from_matrix(m), [0, 2**-0.5, 2**-0.5, 0], atol=ATOL)


def test_from_matrix_result_is_canonical(unit_quaternions):
    got = qb.from_matrix(qb.as_matrix(unit_quaternions))
    assert np.all(got[:, 0] >= 0)
    np.testing.assert_allclose(qb.norm(got), 1.0, rtol=4 * EPS)


@settings(deadline=None)
@given(unit_quaternions_st)
def test_from_matrix_inverts_as_matrix(q):
    m = qb.as_matrix(q)
    np.testing.assert_allclose(qb.as_matrix(qb.from_matrix(m)), m, atol=1e-14 * 10)


def test_from_matrix_reflection_message():
    with pytest.raises(
        ValueError,
        match=r"Expected `m` to be a rotation matrix \(orthogonal, determinant 1\), got determinant -1",
    ):
        qb.from_matrix(np.diag([1.0, 1.0, -1.0]))


def test_from_matrix_scaling_message():
    with pytest.raises(ValueError, match=r"got determinant 8 and max \|m mᵀ - I\| = 3"):
        qb.from_matrix(2 * np.eye(3))


def test_from_matrix_shear_message_names_index():
    m = np.tile(np.eye(3), (3, 1, 1))
    m[2, 0, 1] = 0.5
    with pytest.raises(ValueError, match=r"at index \(2,\)\."):
        qb.from_matrix(m)


def test_from_matrix_accepts_float32_rotation(unit_quaternions):
    m = qb.as_matrix(unit_quaternions).astype(np.float32)
    got = qb.from_matrix(m)
    np.testing.assert_allclose(qb.as_matrix(got), m, atol=1e-6)


def test_from_matrix_wrong_shape_message():
    with pytest.raises(ValueError, match=r"Expected `m` to have shape \(\.\.\., 3, 3\), got \(2, 2\)\."):
        qb.from_matrix(np.eye(2))


def test_from_matrix_nonfinite_message():
    m = np.eye(3)
    m[1, 1] = np.nan
    with pytest.raises(ValueError, match=r"Expected `m` to contain only finite values"):
        qb.from_matrix(m)


def test_canonical_has_nonnegative_scalar(unit_quaternions):
    c = qb.canonical(unit_quaternions)
    assert np.all(c[:, 0] >= 0)
    np.testing.assert_array_equal(np.abs(c), np.abs(unit_quaternions))


def test_canonical_same_for_antipodal(antipodal_pairs):
    q, minus_q = antipodal_pairs
    np.testing.assert_array_equal(qb.canonical(q), qb.canonical(minus_q))


def test_canonical_pi_rotation_first_nonzero_positive(pi_rotations):
    _, q = pi_rotations
    for c in qb.canonical(-q):
        assert c[np.flatnonzero(c)[0]] > 0


def test_angle_between_is_rotation_angle(rng):
    axes = rng.normal(size=(50, 3))
    a, b = rng.uniform(-np.pi, np.pi, size=(2, 50))
    p, q = qb.from_axis_angle(axes, a), qb.from_axis_angle(axes, b)
    expected = np.abs((b - a + np.pi) % (2 * np.pi) - np.pi)
    np.testing.assert_allclose(qb.angle_between(p, q), expected, atol=1e-13)


def test_angle_between_sign_independent(unit_quaternions):
    p, q = unit_quaternions[:100], unit_quaternions[100:]
    np.testing.assert_array_equal(qb.angle_between(p, q), qb.angle_between(p, -q))
    np.testing.assert_array_equal(qb.angle_between(p, q), qb.angle_between(-p, q))


def test_angle_between_matches_scipy_magnitude(unit_quaternions):
    p, q = unit_quaternions[:100], unit_quaternions[100:]
    rp = Rotation.from_quat(p, scalar_first=True)
    rq = Rotation.from_quat(q, scalar_first=True)
    np.testing.assert_allclose(qb.angle_between(p, q), (rp.inv() * rq).magnitude(), atol=1e-13)


def test_angle_between_tiny_angle_keeps_digits():
    p = qb.from_axis_angle([0, 0, 1], 0.3)
    q = qb.multiply(p, qb.from_axis_angle([1, 0, 0], 1e-9))
    assert qb.angle_between(p, q) == pytest.approx(1e-9, rel=1e-6)


def test_angle_between_antipodal_is_zero(antipodal_pairs):
    q, minus_q = antipodal_pairs
    np.testing.assert_allclose(qb.angle_between(q, minus_q), 0.0, atol=1e-15)


def test_scipy_round_trip(unit_quaternions):
    r = qb.to_scipy(unit_quaternions)
    np.testing.assert_allclose(qb.as_matrix(qb.from_scipy(r)), r.as_matrix(), atol=ATOL)
    np.testing.assert_allclose(
        qb.canonical(qb.from_scipy(r)), qb.canonical(unit_quaternions), atol=ATOL
    )


def test_to_scipy_is_scalar_first(basis_units):
    # The quaternion i is the rotation by π about x, not the identity (scalar-last confusion).
    r = qb.to_scipy(basis_units[1])
    np.testing.assert_allclose(r.as_matrix(), np.diag([1.0, -1.0, -1.0]), atol=ATOL)


def test_from_scipy_rejects_other_objects():
    with pytest.raises(ValueError, match=r"Expected `rotation` to be a scipy.spatial.transform.Rotation, got list\."):
        qb.from_scipy([1, 0, 0, 0])


def test_to_scipy_rejects_higher_dimensions():
    with pytest.raises(ValueError, match=r"Expected `q` to have shape \(4,\) or \(n, 4\), got \(1, 1, 4\)\."):
        qb.to_scipy(np.ones((1, 1, 4)))
