"""One source of truth: the ledger's symbolic formulas against the numpy core.

Each test lambdifies a symbolic expression of the ledger (or a formula of the lecture as
transcribed in ``quatbook.proofs.lecture``) and compares it with the numeric core on
seeded random inputs, so that a typo in either is caught.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

import quatbook as qb
from quatbook.proofs import lecture as L
from quatbook.proofs import symbolic as Q
from quatbook.proofs.double_cover import euler_factor_quaternions
from quatbook.proofs.matrix_forms import corrected_real_matrix
from quatbook.proofs.rotation import x_to_y_family

SEED = 20261214
N_SAMPLES = 25
ATOL = 1e-12

P, QQ = Q.quaternion("p"), Q.quaternion("q")
R3 = Q.vector3("r")
N3 = Q.vector3("n")
alpha, beta, gamma, theta, t = sp.symbols("alpha beta gamma theta t", real=True)


def _rng():
    return np.random.default_rng(SEED)


def _unit(rng, n=N_SAMPLES):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def _f(args, expr):
    return sp.lambdify(args, expr, modules="numpy")


def _as_array(value, shape):
    return np.array(value, dtype=complex if np.iscomplexobj(value) else float).reshape(shape)


def test_symbolic_product_matches_multiply():
    f = _f([*P, *QQ], Q.qmul(P, QQ))
    rng = _rng()
    for p, q in zip(rng.normal(size=(N_SAMPLES, 4)), rng.normal(size=(N_SAMPLES, 4))):
        np.testing.assert_allclose(_as_array(f(*p, *q), 4), qb.multiply(p, q), atol=ATOL)


def test_lecture_componentwise_product_matches_multiply():
    f = _f([*P, *QQ], L.product_components(P, QQ))
    rng = _rng()
    for p, q in zip(rng.normal(size=(N_SAMPLES, 4)), rng.normal(size=(N_SAMPLES, 4))):
        np.testing.assert_allclose(_as_array(f(*p, *q), 4), qb.multiply(p, q), atol=ATOL)


def test_lecture_scalar_vector_product_matches_multiply():
    f = _f([*P, *QQ], L.product_scalar_vector(P, QQ))
    rng = _rng()
    for p, q in zip(rng.normal(size=(N_SAMPLES, 4)), rng.normal(size=(N_SAMPLES, 4))):
        np.testing.assert_allclose(_as_array(f(*p, *q), 4), qb.multiply(p, q), atol=ATOL)


def test_conjugate_norm_inverse_match_core():
    conj, norm2, inv = (_f([*QQ], e) for e in (L.conjugate(QQ), L.norm_squared(QQ), L.inverse(QQ)))
    for q in _rng().normal(size=(N_SAMPLES, 4)):
        np.testing.assert_allclose(_as_array(conj(*q), 4), qb.conjugate(q), atol=ATOL)
        np.testing.assert_allclose(norm2(*q), qb.norm(q) ** 2, rtol=1e-12)
        np.testing.assert_allclose(_as_array(inv(*q), 4), qb.inverse(q), atol=ATOL)


def test_rotation_matrix_matches_as_matrix_and_rotate():
    fm = _f([*QQ], Q.rotation_matrix(QQ))
    fr = _f([*QQ, *R3], Q.rotate(QQ, R3))
    rng = _rng()
    for q, r in zip(_unit(rng), rng.normal(size=(N_SAMPLES, 3))):
        np.testing.assert_allclose(_as_array(fm(*q), (3, 3)), qb.as_matrix(q), atol=ATOL)
        np.testing.assert_allclose(_as_array(fr(*q, *r), 3), qb.rotate(q, r), atol=ATOL)


def test_lecture_euler_matrix_matches_from_euler_lecture():
    f = _f([alpha, beta, gamma], L.euler_matrix(alpha, beta, gamma))
    for angles in _rng().uniform(-np.pi, np.pi, size=(N_SAMPLES, 3)):
        expected = qb.as_matrix(qb.from_euler("lecture", angles))
        np.testing.assert_allclose(_as_array(f(*angles), (3, 3)), expected, atol=ATOL)


def test_euler_factor_quaternions_match_core():
    qs = euler_factor_quaternions(alpha, beta, gamma)
    f = _f([alpha, beta, gamma], Q.qmul(Q.qmul(qs[0], qs[1]), qs[2]))
    for angles in _rng().uniform(-np.pi, np.pi, size=(N_SAMPLES, 3)):
        q = _as_array(f(*angles), 4)
        np.testing.assert_allclose(qb.as_matrix(q), qb.as_matrix(qb.from_euler("lecture", angles)),
                                   atol=ATOL)


def test_lecture_rodrigues_matches_rotate_axis_angle():
    f = _f([*R3, *N3, theta], L.rodrigues(R3, N3, theta))
    rng = _rng()
    for r, n, th in zip(rng.normal(size=(N_SAMPLES, 3)), rng.normal(size=(N_SAMPLES, 3)),
                        rng.uniform(-np.pi, np.pi, N_SAMPLES)):
        n = n / np.linalg.norm(n)
        expected = qb.rotate(qb.from_axis_angle(n, th), r)
        np.testing.assert_allclose(_as_array(f(*r, *n, th), 3), expected, atol=1e-11)


def test_lecture_conjugation_result_matches_rotate_half_angle():
    f = _f([alpha, *N3, *R3], Q.vec(L.conjugation_result(alpha, N3, R3)))
    rng = _rng()
    for a, n, r in zip(rng.uniform(0, np.pi, N_SAMPLES), rng.normal(size=(N_SAMPLES, 3)),
                       rng.normal(size=(N_SAMPLES, 3))):
        n = n / np.linalg.norm(n)
        q = np.concatenate([[np.cos(a)], n * np.sin(a)])
        np.testing.assert_allclose(_as_array(f(a, *n, *r), 3), qb.rotate(q, r), atol=1e-11)


def test_lecture_slerp_matches_core_slerp():
    q0s, q1s = Q.quaternion("a"), Q.quaternion("b")
    f = _f([*q0s, *q1s, theta, t], L.slerp(q0s, q1s, theta, t))
    rng = _rng()
    for q0, q1, tt in zip(_unit(rng), _unit(rng), rng.uniform(0, 1, N_SAMPLES)):
        if np.dot(q0, q1) < 0:
            q1 = -q1  # the lecture's formula (3) is stated after choosing θ <= π/2
        th = np.arccos(np.clip(np.dot(q0, q1), -1, 1))
        np.testing.assert_allclose(_as_array(f(*q0, *q1, th, tt), 4), qb.slerp(q0, q1, tt),
                                   atol=1e-10)


def test_lecture_nlerp_matches_core_nlerp():
    q0s, q1s = Q.quaternion("a"), Q.quaternion("b")
    lt = L.lerp(q0s, q1s, t)
    f = _f([*q0s, *q1s, t], lt / sp.sqrt(Q.qnorm2(lt)))
    rng = _rng()
    for q0, q1, tt in zip(_unit(rng), _unit(rng), rng.uniform(0, 1, N_SAMPLES)):
        if np.dot(q0, q1) < 0:
            q1 = -q1
        np.testing.assert_allclose(_as_array(f(*q0, *q1, tt), 4), qb.nlerp(q0, q1, tt),
                                   atol=1e-12)


def test_nlerp_speed_formula_matches_numeric_angle():
    # the ledger's angle of normalised LERP, phi(t) = atan2(t sin θ, 1 - t + t cos θ)
    rng = _rng()
    for q0, q1 in zip(_unit(rng, 5), _unit(rng, 5)):
        if np.dot(q0, q1) < 0:
            q1 = -q1
        th = np.arccos(np.dot(q0, q1))
        ts = np.linspace(0, 1, 11)
        angles = [np.arccos(np.clip(np.dot(q0, qb.nlerp(q0, q1, x)), -1, 1)) for x in ts]
        np.testing.assert_allclose(angles, np.arctan2(ts * np.sin(th), 1 - ts + ts * np.cos(th)),
                                   atol=1e-7)


def test_hopf_matches_core():
    f = _f([*QQ], Q.vec(Q.hopf(QQ)))
    for q in _unit(_rng()):
        np.testing.assert_allclose(_as_array(f(*q), 3), qb.hopf(q), atol=ATOL)


def test_hopf_fiber_of_core_is_the_ledgers_circle():
    rng = _rng()
    ts = np.linspace(0, 2 * np.pi, 9)
    for q in _unit(rng, 10):
        point = qb.hopf(q)
        fibre = qb.hopf_fiber(point, ts)
        q0 = fibre[0]
        # every point of the core's fibre maps to the point and is q0 (a + b i): the circle
        np.testing.assert_allclose(qb.hopf(fibre), np.broadcast_to(point, (len(ts), 3)), atol=1e-12)
        u = np.array([qb.multiply(qb.conjugate(q0), f) for f in fibre])
        np.testing.assert_allclose(u[:, 2:], 0, atol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(u, axis=-1), 1, atol=1e-12)


def test_x_to_y_family_rotates_ex_to_ey_in_core():
    phi = sp.Symbol("phi", real=True)
    f = _f([phi], x_to_y_family(phi))
    for ph in _rng().uniform(0, 2 * np.pi, N_SAMPLES):
        q = _as_array(f(ph), 4)
        np.testing.assert_allclose(qb.rotate(q, [1, 0, 0]), [0, 1, 0], atol=ATOL)


def test_lecture_complex_matrices_multiply_like_core():
    f = _f([*QQ], L.complex_matrix(QQ))
    rng = _rng()
    for p, q in zip(rng.normal(size=(N_SAMPLES, 4)), rng.normal(size=(N_SAMPLES, 4))):
        Mp, Mq = np.array(f(*p), dtype=complex), np.array(f(*q), dtype=complex)
        Mpq = np.array(f(*qb.multiply(p, q)), dtype=complex)
        np.testing.assert_allclose(Mp @ Mq, Mpq, atol=1e-12)


def test_corrected_real_matrix_multiplies_like_core_and_printed_reverses():
    fc = _f([*QQ], corrected_real_matrix(QQ))
    fp = _f([*QQ], L.real_matrix(QQ))
    rng = _rng()
    for p, q in zip(rng.normal(size=(N_SAMPLES, 4)), rng.normal(size=(N_SAMPLES, 4))):
        C = lambda x: np.array(fc(*x), dtype=float)  # noqa: E731
        M = lambda x: np.array(fp(*x), dtype=float)  # noqa: E731
        np.testing.assert_allclose(C(p) @ C(q), C(qb.multiply(p, q)), atol=1e-12)
        np.testing.assert_allclose(M(p) @ M(q), M(qb.multiply(q, p)), atol=1e-12)


def test_gimbal_lock_numerically_depends_on_alpha_plus_gamma():
    rng = _rng()
    for a, g, s in rng.uniform(-np.pi, np.pi, size=(N_SAMPLES, 3)):
        up1 = qb.as_matrix(qb.from_euler("lecture", [a, np.pi / 2, g]))
        up2 = qb.as_matrix(qb.from_euler("lecture", [a + s, np.pi / 2, g - s]))
        down1 = qb.as_matrix(qb.from_euler("lecture", [a, -np.pi / 2, g]))
        down2 = qb.as_matrix(qb.from_euler("lecture", [a + s, -np.pi / 2, g + s]))
        np.testing.assert_allclose(up1, up2, atol=1e-12)
        np.testing.assert_allclose(down1, down2, atol=1e-12)


def test_symbolic_product_matches_sympys_quaternion_class():
    # an independent implementation: sympy.algebras.quaternion.Quaternion (scalar first)
    from sympy.algebras.quaternion import Quaternion

    product = Quaternion(*P) * Quaternion(*QQ)
    expected = sp.Matrix([product.a, product.b, product.c, product.d]).applyfunc(sp.expand)
    assert (Q.qmul(P, QQ) - expected).applyfunc(sp.expand) == sp.zeros(4, 1)


def test_symbolic_rotation_matrix_matches_sympys_quaternion_class():
    from sympy.algebras.quaternion import Quaternion

    unit = Q.qnorm2(QQ)
    expected = Quaternion(*QQ).to_rotation_matrix()
    # sympy normalises by ‖q‖²; ours is the matrix of v -> q v q̄, which is ‖q‖² times it
    difference = (Q.rotation_matrix(QQ) - unit * expected).applyfunc(sp.simplify)
    assert difference == sp.zeros(3, 3)
